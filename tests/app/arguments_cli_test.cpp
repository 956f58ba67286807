// pantopt's command line itself: --help everywhere, bad arguments exit 2 with a one-line reason,
// values checked after parsing and missing files exit 1 naming what is wrong.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>

#include "pantopt/core/version.hpp"
#include "support/pantopt_process.hpp"

namespace pantopt::test_support {
namespace {

// A failure the user can read: nothing on stdout, exactly one line on stderr starting "pantopt:".
void expect_one_line_reason(const CliResult& r) {
  EXPECT_TRUE(r.out.empty()) << r.out;
  const auto lines = split_lines(r.err);
  ASSERT_EQ(lines.size(), 1u) << r.err;
  EXPECT_EQ(lines[0].rfind("pantopt:", 0), 0u) << r.err;
}

TEST(ArgumentsCli, EveryCommandHasHelp) {
  CliWorkspace work;
  const std::vector<std::pair<std::string, std::string>> commands{{"", "import"},
                                                                  {"import", "--store"},
                                                                  {"fit", "--model"},
                                                                  {"optimize", "--window"},
                                                                  {"status", "--store"}};
  for (const auto& [command, mentions] : commands) {
    std::vector<std::string> args;
    if (!command.empty()) args.push_back(command);
    args.push_back("--help");
    const CliResult r = work.run(args);
    EXPECT_EQ(r.exit_status, 0) << command << ": " << r.err;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << command << ": " << r.out;
    EXPECT_NE(r.out.find(mentions), std::string::npos) << command << ": " << r.out;
  }
}

struct BadArguments {
  std::vector<std::string> args;
  int exit_status;
};

TEST(ArgumentsCli, BadArgumentsExitWithAOneLineReason) {
  CliWorkspace work;
  ASSERT_EQ(work.import_paper("study.db").exit_status, 0);
  const std::vector<BadArguments> cases{
      {{}, 2},                                                      // no subcommand
      {{"frobnicate"}, 2},                                          // unknown subcommand
      {{"optimize", "--store", "study.db", "--speeed", "350"}, 2},  // unknown option
      {{"fit"}, 2},                                                 // missing --store
      {{"optimize"}, 2},
      {{"status"}, 2},
      {{"import", "--store", "study.db"}, 2},                             // no CSV
      {{"import", "--store", "study.db", "absent.csv"}, 2},               // CSV does not exist
      {{"fit", "--store", "study.db", "--model", "foo"}, 2},              // not a model
      {{"optimize", "--store", "study.db", "--speed", "fast"}, 2},        // not a number
      {{"optimize", "--store", "study.db", "--static-uplift", "-5"}, 2},  // negative
      {{"fit", "--store", "study.db", "--speed", "0"}, 2},                // not positive
      {{"optimize", "--store", "study.db", "--air-density", "0"}, 2},
      {{"optimize", "--store", "study.db", "--window", "180:110"}, 2},  // by its own parser
      {{"optimize", "--store", "study.db", "--window", "wide"}, 2},
      {{"optimize", "--store", "study.db", "--window", "nan:180"}, 2},
      {{"optimize", "--store", "study.db", "--angles", "x"}, 2},
      {{"optimize", "--store", "study.db", "--angles", "17:-17"}, 2},
      {{"optimize", "--store", "study.db", "--angles", "-17:1e308"}, 2},  // beyond +-90 deg
      {{"optimize", "--store", "study.db", "--speed", "1e308"}, 2},       // beyond 1000 km/h
      {{"optimize", "--store", "study.db", "--speed", "1e-300"}, 2},      // below 1 km/h
      {{"eval", "--angle", "0", "--direction", "downstream", "--speed", "1e200"}, 2},
  };
  for (const auto& c : cases) {
    std::string joined;
    for (const auto& a : c.args) joined += " " + a;
    SCOPED_TRACE("pantopt" + joined);
    const CliResult r = work.run(c.args);
    EXPECT_EQ(r.exit_status, c.exit_status) << r.err;
    expect_one_line_reason(r);
  }
}

// A range check's reason fits on a terminal line (CLI11's NonNegativeNumber/PositiveNumber
// print the largest double in full).
TEST(ArgumentsCli, RangeReasonsAreShort) {
  CliWorkspace work;
  ASSERT_EQ(work.import_paper("study.db").exit_status, 0);
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"optimize", "--store", "study.db", "--static-uplift", "-5"},
           {"fit", "--store", "study.db", "--speed", "-1"}}) {
    SCOPED_TRACE(args[3]);
    const CliResult r = work.run(args);
    EXPECT_EQ(r.exit_status, 2);
    EXPECT_NE(r.err.find(args[4]), std::string::npos) << r.err;
    EXPECT_LT(r.err.size(), 160u) << r.err;
  }
}

