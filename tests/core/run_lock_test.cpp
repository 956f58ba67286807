#include "pantopt/core/run_lock.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "pantopt/core/error.hpp"
#include "support/temp_dir.hpp"

namespace pantopt {
namespace {

std::string error_of(const std::string& store) {
  try {
    RunLock::acquire(store);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(RunLock, ASecondLockOnTheStoreIsRefusedNamingTheHolder) {
  test_support::TempDir dir;
  const std::string store = dir.file("study.db");
  const RunLock held = RunLock::acquire(store);
  EXPECT_EQ(held.path(), store + ".lock");
  const std::string message = error_of(store);
  EXPECT_NE(message.find("the store " + store + " is in use by another pantopt run (pid " +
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
    const RunLock held = RunLock::acquire(link);
    EXPECT_EQ(held.path(), store + ".lock");
    EXPECT_NE(error_of(store).find("the store " + store + " is in use by another pantopt run"),
              std::string::npos);
  }
  std::ofstream(store) << "";  // the store exists now
  const RunLock held = RunLock::acquire(store);
  const std::string message = error_of(link);
  EXPECT_NE(message.find("the store " + link + " (" + store + ") is in use by another pantopt run"),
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
  EXPECT_NE(message.find("the work_dir " + work_dir + " is in use by another pantopt run (pid " +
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
    RunLock first = RunLock::acquire(store);
    RunLock moved = std::move(first);  // still held, once
    EXPECT_NE(error_of(store), "");
  }
  EXPECT_EQ(error_of(store), "");  // and the lock file stays, harmless
  EXPECT_TRUE(std::filesystem::exists(store + ".lock"));
}

TEST(RunLock, AMovedLockOutlivesTheLockItWasMovedFrom) {
  test_support::TempDir dir;
  const std::string store = dir.file("study.db");
  std::optional<RunLock> first(RunLock::acquire(store));
  RunLock moved = std::move(*first);
  first.reset();  // the moved-from lock goes: the lock stays with `moved`
  EXPECT_NE(error_of(store), "");
  std::optional<RunLock> assigned(RunLock::acquire(dir.file("other.db")));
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
  { const RunLock clean = RunLock::acquire(store); }
  EXPECT_EQ(RunLock::acquire(store).taken_over_from(), "");

  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t holder = ::fork();
  ASSERT_GE(holder, 0);
  if (holder == 0) {  // the child holds the lock until it is killed
    const RunLock held = RunLock::acquire(store);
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
  const RunLock next = RunLock::acquire(store);
  EXPECT_EQ(next.taken_over_from().rfind("pid " + std::to_string(holder) + " on ", 0), 0u)
      << next.taken_over_from();
  EXPECT_NE(next.taken_over_from().find(", started 20"), std::string::npos)
      << next.taken_over_from();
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
