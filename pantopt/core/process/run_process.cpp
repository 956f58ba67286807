#include "pantopt/core/process/run_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

#include "pantopt/core/error.hpp"

extern char** environ;

namespace pantopt {
namespace {

using Clock = std::chrono::steady_clock;

// A file descriptor closed when it goes out of scope.
class Fd {
 public:
  explicit Fd(int fd = -1) : fd_(fd) {}
  ~Fd() { reset(); }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }
  void reset() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

 private:
  int fd_;
};

int open_output(const std::string& path) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw Error("cannot create '" + path + "': " + std::strerror(errno));
  return fd;
}

bool is_executable_file(const std::string& path) {
  struct stat info {};
  return ::stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode) &&
         ::access(path.c_str(), X_OK) == 0;
}

// The file execve() should run, or an empty string with `error` set.
std::string resolve_program(const ProcessRequest& request, std::string& error) {
  const std::string& name = request.argv.front();
  if (name.empty()) {
    error = "the program name (argv[0]) is empty";
    return {};
  }
  if (name.find('/') != std::string::npos) return name;  // relative paths: to working_dir
  std::string path;
  if (const auto it = request.extra_env.find("PATH"); it != request.extra_env.end())
    path = it->second;
  else if (const char* inherited = std::getenv("PATH"))
    path = inherited;
  else
    path = "/usr/local/bin:/usr/bin:/bin";
  std::size_t begin = 0;
  while (begin <= path.size()) {
    std::size_t end = path.find(':', begin);
    if (end == std::string::npos) end = path.size();
    const std::string folder = end > begin ? path.substr(begin, end - begin) : ".";
    // Absolute: the program starts after chdir() into the run directory.
    const std::string candidate = std::filesystem::absolute(folder + "/" + name).string();
    if (is_executable_file(candidate)) return candidate;
    begin = end + 1;
  }
  error = "'" + name + "' was not found on PATH (" + path + ")";
  return {};
}

std::vector<std::string> child_environment(const std::map<std::string, std::string>& extra) {
  std::vector<std::string> entries;
  for (char** entry = environ; entry != nullptr && *entry != nullptr; ++entry) {
    const std::string text(*entry);
    const std::string name = text.substr(0, text.find('='));
    if (extra.count(name) == 0) entries.push_back(text);
  }
  for (const auto& [name, value] : extra) entries.push_back(name + "=" + value);
  return entries;
}

std::vector<char*> pointers(std::vector<std::string>& strings) {
  std::vector<char*> result;
  for (std::string& s : strings) result.push_back(s.data());
  result.push_back(nullptr);
  return result;
}

// In the child between fork() and exec(): async-signal-safe calls only. Reports errno through
// `report` (close-on-exec, so the parent reads nothing when exec succeeds).
[[noreturn]] void exec_child(const char* program, char* const* argv, char* const* envp,
                             const char* working_dir, int in, int out, int err, int report) {
  ::setpgid(0, 0);
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  struct sigaction default_action {};
  default_action.sa_handler = SIG_DFL;
  for (int sig : {SIGPIPE, SIGINT, SIGTERM, SIGHUP, SIGQUIT})
    ::sigaction(sig, &default_action, nullptr);
  int failure = 0;
  if (::chdir(working_dir) != 0 || ::dup2(in, 0) < 0 || ::dup2(out, 1) < 0 || ::dup2(err, 2) < 0)
    failure = errno;
  if (failure == 0) {
    ::execve(program, argv, envp);
    failure = errno;
  }
  const ssize_t written = ::write(report, &failure, sizeof failure);
  (void)written;
  ::_exit(127);
}

// True when the child has ended; leaves it a zombie (not reaped) so that its process group id
// cannot be reused before the group is signalled.
bool has_ended(pid_t pid) {
  siginfo_t info{};
  info.si_pid = 0;
  return ::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 &&
         info.si_pid == pid;
}

// Polls until the child ends or the deadline passes; returns whether it ended.
bool wait_until(pid_t pid, Clock::time_point deadline) {
  auto pause = std::chrono::milliseconds(1);
  while (!has_ended(pid)) {
    const auto now = Clock::now();
    if (now >= deadline) return false;
    std::this_thread::sleep_for(std::min<Clock::duration>(
        pause, std::chrono::duration_cast<Clock::duration>(deadline - now)));
    pause = std::min(pause * 2, std::chrono::milliseconds(50));
  }
  return true;
}