TEST(ArgumentsCli, ValueErrorsNameTheValue) {
  CliWorkspace work;
  ASSERT_EQ(work.import_paper("study.db").exit_status, 0);
  const CliResult window = work.run({"optimize", "--store", "study.db", "--window", "180:110"});
  EXPECT_NE(window.err.find("180:110"), std::string::npos) << window.err;
  const CliResult angles = work.run({"optimize", "--store", "study.db", "--angles", "x"});
  EXPECT_NE(angles.err.find("--angles: 'x'"), std::string::npos) << angles.err;
  const CliResult speed = work.run({"optimize", "--store", "study.db", "--speed", "1e308"});
  EXPECT_NE(speed.err.find("--speed: the speed must be from 1 to 1000 km/h, got 1e+308"),
            std::string::npos)
      << speed.err;
  const CliResult model = work.run({"fit", "--store", "study.db", "--model", "foo"});
  EXPECT_NE(model.err.find("foo"), std::string::npos) << model.err;
}

struct ImplausibleValue {
  std::vector<std::string> args;
  std::string named;  // the option and the value as the reason gives them
};

// Values no answer can come from (angles beyond +-90 deg, --robust beyond 10, a static uplift,
// window or air density near the largest double) are usage errors naming the option and the
// value, instead of an answer of -nan, a window printed in 300 digits, or a "non-finite
// prediction" error naming no option.
TEST(ArgumentsCli, ImplausibleValuesAreUsageErrorsNamingOptionAndValue) {
  CliWorkspace work;
  ASSERT_EQ(work.import_paper("study.db").exit_status, 0);
  const std::vector<ImplausibleValue> cases{
      {{"predict", "--store", "study.db", "--angles", "1e308"}, "--angles: '1e308'"},
      {{"predict", "--store", "study.db", "--angles", "-1e308:1e308:1e300"},
       "--angles: '-1e308:1e308:1e300'"},
      {{"predict", "--store", "study.db", "--angles", "-5,95"}, "got 95"},
      {{"eval", "--angle", "1e308", "--direction", "down"}, "--angle: the angle must be within"},
      {{"eval", "--angle", "-91", "--direction", "down"}, "got -91"},
      {{"eval", "--angle", "nan", "--direction", "down"}, "--angle: 'nan' is not a number"},
      {{"eval", "--angle", "inf", "--direction", "down"}, "--angle: 'inf' is not a number"},
      {{"optimize", "--store", "study.db", "--robust", "1e200"}, "--robust: '1e200' must be"},
      {{"sweep", "--store", "study.db", "--speeds", "350", "--robust", "11"},
       "--robust: '11' must be from 0 to 10"},
      {{"optimize", "--store", "study.db", "--static-uplift", "1e308"},
       "--static-uplift: static uplift 1e+308 N must be"},
      {{"sweep", "--store", "study.db", "--speeds", "350", "--static-uplift", "200=80,350=1e308"},
       "--static-uplift: static uplift '200=80,350=1e308': row 2"},
      {{"optimize", "--store", "study.db", "--window", "-1e308:1e308"},
       "--window: contact window -1e+308:1e+308 N: each limit must be a number within +/-10000 N"},
      {{"sweep", "--store", "study.db", "--speeds", "350", "--window", "300=110:1e308"},
       "--window: contact window '300=110:1e308': row 1"},
      {{"optimize", "--store", "study.db", "--air-density", "1e308"},
       "--air-density: '1e308' must be from 0.01 to 10"},
      {{"optimize", "--store", "study.db", "--air-density", "1e-300"},
       "--air-density: '1e-300' must be from 0.01 to 10"},
      {{"predict", "--store", "study.db", "--air-density", "1e308"}, "--air-density: '1e308'"},
      // --nugget was checked after parsing (exit status 1) by the commands that fit
      {{"fit", "--store", "study.db", "--nugget", "foo"},
       "--nugget: unknown nugget setting 'foo' (expected none, estimated, auto or a number"},
      {{"optimize", "--store", "study.db", "--nugget", "-1"},
       "--nugget: the fixed nugget must be a finite number >= 0, got -1"},
      {{"sweep", "--store", "study.db", "--speeds", "350", "--nugget", "NaN"},
       "--nugget: unknown nugget setting 'NaN'"},
      {{"predict", "--store", "study.db", "--nugget", "-1"},
       "--nugget: the fixed nugget must be a finite number >= 0, got -1"},
      // A list repeating a value (a sweep printed and recorded that speed twice), and a number
      // that is not a decimal as typed (std::stod read hexadecimal).
      {{"sweep", "--store", "study.db", "--speeds", "300,350,300"},
       "--speeds: '300,350,300': 300 is given twice"},
      {{"predict", "--store", "study.db", "--angles", "0,5,0"}, "--angles: '0,5,0': 0 is given"},
      {{"sweep", "--store", "study.db", "--speeds", "350,349.9999999"},
       "349.9999999 repeats 350 (within 1e-06)"},
      {{"optimize", "--store", "study.db", "--speed", "0x15E"}, "'0x15E' is not a number"},
  };
  for (const auto& c : cases) {
    std::string joined;
    for (const auto& a : c.args) joined += " " + a;
    SCOPED_TRACE("pantopt" + joined);
    const CliResult r = work.run(c.args);
    EXPECT_EQ(r.exit_status, 2) << r.err;
    expect_one_line_reason(r);
    EXPECT_NE(r.err.find(c.named), std::string::npos) << r.err;
  }
}

