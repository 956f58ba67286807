// Helpers for end-to-end tests of the pantopt executable: a fresh working folder per test, a runner
// that executes PANTOPT_EXE in it and captures stdout, stderr and the exit status, and text
// helpers for the paper's table.
//
//   CliWorkspace work;
//   CliResult r = work.run({"import", "--store", "s.db", paper_table()});
//   EXPECT_EQ(r.exit_status, 0) << r.err;
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "support/temp_dir.hpp"
#include "support/text_files.hpp"

namespace pantopt::test_support {

struct CliResult {
  int exit_status = -1;    // the process's exit code; -1 when it did not exit normally
  bool timed_out = false;  // killed (SIGKILL) after run()'s timeout_s
  std::string out;
  std::string err;
};

inline std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

inline std::string paper_table() {
  return std::string(PANTOPT_DATA_DIR) + "/paper/uplift_350kmh.csv";
}

class CliWorkspace : public TempDir {
 public:
  CliWorkspace() : TempDir("pantopt-cli") {}

  // Runs PANTOPT_EXE with `args` in this folder; stdout and stderr go to files that are read back.
  // With timeout_s > 0 a pantopt still running after that long is killed (result.timed_out), so
  // that a test of something that must not hang fails instead of hanging.
  CliResult run(const std::vector<std::string>& args, double timeout_s = 0) const {
    const std::string out_file = file(".stdout"), err_file = file(".stderr");
    std::vector<std::string> argv_text{PANTOPT_EXE};
    argv_text.insert(argv_text.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : argv_text) argv.push_back(a.data());
    argv.push_back(nullptr);
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error("fork failed");
    if (pid == 0) {
      const int out = ::open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int err = ::open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (out < 0 || err < 0 || ::chdir(path().c_str()) != 0 || ::dup2(out, 1) < 0 ||
          ::dup2(err, 2) < 0)
        ::_exit(127);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    CliResult result;
    int status = 0;
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    for (;;) {
      const pid_t done = ::waitpid(pid, &status, timeout_s > 0 ? WNOHANG : 0);
      if (done == pid) break;
      if (done != 0) throw std::runtime_error("waitpid failed");
      if (std::chrono::steady_clock::now() > deadline && !result.timed_out) {
        ::kill(pid, SIGKILL);
        result.timed_out = true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    result.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.out = read_text(out_file);
    result.err = read_text(err_file);
    std::filesystem::remove(out_file);
    std::filesystem::remove(err_file);
    return result;
  }

  // Imports the paper's table into `store` (a path relative to this folder).
  CliResult import_paper(const std::string& store) const {
    return run({"import", "--store", store, paper_table()});
  }
};

// The paper's table with only the comment lines, the header and the rows whose angle_deg cell
// (second column) is one of `angles` as written in the file, e.g. {"-17", "0", "17"}.
inline std::string paper_rows_at(const std::vector<std::string>& angles) {
  std::string text;
  bool header_seen = false;
  for (const auto& line : split_lines(read_text(paper_table()))) {
    if (line.empty() || line[0] == '#' || !header_seen) {
      header_seen = header_seen || (!line.empty() && line[0] != '#');
      text += line + "\n";
      continue;
    }
    const auto first = line.find(',');
    const auto angle = line.substr(first + 1, line.find(',', first + 1) - first - 1);
    for (const auto& wanted : angles)
      if (angle == wanted) text += line + "\n";
  }
  return text;
}

}  // namespace pantopt::test_support
