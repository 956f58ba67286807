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
#include <iostream>
#include <sstream>
#include <thread>
#include <utility>
#include <vector>

#include "pantopt/core/error.hpp"
#include "pantopt/core/executor.hpp"
#include "pantopt/core/input_file.hpp"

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
  void reset(int fd = -1) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = fd;
  }
  int release() { return std::exchange(fd_, -1); }

 private:
  int fd_;
};

int open_output(const std::string& path) { return create_own_file(path); }

// "a FIFO", "a directory", "a symbolic link (to '/etc/passwd')", ...: what `name` in the folder
// `folder` is, as lstat found it (`info`).
std::string file_kind(const struct stat& info, int folder, const std::string& name) {
  if (S_ISLNK(info.st_mode)) {
    char target[4096];
    const ssize_t n = ::readlinkat(folder, name.c_str(), target, sizeof target);
    return "a symbolic link" + (n > 0 ? " (to '" + std::string(target, n) + "')" : std::string());
  }
  return file_type_name(info.st_mode);
}

// The parts of a relative path, without "." and empty ones.
std::vector<std::string> path_parts(const std::string& relative) {
  std::vector<std::string> parts;
  for (const auto& part : std::filesystem::path(relative))
    if (!part.empty() && part != ".") parts.push_back(part.string());
  return parts;
}

// Opens the folder below `dir` that holds parts.back(), following no symlink on the way (see
// run_process.hpp). -1 with `problem` empty when a folder is missing, else saying what is there.
int open_folder_of(const std::string& dir, const std::vector<std::string>& parts,
                   std::string& problem) {
  problem.clear();
  Fd folder(::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (folder.get() < 0) {
    if (errno != ENOENT) problem = std::string("cannot be read: ") + std::strerror(errno);
    return -1;
  }
  if (parts.empty()) {
    problem = "names no file";
    return -1;
  }
  std::filesystem::path walked;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    const char* name = parts[i].c_str();
    walked /= parts[i];
    struct stat info {};
    if (::fstatat(folder.get(), name, &info, AT_SYMLINK_NOFOLLOW) != 0) {
      if (errno != ENOENT) problem = std::string("cannot be read: ") + std::strerror(errno);
      return -1;
    }
    const int next =
        S_ISDIR(info.st_mode)
            ? ::openat(folder.get(), name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC)
            : -1;
    if (next < 0) {  // not a folder, or replaced by a symlink since the lstat (ELOOP)
      problem = "is below '" + walked.string() + "', " + file_kind(info, folder.get(), name) +
                ", not a folder";
      return -1;
    }
    folder.reset(next);
  }
  return folder.release();
}

// Opens the regular file `relative` below `dir` as run_process.hpp says (no symlink followed, no
// blocking open). -1 with `problem` empty when nothing is there, else with what is there instead.
int open_regular_file(const std::string& dir, const std::string& relative, std::string& problem) {
  const std::vector<std::string> parts = path_parts(relative);
  const Fd folder(open_folder_of(dir, parts, problem));
  if (folder.get() < 0) return -1;
  const char* name = parts.back().c_str();
  struct stat info {};
  if (::fstatat(folder.get(), name, &info, AT_SYMLINK_NOFOLLOW) != 0) {
    if (errno != ENOENT) problem = std::string("cannot be read: ") + std::strerror(errno);
    return -1;
  }
  if (!S_ISREG(info.st_mode)) {
    problem = "is " + file_kind(info, folder.get(), name) + ", not a regular file";
    return -1;
  }
  const int fd = ::openat(folder.get(), name, O_RDONLY | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK);
  // Replaced since the lstat: by a symlink (ELOOP) or something else, or unreadable.
  if (fd < 0 || ::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
    problem = std::string("cannot be opened as a regular file: ") +
              std::strerror(fd < 0 ? errno : EINVAL);
    if (fd >= 0) ::close(fd);
    return -1;
  }
  return fd;
}

std::string too_big(std::uintmax_t size_bytes, std::size_t max_bytes) {
  return "is " + std::to_string(size_bytes) + " bytes, more than the limit of " +
         std::to_string(max_bytes) + " bytes";
}