// A load of 1e400 (JSON, but beyond a double's range) escaped as nlohmann's out_of_range:
// "pantopt: internal error: [json.exception.out_of_range.406] number overflow parsing '1e400'".
TEST(ArgumentsCli, AnMbsLoadBeyondADoublesRangeIsAnErrorNamingFileAndField) {
  CliWorkspace work;
  work.write("big.json", R"({"components": {"panhead": {"Fz_N": 1e400}}})");
  const CliResult r = work.run({"mbs", "--loads", "big.json"});
  EXPECT_EQ(r.exit_status, 1);
  EXPECT_EQ(r.err,
            "pantopt: error: big.json: components.panhead.Fz_N is 1e400, beyond the range of a "
            "double (1.8e308)\n");
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(ArgumentsCli, MissingStoreIsAnErrorNamingItsPath) {
  CliWorkspace work;
  for (const std::string command : {"fit", "optimize", "status"}) {
    SCOPED_TRACE(command);
    const CliResult r = work.run({command, "--store", "no-such-study.db"});
    EXPECT_EQ(r.exit_status, 1) << r.err;
    EXPECT_NE(r.err.find("no-such-study.db"), std::string::npos) << r.err;
    expect_one_line_reason(r);
    EXPECT_FALSE(std::filesystem::exists(work.file("no-such-study.db")));
  }
}

// An empty file (e.g. made by `touch`) is no store: the commands that read a store refuse it,
// naming it, and leave it empty instead of writing a store's schema into it.
TEST(ArgumentsCli, AnEmptyFileIsNoStoreAndStaysEmpty) {
  CliWorkspace work;
  work.write("empty.db", "");
  const std::vector<std::vector<std::string>> commands{
      {"status", "--store", "empty.db"},
      {"fit", "--store", "empty.db"},
      {"optimize", "--store", "empty.db"},
      {"predict", "--store", "empty.db"},
      {"sweep", "--store", "empty.db", "--speeds", "350"},
      {"export", "--store", "empty.db"},
      {"report", "--store", "empty.db", "--out", "report.html"}};
  for (const auto& args : commands) {
    SCOPED_TRACE(args[0]);
    const CliResult r = work.run(args);
    EXPECT_EQ(r.exit_status, 1) << r.err;
    expect_one_line_reason(r);
    EXPECT_NE(r.err.find("empty.db: not a pantopt results store: the file is empty"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(std::filesystem::file_size(work.file("empty.db")), 0u);
    EXPECT_FALSE(std::filesystem::exists(work.file("empty.db-wal")));
  }
  EXPECT_FALSE(std::filesystem::exists(work.file("report.html")));
}

// The version comes from project(VERSION) in CMakeLists.txt, through the generated
// pantopt/core/version.hpp.
TEST(ArgumentsCli, VersionPrintsTheProjectVersion) {
  CliWorkspace work;
  const std::string expected = std::to_string(PANTOPT_VERSION_MAJOR) + "." +
                               std::to_string(PANTOPT_VERSION_MINOR) + "." +
                               std::to_string(PANTOPT_VERSION_PATCH);
  EXPECT_EQ(std::string(kVersion), expected);
  const CliResult r = work.run({"--version"});
  EXPECT_EQ(r.exit_status, 0) << r.err;
  EXPECT_EQ(r.out, "pantopt " + expected + "\n");
  EXPECT_TRUE(r.err.empty()) << r.err;
}

// A full disk under the output: an error and exit 1, not success with a truncated answer. The
// 9-speed sweep's JSON (about 16 kB) outgrows stdio's buffer, so a write fails before the flush.
TEST(ArgumentsCli, AnOutputThatCannotBeWrittenIsAnError) {
  if (!std::filesystem::exists("/dev/full")) GTEST_SKIP() << "no /dev/full here";
  CliWorkspace work;
  ASSERT_EQ(work.import_paper("study.db").exit_status, 0);
  for (const std::string args : {"status --store study.db", "optimize --store study.db --json",
                                 "sweep --store study.db --speeds 200:400:25 --json",
                                 "sweep --store study.db --speeds 300,350 --csv",
                                 "eval --angle 4.75 --direction downstream --json"}) {
    const std::string command = "cd '" + work.path().string() + "' && " + PANTOPT_EXE + " " + args +
                                " > /dev/full 2> err.txt";
    const int status = std::system(command.c_str());
    ASSERT_TRUE(WIFEXITED(status)) << args;
    EXPECT_EQ(WEXITSTATUS(status), 1) << args;
    EXPECT_NE(read_text(work.file("err.txt"))
                  .find("pantopt: error: writing to the standard output failed (a full disk, "
                        "or a closed pipe?); the output is incomplete"),
              std::string::npos)
        << args << ": " << read_text(work.file("err.txt"));
  }
}

}  // namespace
}  // namespace pantopt::test_support
