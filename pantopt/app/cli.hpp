// run_cli: the pantopt command line. Exit status 0 on success, 1 on an error (message on stderr),
// 2 on bad arguments (a one-line reason).
#pragma once

namespace pantopt::app {

int run_cli(int argc, char** argv);

}  // namespace pantopt::app
