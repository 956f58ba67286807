// RunLock: the one `pantopt run` working on a results store at a time. Two coordinators on one
// store would evaluate every point twice, at once, in the same run directories, and stop on each
// other's results; the second is refused instead. `pantopt import` takes it too: rows imported
// under a run would change the results it works on.
//
// The lock is an exclusive flock(2) on a file beside the store, `<store>.lock` for the store's
// real path (symlinks resolved: `link.db -> study.db` locks `study.db.lock`, so a second run
// reaching the store through another name is refused too), which holds the holder's note for the
// message: its command, pid, host and start time ("pantopt import, pid 4242 on host, started
// 2026-12-17T10:00:00Z"; a note of an older pantopt, without the command, is named "another
// pantopt process"). The kernel drops it when the process ends however
// it ends (SIGKILL included), so a killed run never leaves a stale lock; the file itself stays,
// and a clean release empties it, so a note found by the next holder names a run that ended
// without releasing the lock (killed, or its machine went down): taken_over_from(). Until the
// holder says it reported that (takeover_reported(), which `pantopt run` calls once it printed
// it), its clean release writes the note back: an import, or a run that fails before it reports,
// passes it on, so the next run still says whose lock it took over. It
// is not the store file: closing any descriptor of an SQLite file would drop SQLite's own POSIX
// locks. Like SQLite's WAL, flock needs a local file system: a store on a network file system
// (NFS, SMB/CIFS, Lustre, GPFS, Ceph, AFS, 9p) is refused before anything is written to it.
//
// A second lock of the same kind is on the campaign's work_dir, `<work_dir>/.pantopt-run.lock`:
// run directories are named by the design point alone (`<work_dir>/<point_id>`), so two
// campaigns with different stores but one work_dir would run the same point in one run directory
// and end each other's programs as leftovers; the second run is refused instead. It is skipped
// when the work_dir is on a network file system (flock is unreliable there; cluster jobs keep
// their run directories on one), where the store's lock still holds.
//
// Example:
//   RunLock lock = RunLock::acquire("study.db", LockHolder::run);  // throws Error when held
//   std::optional<RunLock> work = RunLock::acquire_work_dir("study.work", "study.db");
//   // ... run the campaign; the locks are released when they go out of scope
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>

namespace pantopt {

// Who takes a store's lock: its note names the command ("pantopt run", "pantopt import").
enum class LockHolder { run, import };

class RunLock {
 public:
  // Throws pantopt::Error naming the store and the holder (its command, pid, host and start time:
  // "in use by pantopt import (pid 4242 on host, started ...)") when another process holds the
  // lock, naming the file system when the store's folder is on a network file system, or naming
  // the lock file when it cannot be created.
  static RunLock acquire(const std::string& store_path, LockHolder holder);
  // The lock of a work_dir (created when missing), its note naming `store_path`; std::nullopt on a
  // network file system. Throws pantopt::Error naming the work_dir and its holder when another
  // process holds it, or naming the folder or lock file when it cannot be created.
  static std::optional<RunLock> acquire_work_dir(const std::string& work_dir,
                                                 const std::string& store_path);

  RunLock(RunLock&& other) noexcept;
  RunLock& operator=(RunLock&& other) noexcept;
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;
  ~RunLock();

  const std::string& path() const { return path_; }  // the lock file
  // The note of the run whose lock this one took over ("pantopt run, pid 4242 on host, started
  // 2026-12-17T10:00:00Z"): a run that ended without releasing it (or an import that passed such a
  // note on). Empty when the last holder released it, or there was none.
  const std::string& taken_over_from() const { return taken_over_from_; }
  // Said to the user: the release empties the file. Until then the note taken over is passed on
  // at release, so that a run that fails before it says so (or an import, which never does)
  // leaves it for the next run.
  void takeover_reported() { takeover_reported_ = true; }

 private:
  // Takes an exclusive flock on `path`, writing `holder`'s note (with `store_path` when given);
  // throws pantopt::Error(in_use("pantopt run (pid ...)")) when another process holds it.
  static RunLock lock_file(const std::string& path, LockHolder holder,
                           const std::function<std::string(const std::string&)>& in_use,
                           const std::string& store_path = {});
  RunLock(std::string path, int fd, std::string taken_over_from)
      : path_(std::move(path)), fd_(fd), taken_over_from_(std::move(taken_over_from)) {}
  void release();
  std::string path_;
  int fd_ = -1;
  std::string taken_over_from_;
  bool takeover_reported_ = false;  // else the release writes taken_over_from_ back
};

// The kind of network file system with statfs(2) magic number `magic` ("nfs", "cifs", "lustre",
// ...), empty for any other; and of the file system holding `path` (empty when it cannot be told).
std::string network_file_system_kind(long magic);
std::string network_file_system_of(const std::string& path);

}  // namespace pantopt
