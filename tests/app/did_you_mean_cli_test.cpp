// A mistyped subcommand or long option gets a did-you-mean (core/did_you_mean.hpp) and exit
// status 2, like a mistyped campaign-file key; a word far from every name gets the list.
#include <gtest/gtest.h>

#include "support/pantopt_process.hpp"

namespace pantopt::test_support {
namespace {

TEST(DidYouMeanCli, AMistypedSubcommandGetsTheClosestOne) {
  CliWorkspace work;
  const CliResult r = work.run({"optimise", "--store", "s.db"});
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("unknown subcommand 'optimise'; did you mean 'optimize'?"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(split_lines(r.err).size(), 1u) << r.err;
  const CliResult exp = work.run({"exprot"});
  EXPECT_EQ(exp.exit_status, 2);
  EXPECT_NE(exp.err.find("did you mean 'export'?"), std::string::npos) << exp.err;
}

TEST(DidYouMeanCli, AWordFarFromEverySubcommandListsThem) {
  CliWorkspace work;
  const CliResult r = work.run({"xyzzy"});
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("unknown subcommand 'xyzzy'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("expected one of:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("predict"), std::string::npos) << r.err;
}

TEST(DidYouMeanCli, AMistypedOptionGetsTheClosestOptionOfItsSubcommand) {
  CliWorkspace work;
  ASSERT_EQ(work.import_paper("s.db").exit_status, 0);
  // --stor: CLI11 would only say that --store is required.
  const CliResult store = work.run({"fit", "--stor", "s.db"});
  EXPECT_EQ(store.exit_status, 2);
  EXPECT_NE(store.err.find("unknown option '--stor' of pantopt fit; did you mean '--store'?"),
            std::string::npos)
      << store.err;
  const CliResult json = work.run({"status", "--store", "s.db", "--jsno"});
  EXPECT_EQ(json.exit_status, 2);
  EXPECT_NE(json.err.find("did you mean '--json'?"), std::string::npos) << json.err;
  const CliResult value = work.run({"predict", "--store", "s.db", "--angels=-1:1:1"});
  EXPECT_EQ(value.exit_status, 2);
  EXPECT_NE(value.err.find("unknown option '--angels'"), std::string::npos) << value.err;
  EXPECT_NE(value.err.find("did you mean '--angles'?"), std::string::npos) << value.err;
  // Other parse errors keep CLI11's message.
  const CliResult missing = work.run({"fit"});
  EXPECT_EQ(missing.exit_status, 2);
  EXPECT_NE(missing.err.find("--store"), std::string::npos) << missing.err;
  EXPECT_EQ(missing.err.find("did you mean"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace pantopt::test_support