// Up to `count` bytes of `fd` from `offset`.
std::string read_at(int fd, off_t offset, std::size_t count) {
  std::string text(count, '\0');
  std::size_t done = 0;
  while (done < count) {
    const ssize_t n =
        ::pread(fd, text.data() + done, count - done, offset + static_cast<off_t>(done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
  text.resize(done);
  return text;
}

// Opens `dir`/`relative` as open_regular_file() does, giving its size; -1 with `file` saying why
// not.
int open_for_reading(const std::string& dir, const std::string& relative, FileText& file,
                     std::uintmax_t& size_bytes) {
  Fd fd(open_regular_file(dir, relative, file.problem));
  file.found = fd.get() >= 0 || !file.problem.empty();
  struct stat info {};
  if (fd.get() >= 0 && ::fstat(fd.get(), &info) != 0) {
    file.problem = std::string("cannot be read: ") + std::strerror(errno);
    return -1;
  }
  size_bytes = static_cast<std::uintmax_t>(info.st_size);
  return fd.release();
}

// Fields of /proc/<pid>/stat that tell a process apart: its state, process group and start time.
struct ProcStat {
  bool found = false;
  char state = '?';
  long pgrp = 0;
  unsigned long long start_ticks = 0;
  bool alive() const { return found && state != 'Z' && state != 'X'; }
};

ProcStat read_proc_stat(long pid) {
  ProcStat stat;
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string text;
  if (!std::getline(in, text)) return stat;
  const std::size_t close = text.rfind(')');  // the command name may hold spaces and ')'
  if (close == std::string::npos || close + 2 > text.size()) return stat;
  std::istringstream rest(text.substr(close + 2));
  std::string field;
  rest >> stat.state;  // field 3
  for (int i = 4; i <= 21 && rest >> field; ++i)
    if (i == 5) stat.pgrp = std::atol(field.c_str());
  stat.found = static_cast<bool>(rest >> stat.start_ticks);  // field 22
  return stat;
}

// The processes of group `pgid` that have not ended (zombies count as ended), with their stats.
std::vector<std::pair<long, ProcStat>> live_group_members(long pgid) {
  std::vector<std::pair<long, ProcStat>> members;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator("/proc", error)) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || name.find_first_not_of("0123456789") != std::string::npos) continue;
    const long pid = std::atol(name.c_str());
    const ProcStat stat = read_proc_stat(pid);
    if (stat.alive() && stat.pgrp == pgid) members.emplace_back(pid, stat);
  }
  return members;
}

std::string this_host() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0) return "unknown";
  return name;
}

std::string this_boot() {
  std::ifstream in("/proc/sys/kernel/random/boot_id");
  std::string id;
  std::getline(in, id);
  return id;
}

bool is_executable_file(const std::string& path) {
  struct stat info {};
  return ::stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode) &&
         ::access(path.c_str(), X_OK) == 0;
}

// The file execve() should run, or an empty string with `error` set.
std::string resolve_program(const ProcessRequest& request, std::string& error) {
  const std::string& name = request.argv.front();
  if (name.find('/') != std::string::npos) return name;  // relative paths: to working_dir
  return find_program(name, request.extra_env, error);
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

// Polls until no member of group `pgid` but `except` (an unreaped leader) is left, or the deadline.
bool wait_group_gone(long pgid, long except, Clock::time_point deadline) {
  auto pause = std::chrono::milliseconds(1);
  for (;;) {
    bool any = false;
    for (const auto& member : live_group_members(pgid)) any = any || member.first != except;
    if (!any) return true;
    if (Clock::now() >= deadline) return false;
    std::this_thread::sleep_for(pause);
    pause = std::min(pause * 2, std::chrono::milliseconds(50));
  }
}

// SIGTERM to the group, up to kill_grace_s for it to go, then SIGKILL.
void terminate_group(long pgid, long except, double kill_grace_s) {
  ::kill(static_cast<pid_t>(-pgid), SIGTERM);
  if (!wait_group_gone(pgid, except, after(Clock::now(), kill_grace_s))) {
    ::kill(static_cast<pid_t>(-pgid), SIGKILL);
    wait_group_gone(pgid, except, after(Clock::now(), 5.0));
  }
}

void record_process(const std::string& path, pid_t pid) {
  const ProcStat stat = read_proc_stat(pid);
  write_own_file(path, "pid=" + std::to_string(pid) + "\npgid=" + std::to_string(pid) +
                           "\nstart_ticks=" + std::to_string(stat.start_ticks) +
                           "\nboot=" + this_boot() + "\nhost=" + this_host() + "\n");
}

// True once request_batch_stop() was called, for a request that stops on it.
bool stop_wanted(const ProcessRequest& request) {
  return request.stop_on_interrupt && batch_stop_requested();
}

}  // namespace

