#include "pantopt/core/run_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/vfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <functional>
#include <utility>

#include "pantopt/core/error.hpp"

namespace pantopt {
namespace {

std::string read_all(int fd) {
  std::string text;
  char buffer[256];
  ::lseek(fd, 0, SEEK_SET);
  for (ssize_t n; (n = ::read(fd, buffer, sizeof buffer)) > 0;)
    text.append(buffer, static_cast<std::size_t>(n));
  while (!text.empty() && (text.back() == '\n' || text.back() == '\0')) text.pop_back();
  return text;
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  ::gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

std::string host_name() {
  char name[256] = {};
  return ::gethostname(name, sizeof name - 1) == 0 ? name : "unknown host";
}

// The store's real path: every symlink resolved, one at the store's own name too even when what it
// names does not exist yet (SQLite creates the store through it), so that every name of one store
// gives one lock file.
std::filesystem::path real_store_path(const std::string& store_path) {
  namespace fs = std::filesystem;
  std::error_code error;
  fs::path path = fs::absolute(store_path, error);
  for (int hops = 0; hops < 40 && fs::is_symlink(path, error); ++hops)
    path = path.parent_path() / fs::read_symlink(path, error);
  const fs::path real = fs::weakly_canonical(path, error);
  return error ? path.lexically_normal() : real;
}

std::string command_of(LockHolder holder) {
  return holder == LockHolder::import ? "pantopt import" : "pantopt run";
}

// The holder a note names, for a refusal: "pantopt import (pid 4242 on host, started ...)" from
// "pantopt import, pid 4242 on host, started ..."; a note without the command (an older pantopt
// wrote it) as "another pantopt process (pid ...)".
std::string holder_named(const std::string& note) {
  if (note.empty()) return "another pantopt process (holder unknown)";
  const auto comma = note.find(", ");
  if (note.rfind("pantopt ", 0) == 0 && comma != std::string::npos)
    return note.substr(0, comma) + " (" + note.substr(comma + 2) + ")";
  return "another pantopt process (" + note + ")";
}

}  // namespace

std::string network_file_system_kind(long magic) {
  switch (static_cast<unsigned long>(magic) & 0xFFFFFFFFUL) {
    case 0x6969UL:
      return "nfs";
    case 0x517BUL:
      return "smb";
    case 0xFF534D42UL:
      return "cifs";
    case 0xFE534D42UL:
      return "smb2";
    case 0x0BD00BD0UL:
      return "lustre";
    case 0x47504653UL:
      return "gpfs";
    case 0x00C36400UL:
      return "ceph";
    case 0x5346414FUL:
      return "afs";
    case 0x01021997UL:
      return "9p";
    default:
      return {};
  }
}

std::string network_file_system_of(const std::string& path) {
  std::filesystem::path folder = std::filesystem::absolute(path);
  struct statfs info {};
  while (::statfs(folder.c_str(), &info) != 0) {
    if (folder == folder.root_path() || folder.empty()) return {};
    folder = folder.parent_path();  // not created yet: its nearest existing folder
  }
  return network_file_system_kind(static_cast<long>(info.f_type));
}

RunLock RunLock::acquire(const std::string& store_path, LockHolder holder) {
  const std::string real = real_store_path(store_path).string();
  const std::string named = store_path + (real == store_path ? "" : " (" + real + ")");
  const std::string network = network_file_system_of(real);  // where the link leads
  if (!network.empty())
    throw Error("the store " + named + " is on a network file system (" + network +
                "), where SQLite's WAL journal and file locks are unsafe: put the store on a "
                "local disk of the host running pantopt (e.g. /var/tmp/$USER/study.db); the run "
                "directories ([campaign] work_dir) may stay on the shared file system");
  return lock_file(real + ".lock", holder, [&](const std::string& in_use_by) {
    return "the store " + named + " is in use by " + in_use_by +
           "; wait for it to finish or stop it, then run again";
  });
}

std::optional<RunLock> RunLock::acquire_work_dir(const std::string& work_dir,
                                                 const std::string& store_path) {
  if (!network_file_system_of(work_dir).empty()) return std::nullopt;
  std::error_code error;
  std::filesystem::create_directories(work_dir, error);
  if (error) throw Error("cannot create the work_dir " + work_dir + ": " + error.message());
  RunLock lock = lock_file(
      (std::filesystem::path(work_dir) / ".pantopt-run.lock").string(), LockHolder::run,
      [&](const std::string& in_use_by) {
        return "the work_dir " + work_dir + " is in use by " + in_use_by +
               ": run directories are named by the design point alone, so two campaigns "
               "running in one work_dir would run and end each other's evaluations; give each "
               "campaign its own [campaign] work_dir, or wait for the other run to finish";
      },
      store_path);
  lock.taken_over_from_.clear();  // the store's lock says whether a run ended unreleased
  return lock;
}

RunLock RunLock::lock_file(const std::string& path, LockHolder holder,
                           const std::function<std::string(const std::string&)>& in_use,
                           const std::string& store_path) {
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd < 0) throw Error("cannot create the run lock " + path + ": " + std::strerror(errno));
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    const std::string note = read_all(fd);
    ::close(fd);
    if (error == EWOULDBLOCK) throw Error(in_use(holder_named(note)));
    throw Error("cannot lock " + path + ": " + std::strerror(error));
  }
  std::string previous = read_all(fd);  // a clean release leaves the file empty
  const std::string note = command_of(holder) + ", pid " + std::to_string(::getpid()) + " on " +
                           host_name() + ", started " + utc_now() +
                           (store_path.empty() ? "" : ", store " + store_path) + "\n";
  if (::ftruncate(fd, 0) != 0 ||
      ::pwrite(fd, note.data(), note.size(), 0) != static_cast<ssize_t>(note.size())) {
    // The lock holds without the note; only the message of a refused run is poorer.
  }
  return RunLock(path, fd, std::move(previous));
}

RunLock::RunLock(RunLock&& other) noexcept
    : path_(std::move(other.path_)),
      fd_(std::exchange(other.fd_, -1)),
      taken_over_from_(std::move(other.taken_over_from_)),
      takeover_reported_(other.takeover_reported_) {}

RunLock& RunLock::operator=(RunLock&& other) noexcept {
  if (this != &other) {
    release();
    path_ = std::move(other.path_);
    fd_ = std::exchange(other.fd_, -1);
    taken_over_from_ = std::move(other.taken_over_from_);
    takeover_reported_ = other.takeover_reported_;
  }
  return *this;
}

RunLock::~RunLock() { release(); }

void RunLock::release() {
  if (fd_ < 0) return;
  // An empty file tells the next holder that this run ended cleanly; a failure to empty it only
  // makes the next run say that it took the lock over. A takeover not reported (an import never
  // reports one: the next run is to) is passed on: its note replaces this holder's.
  const std::string note =
      takeover_reported_ || taken_over_from_.empty() ? "" : taken_over_from_ + "\n";
  if (!note.empty() &&
      ::pwrite(fd_, note.data(), note.size(), 0) != static_cast<ssize_t>(note.size())) {
    // Not passed on: the next run does not say that it took a killed run's lock over.
  }
  if (::ftruncate(fd_, static_cast<off_t>(note.size())) != 0) {
  }
  ::close(fd_);  // closing the descriptor releases the flock
  fd_ = -1;
}

}  // namespace pantopt
