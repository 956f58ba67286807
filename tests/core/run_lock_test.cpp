#include "pantopt/core/run_lock.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "pantopt/core/error.hpp"
#include "support/temp_dir.hpp"
#include "support/text_files.hpp"

namespace pantopt {
namespace {

std::string error_of(const std::string& store) {
  try {
    RunLock::acquire(store, LockHolder::run);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(RunLock, ASecondLockOnTheStoreIsRefusedNamingTheHolder) {
  test_support::TempDir dir;
  const std::string store = dir.file("study.db");
  const RunLock held = RunLock::acquire(store, LockHolder::run);
  EXPECT_EQ(held.path(), store + ".lock");
  const std::string message = error_of(store);
  EXPECT_NE(message.find("the store " + store + " is in use by pantopt run (pid " +
                         std::to_string(::getpid()) + " on "),
            std::string::npos)
      << message;
  EXPECT_NE(message.find(", started "), std::string::npos) << message;
  // Another store is free.
  EXPECT_EQ(error_of(dir.file("other.db")), "");
}

// `link.db -> study.db` locked link.db.lock: two runs worked on one store at once.
TEST(RunLock, AStoreReachedThroughASymlinkHasTheSameLock) {
  test_support::TempDir dir;
  const std::string store = dir.file("study.db");
  const std::string link = dir.file("link.db");
  std::filesystem::create_symlink("study.db", link);  // dangling: no store yet
  {
    const RunLock held = RunLock::acquire(link, LockHolder::run);
    EXPECT_EQ(held.path(), store + ".lock");
    EXPECT_NE(error_of(store).find("the store " + store + " is in use by pantopt run"),
              std::string::npos);
  }
  std::ofstream(store) << "";  // the store exists now
  const RunLock held = RunLock::acquire(store, LockHolder::run);
  const std::string message = error_of(link);
  EXPECT_NE(message.find("the store " + link + " (" + store + ") is in use by pantopt run"),
            std::string::npos)
      << message;
  std::filesystem::create_directories(dir.file("folder"));
  std::filesystem::create_symlink(dir.file("."), dir.file("folder/up"));
  EXPECT_NE(error_of(dir.file("folder/up/link.db")), "");
}

TEST(RunLock, ASecondLockOnAWorkDirIsRefusedNamingTheHolderAndItsStore) {
  test_support::TempDir dir;
  const std::string work_dir = dir.file("runs/shared");  // created by the lock
  const std::optional<RunLock> held = RunLock::acquire_work_dir(work_dir, "a.db");
  ASSERT_TRUE(held.has_value());  // a local file system
  EXPECT_EQ(held->path(), work_dir + "/.pantopt-run.lock");
  EXPECT_EQ(held->taken_over_from(), "");
  std::string message;
  try {
    RunLock::acquire_work_dir(work_dir, "b.db");
  } catch (const Error& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("the work_dir " + work_dir + " is in use by pantopt run (pid " +
                         std::to_string(::getpid()) + " on "),
            std::string::npos)
      << message;
  EXPECT_NE(message.find(", store a.db)"), std::string::npos) << message;
  EXPECT_NE(message.find("give each campaign its own [campaign] work_dir"), std::string::npos)
      << message;
  // The store's lock and another work_dir are separate locks.
  EXPECT_EQ(error_of(dir.file("a.db")), "");
  EXPECT_TRUE(RunLock::acquire_work_dir(dir.file("runs/other"), "b.db").has_value());
}

TEST(RunLock, AWorkDirThatCannotBeCreatedIsNamed) {
  test_support::TempDir dir;
  const std::string file = dir.file("plain-file");
  std::ofstream(file) << "x";
  try {
    RunLock::acquire_work_dir(file + "/runs", "a.db");
    FAIL() << "a work_dir below a file was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot create the work_dir " + file + "/runs: "),
              std::string::npos)
        << e.what();
  }
}

TEST(RunLock, NetworkFileSystemsAreToldFromLocalOnes) {
  EXPECT_EQ(network_file_system_kind(0x6969), "nfs");        // NFS_SUPER_MAGIC
  EXPECT_EQ(network_file_system_kind(0xFF534D42L), "cifs");  // CIFS_MAGIC_NUMBER
  EXPECT_EQ(network_file_system_kind(0x0BD00BD0), "lustre");
  EXPECT_EQ(network_file_system_kind(0xEF53), "");      // ext4
  EXPECT_EQ(network_file_system_kind(0x01021994), "");  // tmpfs
  EXPECT_EQ(network_file_system_kind(0x794C7630), "");  // overlayfs (containers)
  test_support::TempDir dir;
  EXPECT_EQ(network_file_system_of(dir.file("not/yet/created/study.db")), "");
}

TEST(RunLock, ReleasedWhenTheHolderGoesAndWhenMoved) {
  test_support::TempDir dir;
  const std::string store = dir.file("study.db");
  {
    RunLock first = RunLock::acquire(store, LockHolder::run);
    RunLock moved = std::move(first);  // still held, once
    EXPECT_NE(error_of(store), "");
  }
  EXPECT_EQ(error_of(store), "");  // and the lock file stays, harmless
  EXPECT_TRUE(std::filesystem::exists(store + ".lock"));
}

TEST(RunLock, AMovedLockOutlivesTheLockItWasMovedFrom) {
  test_support::TempDir dir;
  const std::string store = dir.file("study.db");
  std::optional<RunLock> first(RunLock::acquire(store, LockHolder::run));
  RunLock moved = std::move(*first);
  first.reset();  // the moved-from lock goes: the lock stays with `moved`
  EXPECT_NE(error_of(store), "");
  std::optional<RunLock> assigned(RunLock::acquire(dir.file("other.db"), LockHolder::run));
  *assigned = std::move(moved);  // gives up other.db's lock, takes study.db's
  EXPECT_EQ(assigned->path(), store + ".lock");
  EXPECT_EQ(error_of(dir.file("other.db")), "");
  EXPECT_NE(error_of(store), "");
  assigned.reset();
  EXPECT_EQ(error_of(store), "");
}

// A clean release empties the lock file; a holder killed with SIGKILL leaves its note, and the
// next lock says whose lock it took over.
TEST(RunLock, ALockOfAKilledHolderIsTakenOverNamingIt) {
  test_support::TempDir dir;
  const std::string store = dir.file("study.db");
  { const RunLock clean = RunLock::acquire(store, LockHolder::run); }
  EXPECT_EQ(RunLock::acquire(store, LockHolder::run).taken_over_from(), "");

  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t holder = ::fork();
  ASSERT_GE(holder, 0);
  if (holder == 0) {  // the child holds the lock until it is killed
    const RunLock held = RunLock::acquire(store, LockHolder::run);
    const char byte = 'x';
    if (::write(ready[1], &byte, 1) != 1) ::_exit(1);
    for (;;) ::pause();
  }
  char byte = 0;
  ASSERT_EQ(::read(ready[0], &byte, 1), 1);
  ::close(ready[0]);
  ::close(ready[1]);
  EXPECT_NE(error_of(store), "");  // held by the child
  ::kill(holder, SIGKILL);
  int status = 0;
  ASSERT_EQ(::waitpid(holder, &status, 0), holder);
  const RunLock next = RunLock::acquire(store, LockHolder::run);
  EXPECT_EQ(next.taken_over_from().rfind("pantopt run, pid " + std::to_string(holder) + " on ", 0),
            0u)
      << next.taken_over_from();
  EXPECT_NE(next.taken_over_from().find(", started 20"), std::string::npos)
      << next.taken_over_from();
}

// `pantopt import` takes the store's lock too: a refusal names the command that holds it.
TEST(RunLock, AnImportHoldingTheLockIsNamedAsAnImport) {
  test_support::TempDir dir;
  const std::string store = dir.file("study.db");
  const RunLock held = RunLock::acquire(store, LockHolder::import);
  const std::string message = error_of(store);
  EXPECT_EQ(message.rfind("the store " + store + " is in use by pantopt import (pid " +
                              std::to_string(::getpid()) + " on ",
                          0),
            0u)
      << message;
  EXPECT_NE(message.find(", started 20"), std::string::npos) << message;
}

// A note an older pantopt wrote has no command: its holder is "another pantopt process".
TEST(RunLock, ANoteWithoutACommandIsNamedAsAnotherPantoptProcess) {
  test_support::TempDir dir;
  const std::string store = dir.file("study.db");
  const int fd = ::open((store + ".lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);  // held, as by that older pantopt
  const std::string old_note = "pid 77 on old-host, started 2025-01-02T03:04:05Z\n";
  ASSERT_EQ(::write(fd, old_note.data(), old_note.size()), static_cast<ssize_t>(old_note.size()));
  EXPECT_EQ(error_of(store), "the store " + store +
                                 " is in use by another pantopt process (pid 77 on old-host, "
                                 "started 2025-01-02T03:04:05Z); wait for it to finish or stop "
                                 "it, then run again");
  ASSERT_EQ(::ftruncate(fd, 0), 0);
  EXPECT_EQ(error_of(store), "the store " + store +
                                 " is in use by another pantopt process (holder unknown); wait "
                                 "for it to finish or stop it, then run again");
  ::close(fd);
}

// A killed run leaves its note; an import in between took the lock and released it empty, so the
// next run no longer said that it took a killed run's lock over. The import passes the note on.
TEST(RunLock, AnImportPassesOnTheNoteOfAKilledRun) {
  test_support::TempDir dir;
  const std::string store = dir.file("study.db");
  const std::string killed = "pantopt run, pid 4242 on node7, started 2026-12-17T10:00:00Z";
  std::ofstream(store + ".lock") << killed << "\n";  // what a killed run leaves (no flock)
  { const RunLock importing = RunLock::acquire(store, LockHolder::import); }
  EXPECT_EQ(test_support::read_text(store + ".lock"), killed + "\n");
  // A run that fails before it reports the takeover (a store whose results no longer apply)
  // passes the note on too.
  {
    const RunLock failing = RunLock::acquire(store, LockHolder::run);
    EXPECT_EQ(failing.taken_over_from(), killed);
  }
  EXPECT_EQ(test_support::read_text(store + ".lock"), killed + "\n");
  {
    RunLock run = RunLock::acquire(store, LockHolder::run);
    EXPECT_EQ(run.taken_over_from(), killed);
    run.takeover_reported();
  }
  // The run reported it and released the lock: an import then leaves it empty, and the next run
  // took over none.
  { const RunLock importing = RunLock::acquire(store, LockHolder::import); }
  EXPECT_EQ(test_support::read_text(store + ".lock"), "");
  EXPECT_EQ(RunLock::acquire(store, LockHolder::run).taken_over_from(), "");
}

TEST(RunLock, AStoreInAMissingFolderNamesTheLockFile) {
  test_support::TempDir dir;
  const std::string store = dir.file("missing/study.db");
  const std::string message = error_of(store);
  EXPECT_NE(message.find("cannot create the run lock " + store + ".lock: "), std::string::npos)
      << message;
}

}  // namespace
}  // namespace pantopt