std::string find_program(const std::string& name,
                         const std::map<std::string, std::string>& extra_env, std::string& error) {
  if (name.empty()) {
    error = "the program name (argv[0]) is empty";
    return {};
  }
  if (name.find('/') != std::string::npos) {
    if (is_executable_file(name)) return name;
    error = "'" + name + "' " +
            (std::filesystem::exists(name) ? "is not an executable file" : "does not exist");
    return {};
  }
  std::string path;
  if (const auto it = extra_env.find("PATH"); it != extra_env.end())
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

int create_own_file(const std::string& path) {
  constexpr int flags = O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC | O_NOFOLLOW;
  int fd = ::open(path.c_str(), flags, 0644);
  if (fd < 0 && (errno == ELOOP || errno == ENXIO || errno == EISDIR || errno == EACCES)) {
    // A symlink (or fifo, socket...) at that name: replace the name, never touch what it names.
    struct stat info {};
    if (::lstat(path.c_str(), &info) == 0 && !S_ISREG(info.st_mode) && !S_ISDIR(info.st_mode) &&
        ::unlink(path.c_str()) == 0)
      fd = ::open(path.c_str(), flags | O_EXCL, 0644);
  }
  if (fd < 0) throw Error("cannot create '" + path + "': " + std::strerror(errno));
  return fd;
}

void write_own_file(const std::string& path, const std::string& text) {
  Fd fd(create_own_file(path));
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd.get(), text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw Error("cannot write '" + path + "': " + std::strerror(errno));
    done += static_cast<std::size_t>(n);
  }
}

std::string end_recorded_process(const std::string& process_file, double kill_grace_s) {
  const FileText record = read_file_tail(process_file, 64 * 1024);
  if (!record.found) return {};
  std::map<std::string, std::string> fields;
  std::istringstream in(record.text);
  for (std::string line; std::getline(in, line);) {
    const std::size_t eq = line.find('=');
    if (eq != std::string::npos) fields[line.substr(0, eq)] = line.substr(eq + 1);
  }
  std::error_code ignored;
  if (fields["host"] != this_host()) return {};  // another machine's: cannot be checked here
  const long pgid = std::atol(fields["pgid"].c_str());
  const unsigned long long start = std::strtoull(fields["start_ticks"].c_str(), nullptr, 10);
  if (pgid <= 1 || fields["boot"] != this_boot()) {  // rebooted since: nothing of it runs
    std::filesystem::remove(process_file, ignored);
    return {};
  }
  // Really that pipeline: its leader with the recorded start time, or (the leader gone) members
  // that started after it; a pid reused since belongs to a process that started later.
  const ProcStat leader = read_proc_stat(pgid);
  const auto members = live_group_members(pgid);
  bool ours = !members.empty();
  if (leader.alive()) ours = ours && leader.start_ticks == start;
  for (const auto& member : members) ours = ours && member.second.start_ticks >= start;
  if (ours) terminate_group(pgid, 0, kill_grace_s);
  std::filesystem::remove(process_file, ignored);
  if (!ours) return {};
  return "ended process group " + std::to_string(pgid) + " (" + std::to_string(members.size()) +
         " process" + (members.size() == 1 ? "" : "es") + ") that an earlier pantopt left running";
}

