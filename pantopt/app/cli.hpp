// run_cli: the pantopt command line. Exit status 0 on success, 1 on an error (message on stderr),
// 2 on bad arguments (a one-line reason).
//
// Example:
//   // main.cpp: return pantopt::app::run_cli(argc, argv);
//   const char* args[] = {"pantopt", "eval", "--angle", "4.75", "--direction", "up"};
//   int status = run_cli(6, const_cast<char**>(args));  // 0
#pragma once

namespace pantopt::app {

int run_cli(int argc, char** argv);

}  // namespace pantopt::app
