// run_process(): runs one external program without a shell and waits for it, with a timeout.
//
// The program runs in its own process group, in `working_dir`, with stdin from /dev/null and
// stdout/stderr written to the given files; its environment is this process's environment with
// `extra_env` added or overriding. argv[0] without a '/' is looked up on PATH (the PATH of
// extra_env when it sets one). When the timeout passes, the whole process group gets SIGTERM, then
// SIGKILL once the program has ended or `kill_grace_s` more seconds have passed, whichever comes
// first, so that the children of a wrapper script go too. When the program ends, whatever it left
// running in its process group (background children) gets the same SIGTERM, grace, SIGKILL.
// With stop_on_interrupt, request_batch_stop() (executor.hpp: SIGINT/SIGTERM/SIGHUP in `pantopt
// run`) ends the group the same way and the outcome is ProcessEnd::interrupted.
//
// With a process_file, the running group is recorded there (pid = process group id, its start
// time in clock ticks since boot, the boot id and the host name) and the file is removed once the
// group has ended. A process_file left by a pantopt that was killed (SIGKILL) names a group that
// may still run: before starting, run_process() ends that group (SIGTERM, kill_grace_s, SIGKILL),
// but only when it is on this host and boot and really is that pipeline (the leader's start time
// matches, or the leader is gone and every member started after it), and says so on stderr.
// stdout_path, stderr_path and the process file are created without following a symlink at that
// name (a symlink there is replaced by a fresh file; its target is never touched).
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
  bool stop_on_interrupt = false;  // end the group on request_batch_stop()
  std::string process_file;        // where the running group is recorded; empty: nowhere
};

enum class ProcessEnd { exited, signalled, timed_out, not_started, interrupted };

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

// The file execve() would run for argv[0] = `name` (the same PATH lookup as run_process(), with the
// PATH of `extra_env` when it sets one), or "" with `error` saying why. A name with a '/' is
// returned as it is when it is an executable file (relative names: to the current directory).
std::string find_program(const std::string& name,
                         const std::map<std::string, std::string>& extra_env, std::string& error);

// Opens `path` for writing, created or truncated, without following a symlink there: a symlink
// (or other non-regular file) at that name is removed and a fresh file created (O_NOFOLLOW,
// O_EXCL). Returns the descriptor (close-on-exec); throws pantopt::Error when it cannot.
int create_own_file(const std::string& path);
// Writes `text` to `path` the same way (pantopt's own files in a run directory).
void write_own_file(const std::string& path, const std::string& text);

// Ends the process group recorded in `process_file` if it still runs (see above); returns what it
// did ("" when nothing ran). Removes the file when its group is gone.
std::string end_recorded_process(const std::string& process_file, double kill_grace_s);

// Files a program leaves in its run directory are read without following a symlink and without
// blocking: the file and every folder on the way to it below the (trusted) starting folder are
// checked with lstat and opened with O_NOFOLLOW, the file with O_NONBLOCK too, so that a symlink
// out of the run directory is never read and a FIFO or device never blocks pantopt. What is found
// instead of a regular file is the problem: "is a FIFO, not a regular file", "is a symbolic link
// (to '/etc/passwd'), not a regular file", "is below 'out', a symbolic link (to '/etc'), not a
// folder", ...
struct FileText {
  bool found = false;   // something is at that name (every folder on the way too)
  std::string text;     // empty when not read
  std::string problem;  // why it was not read although found; empty when read
};
// The whole regular file `relative` below `dir`; not read when it holds more than `max_bytes`
// (problem: "is 104857616 bytes, more than the limit of 4194304 bytes").
FileText read_regular_file(const std::string& dir, const std::string& relative,
                           std::size_t max_bytes);
// Removes `relative` below `dir` (a file, a symlink itself, an empty folder) without following a
// symlink on the way; nothing when it is missing or cannot be reached so.
void remove_run_file(const std::string& dir, const std::string& relative);
// The last `max_bytes` of the regular file at `path` (from a line start when cut).
FileText read_file_tail(const std::string& path, std::size_t max_bytes);
// The last non-blank line of a file (at most 300 characters, then "..."), empty if none.
std::string last_line_of_file(const std::string& path);

// `arg` quoted for a POSIX shell: in single quotes, each ' written as '\''.
std::string shell_single_quoted(const std::string& arg);

}  // namespace pantopt
