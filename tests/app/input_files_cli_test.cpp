// Input files that are not regular files: a FIFO that nobody writes to (which blocked pantopt for
// good), a directory or a device named as a campaign file, a table to import or a model file is
// refused at once, naming the file and what it is, with exit status 1. Each run is killed after 20
// s, so a regression fails instead of hanging.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <string>
#include <vector>

#include "support/pantopt_process.hpp"

namespace pantopt::test_support {
namespace {

constexpr double kTimeoutS = 20.0;

void expect_refused(const CliWorkspace& work, const std::vector<std::string>& args,
                    const std::string& message) {
  const CliResult r = work.run(args, kTimeoutS);
  EXPECT_FALSE(r.timed_out) << "pantopt " << args.front() << " blocked";
  EXPECT_EQ(r.exit_status, 1) << r.err;
  EXPECT_EQ(r.err, "pantopt: error: " + message + "\n");
  EXPECT_EQ(r.out, "");
}

TEST(InputFilesCli, AFifoCampaignFileIsRefusedWithoutBlocking) {
  CliWorkspace work;
  ASSERT_EQ(::mkfifo(work.file("f.toml").c_str(), 0644), 0);
  expect_refused(work, {"run", "f.toml"},
                 "campaign file 'f.toml' is a FIFO that nobody writes to (nothing to read)");
}

TEST(InputFilesCli, AFifoOrDeviceTableIsRefusedByImportAndNoStoreIsMade) {
  CliWorkspace work;
  ASSERT_EQ(::mkfifo(work.file("table.csv").c_str(), 0644), 0);
  expect_refused(work, {"import", "--store", "s.db", "table.csv"},
                 "evaluations table 'table.csv' is a FIFO that nobody writes to (nothing to read)");
  // /dev/null was read as an empty table, imported as an empty campaign "import:null".
  expect_refused(work, {"import", "--store", "s.db", "/dev/null"},
                 "evaluations table '/dev/null' is a character device, not a regular file");
  EXPECT_FALSE(std::filesystem::exists(work.file("s.db")));
}

// SQLite failed on it with "disk I/O error" (and its read-only open blocks on a FIFO).
TEST(InputFilesCli, AFifoOrFolderAsTheStoreIsNamed) {
  CliWorkspace work;
  ASSERT_EQ(::mkfifo(work.file("f.db").c_str(), 0644), 0);
  const std::string fifo = "results store 'f.db' is a FIFO, not a regular file";
  expect_refused(work, {"status", "--store", "f.db"}, fifo);
  expect_refused(work, {"export", "--store", "f.db"}, fifo);
  expect_refused(work, {"import", "--store", "f.db", paper_table()}, fifo);
  std::filesystem::create_directory(work.file("d.db"));
  expect_refused(work, {"fit", "--store", "d.db"},
                 "results store 'd.db' is a directory, not a regular file");
}

TEST(InputFilesCli, AFifoModelFileIsRefusedByEvalAndMbs) {
  CliWorkspace work;
  ASSERT_EQ(::mkfifo(work.file("p.toml").c_str(), 0644), 0);
  expect_refused(
      work, {"eval", "--angle", "0", "--direction", "downstream", "--parameters", "p.toml"},
      "model parameters file 'p.toml' is a FIFO that nobody writes to (nothing to read)");
  work.write("loads.json", R"({"components": {"panhead": {"Fz_N": 10}}})");
  expect_refused(work, {"mbs", "--geometry", "p.toml", "--loads", "loads.json"},
                 "pantograph geometry 'p.toml' is a FIFO that nobody writes to (nothing to read)");
  expect_refused(work, {"mbs", "--loads", "p.toml"},
                 "component loads file 'p.toml' is a FIFO that nobody writes to (nothing to read)");
}

TEST(InputFilesCli, AFolderAsAModelFileIsNamedAsAFolder) {
  CliWorkspace work;
  std::filesystem::create_directory(work.file("params"));
  expect_refused(work,
                 {"eval", "--angle", "0", "--direction", "downstream", "--parameters", "params"},
                 "model parameters file 'params' is a directory, not a regular file");
}

}  // namespace
}  // namespace pantopt::test_support