ProcessOutcome run_process(const ProcessRequest& request) {
  ProcessOutcome outcome;
  const auto start = Clock::now();
  if (request.argv.empty()) {
    outcome.error = "no program given (empty argv)";
    return outcome;
  }
  if (stop_wanted(request)) {
    outcome.end = ProcessEnd::interrupted;
    return outcome;
  }
  const std::string program = resolve_program(request, outcome.error);
  if (program.empty()) return outcome;
  if (!request.process_file.empty()) {
    const std::string note = end_recorded_process(request.process_file, request.kill_grace_s);
    if (!note.empty())
      std::cerr << "pantopt: " + (request.working_dir.empty() ? "." : request.working_dir) + ": " +
                       note + "\n";
  }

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
  if (!request.process_file.empty()) {
    try {
      record_process(request.process_file, pid);
    } catch (const Error&) {  // a run without a record is still a run
    }
  }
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
  bool interrupted = false;
  if (got == static_cast<ssize_t>(sizeof exec_errno)) {
    outcome.error =
        "cannot run '" + program + "' in '" + working_dir + "': " + std::strerror(exec_errno);
  } else {
    const auto deadline = after(start, request.timeout_s);
    bool ended = false;
    while (!ended && Clock::now() < deadline && !stop_wanted(request))
      ended = wait_until(pid, std::min(deadline, after(Clock::now(), 0.05)));
    if (!ended) {
      (stop_wanted(request) ? interrupted : timed_out) = true;
      ::kill(-pid, SIGTERM);
      wait_until(pid, after(Clock::now(), request.kill_grace_s));
    }
  }
  // Whatever the group left behind after a timeout or stop (children that ignore SIGTERM) goes
  // now, while the unreaped leader still holds the group id; after a normal end, background
  // children get SIGTERM first.
  if (timed_out || interrupted) {
    ::kill(-pid, SIGKILL);
    wait_group_gone(pid, pid, after(Clock::now(), 5.0));  // none left when this returns
  } else
    terminate_group(pid, pid, request.kill_grace_s);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!request.process_file.empty()) {
    std::error_code ignored;
    std::filesystem::remove(request.process_file, ignored);
  }
  outcome.elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
  if (!outcome.error.empty()) return outcome;
  if (interrupted) {
    outcome.end = ProcessEnd::interrupted;
    outcome.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  } else if (timed_out) {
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

void remove_run_file(const std::string& dir, const std::string& relative) {
  const std::vector<std::string> parts = path_parts(relative);
  std::string problem;
  const Fd folder(open_folder_of(dir, parts, problem));
  if (folder.get() < 0) return;
  if (::unlinkat(folder.get(), parts.back().c_str(), 0) != 0 && errno == EISDIR)
    ::unlinkat(folder.get(), parts.back().c_str(), AT_REMOVEDIR);  // an empty folder only
}

FileText read_regular_file(const std::string& dir, const std::string& relative,
                           std::size_t max_bytes) {
  FileText file;
  std::uintmax_t size_bytes = 0;
  const Fd fd(open_for_reading(dir, relative, file, size_bytes));
  if (fd.get() < 0) return file;
  // One byte more than fstat's size tells a file that grew past the limit since.
  file.text = size_bytes > max_bytes ? std::string() : read_at(fd.get(), 0, size_bytes + 1);
  if (size_bytes > max_bytes || file.text.size() > max_bytes) {
    file.problem = too_big(std::max<std::uintmax_t>(size_bytes, file.text.size()), max_bytes);
    file.text.clear();
  }
  return file;
}

FileText read_file_tail(const std::string& path, std::size_t max_bytes) {
  const std::filesystem::path file_path(path);
  FileText file;
  std::uintmax_t size_bytes = 0;
  const Fd fd(open_for_reading(file_path.parent_path().string(), file_path.filename().string(),
                               file, size_bytes));
  if (fd.get() < 0) return file;
  const std::uintmax_t start = size_bytes > max_bytes ? size_bytes - max_bytes : 0;
  file.text = read_at(fd.get(), static_cast<off_t>(start), size_bytes - start);
  if (start > 0) {
    const std::size_t newline = file.text.find('\n');
    file.text.erase(0, newline == std::string::npos ? file.text.size() : newline + 1);
  }
  return file;
}

std::string last_line_of_file(const std::string& path) {
  const std::string text = read_file_tail(path, 64 * 1024).text;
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
