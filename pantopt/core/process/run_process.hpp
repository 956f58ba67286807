// run_process(): runs one external program without a shell and waits for it, with a timeout.
//
// The program runs in its own process group, in `working_dir`, with stdin from /dev/null and
// stdout/stderr written to the given files; its environment is this process's environment with
// `extra_env` added or overriding. argv[0] without a '/' is looked up on PATH (the PATH of
// extra_env when it sets one). When the timeout passes, the whole process group gets SIGTERM, then
// SIGKILL once the program has ended or `kill_grace_s` more seconds have passed, whichever comes
// first, so that the children of a wrapper script go too.
// Safe to call from several threads at once.
//
//   ProcessRequest request;
//   request.argv = {"/bin/sh", "-c", "echo hello"};
//   request.working_dir = "/tmp/run-1";
//   request.stdout_path = "/tmp/run-1/stdout.txt";
//   request.stderr_path = "/tmp/run-1/stderr.txt";
//   ProcessOutcome outcome = run_process(request);   // outcome.end == ProcessEnd::exited
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace pantopt {

struct ProcessRequest {
  std::vector<std::string> argv;
  std::string working_dir;
  std::string stdout_path;
  std::string stderr_path;
  std::map<std::string, std::string> extra_env;
  double timeout_s = 3600.0;
  double kill_grace_s = 10.0;
};

enum class ProcessEnd { exited, signalled, timed_out, not_started };

struct ProcessOutcome {
  ProcessEnd end = ProcessEnd::not_started;
  int exit_code = 0;  // when exited
  int signal = 0;     // when signalled (or the signal that ended a timed-out process)
  std::string error;  // when not_started: why (not found, not executable, bad directory)
  double elapsed_s = 0.0;
};

// Throws pantopt::Error only when the output files cannot be created; a program that cannot be
// started is reported as ProcessEnd::not_started.
ProcessOutcome run_process(const ProcessRequest& request);

// The last `max_bytes` of a file (from a line start when cut); empty when it cannot be read.
std::string read_file_tail(const std::string& path, std::size_t max_bytes);
// The last non-blank line of a file (at most 300 characters, then "..."), empty if none.
std::string last_line_of_file(const std::string& path);

// `arg` quoted for a POSIX shell: in single quotes, each ' written as '\''.
std::string shell_single_quoted(const std::string& arg);

}  // namespace pantopt