Clock::time_point after(Clock::time_point start, double seconds) {
  return start +
         std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

}  // namespace

ProcessOutcome run_process(const ProcessRequest& request) {
  ProcessOutcome outcome;
  const auto start = Clock::now();
  if (request.argv.empty()) {
    outcome.error = "no program given (empty argv)";
    return outcome;
  }
  const std::string program = resolve_program(request, outcome.error);
  if (program.empty()) return outcome;

  Fd out(open_output(request.stdout_path));
  Fd err(open_output(request.stderr_path));
  Fd in(::open("/dev/null", O_RDONLY | O_CLOEXEC));
  int report_pipe[2];
  if (in.get() < 0 || ::pipe2(report_pipe, O_CLOEXEC) != 0)
    throw Error(std::string("cannot prepare a child process: ") + std::strerror(errno));
  Fd report_read(report_pipe[0]);
  Fd report_write(report_pipe[1]);

  std::vector<std::string> argv_strings = request.argv;
  std::vector<std::string> env_strings = child_environment(request.extra_env);
  std::vector<char*> argv = pointers(argv_strings);
  std::vector<char*> envp = pointers(env_strings);
  const std::string working_dir = request.working_dir.empty() ? "." : request.working_dir;

  const pid_t pid = ::fork();
  if (pid < 0) throw Error(std::string("cannot fork a child process: ") + std::strerror(errno));
  if (pid == 0)
    exec_child(program.c_str(), argv.data(), envp.data(), working_dir.c_str(), in.get(), out.get(),
               err.get(), report_write.get());
  ::setpgid(pid, pid);  // also here, so that the group exists before any kill below
  report_write.reset();
  out.reset();
  err.reset();
  in.reset();

  int exec_errno = 0;
  ssize_t got;
  do {
    got = ::read(report_read.get(), &exec_errno, sizeof exec_errno);
  } while (got < 0 && errno == EINTR);

  bool timed_out = false;
  if (got == static_cast<ssize_t>(sizeof exec_errno)) {
    outcome.error =
        "cannot run '" + program + "' in '" + working_dir + "': " + std::strerror(exec_errno);
  } else if (!wait_until(pid, after(start, request.timeout_s))) {
    timed_out = true;
    ::kill(-pid, SIGTERM);
    wait_until(pid, after(Clock::now(), request.kill_grace_s));
  }
  // Whatever the group left behind after a timeout (children that ignore SIGTERM) goes now,
  // while the unreaped leader still holds the group id.
  if (timed_out) ::kill(-pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  outcome.elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
  if (!outcome.error.empty()) return outcome;
  if (timed_out) {
    outcome.end = ProcessEnd::timed_out;
    outcome.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  } else if (WIFEXITED(status)) {
    outcome.end = ProcessEnd::exited;
    outcome.exit_code = WEXITSTATUS(status);
  } else {
    outcome.end = ProcessEnd::signalled;
    outcome.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  }
  return outcome;
}

std::string read_file_tail(const std::string& path, std::size_t max_bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size <= 0) return {};
  const std::streamoff start = size > static_cast<std::streamoff>(max_bytes)
                                   ? size - static_cast<std::streamoff>(max_bytes)
                                   : 0;
  in.seekg(start);
  std::string text(static_cast<std::size_t>(size - start), '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (start > 0) {
    const std::size_t newline = text.find('\n');
    text.erase(0, newline == std::string::npos ? text.size() : newline + 1);
  }
  return text;
}

std::string last_line_of_file(const std::string& path) {
  const std::string text = read_file_tail(path, 64 * 1024);
  std::size_t end = text.find_last_not_of(" \t\r\n");
  if (end == std::string::npos) return {};
  const std::size_t newline = text.rfind('\n', end);
  const std::size_t begin = newline == std::string::npos ? 0 : newline + 1;
  std::string line = text.substr(begin, end + 1 - begin);
  if (line.size() > 300) line = line.substr(0, 300) + "...";
  return line;
}

std::string shell_single_quoted(const std::string& arg) {
  std::string quoted = "'";
  for (char c : arg) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

}  // namespace pantopt
