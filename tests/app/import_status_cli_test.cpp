// pantopt import and status, end to end: re-importing does not duplicate, a failed import leaves
// the store as it was, status lists every evaluation by campaign.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "pantopt/core/results_store.hpp"
#include "support/pantopt_process.hpp"

namespace pantopt::test_support {
namespace {

using nlohmann::json;

std::size_t data_rows(const std::string& csv_text) {
  std::size_t rows = 0;
  bool header_seen = false;
  for (const auto& line : split_lines(csv_text)) {
    if (line.empty() || line[0] == '#') continue;
    if (header_seen) ++rows;
    header_seen = true;
  }
  return rows;
}

std::size_t stored_rows(const std::string& path) {
  return ResultsStore(path).evaluations({}).size();
}

TEST(ImportCli, ImportingTheSameTableTwiceKeepsOneRowPerEvaluation) {
  CliWorkspace work;
  const std::size_t rows = data_rows(read_text(paper_table()));
  ASSERT_EQ(rows, 10u);  // the paper's table: 5 configurations x 2 directions
  const CliResult first = work.import_paper("study.db");
  ASSERT_EQ(first.exit_status, 0) << first.err;
  const CliResult second = work.import_paper("study.db");
  ASSERT_EQ(second.exit_status, 0) << second.err;

  const CliResult status = work.run({"status", "--store", "study.db", "--json"});
  ASSERT_EQ(status.exit_status, 0) << status.err;
  const json document = json::parse(status.out);
  ASSERT_EQ(document.at("campaigns").size(), 1u);
  const json& campaign = document["campaigns"][0];
  EXPECT_EQ(campaign.at("name"), "import:uplift_350kmh");
  EXPECT_EQ(campaign.at("evaluations").size(), rows);
  EXPECT_EQ(campaign.at("ok").get<std::size_t>(), rows);
  EXPECT_EQ(campaign.at("failed").get<std::size_t>(), 0u);
  EXPECT_EQ(campaign.at("pending").get<std::size_t>(), 0u);
  EXPECT_EQ(stored_rows(work.file("study.db")), rows);
}

// A table with an uplift of 1e155 N used to crash `fit` (SIGSEGV: no Kriging candidate had a
// finite likelihood); the row is now stored as failed with the reason and the fit uses the rest.
TEST(ImportCli, AnImplausibleUpliftIsStoredAsFailedAndTheFitSkipsIt) {
  CliWorkspace work;
  std::string table = read_text(paper_table());
  const std::string row = "downstream,17,350,132.50";
  ASSERT_NE(table.find(row), std::string::npos) << table;
  table.replace(table.find(row), row.size(), "downstream,17,350,1e155");
  work.write("huge.csv", table);
  const CliResult imported = work.run({"import", "--store", "study.db", "huge.csv"});
  ASSERT_EQ(imported.exit_status, 0) << imported.err;
  EXPECT_NE(imported.out.find("(1 stored as failed: |uplift_N| beyond 1e+06 N)"), std::string::npos)
      << imported.out;
  const json status = json::parse(work.run({"status", "--store", "study.db", "--json"}).out);
  EXPECT_EQ(status["campaigns"][0].at("failed").get<int>(), 1);
  const CliResult fit = work.run({"fit", "--store", "study.db", "--json"});
  EXPECT_EQ(fit.exit_status, 0) << fit.err;
}

TEST(StatusCli, ListsEachEvaluationWithPointStatusUpliftAndFingerprint) {
  CliWorkspace work;
  ASSERT_EQ(work.import_paper("study.db").exit_status, 0);
  const CliResult json_run = work.run({"status", "--store", "study.db", "--json"});
  ASSERT_EQ(json_run.exit_status, 0) << json_run.err;
  const json rows = json::parse(json_run.out)["campaigns"][0]["evaluations"];
  ASSERT_EQ(rows.size(), 10u);
  // Row order follows the store's ids, i.e. the table's order: its second row is -17 deg
  // downstream.
  EXPECT_EQ(rows[1].at("point"), "angle -17 deg, downstream, 350 km/h");
  EXPECT_DOUBLE_EQ(rows[1].at("uplift_N").get<double>(), -44.89);
  EXPECT_EQ(rows[1].at("status"), "ok");
  EXPECT_EQ(rows[1].at("fingerprint"), "import");
  EXPECT_TRUE(rows[0].at("angle_deg").is_null());  // the no-baffle reference row
  EXPECT_EQ(rows[0].at("point"), "no baffle, downstream, 350 km/h");

  const CliResult text = work.run({"status", "--store", "study.db"});
  ASSERT_EQ(text.exit_status, 0) << text.err;
  const auto lines = split_lines(text.out);
  ASSERT_EQ(lines.size(), 11u) << text.out;  // one campaign line, one line per evaluation
  EXPECT_NE(lines[0].find("import:uplift_350kmh"), std::string::npos) << lines[0];
  EXPECT_NE(lines[0].find("10 ok, 0 failed, 0 pending"), std::string::npos) << lines[0];
  EXPECT_NE(lines[2].find("angle -17 deg, downstream, 350 km/h"), std::string::npos) << lines[2];
  EXPECT_NE(lines[2].find("-44.89"), std::string::npos) << lines[2];
}

TEST(StatusCli, CountsFailedAndPendingAndShowsTheFailureMessage) {
  CliWorkspace work;
  const std::string fingerprint(64, 'f');  // a hash-like fingerprint, shortened in the text only
  {
    ResultsStore store(work.file("study.db"));
    const auto campaign = store.ensure_campaign("paper-350", "spec", "hash");
    Evaluation ok;
    ok.point.angle_deg = 0.0;
    ok.status = EvaluationStatus::ok;
    ok.uplift_N = 10.56;
    ok.baffle_lift_N = 1.5;
    ok.outputs["drag_N"] = 80.25;
    ok.started_at = "2026-12-16T10:00:00.000Z";
    ok.finished_at = "2026-12-16T10:00:02.500Z";
    ok.run_dir = "runs/p0";
    Evaluation failed;
    failed.point.angle_deg = 17.0;
    failed.status = EvaluationStatus::failed;
    failed.message = "command exited with code 3";
    Evaluation pending;
    pending.point.angle_deg = -17.0;
    for (const auto& e : {ok, failed, pending}) store.record_evaluation(campaign, fingerprint, e);
  }
  const CliResult json_run = work.run({"status", "--store", "study.db", "--json"});
  ASSERT_EQ(json_run.exit_status, 0) << json_run.err;
  const json campaign = json::parse(json_run.out)["campaigns"][0];
  EXPECT_EQ(campaign.at("name"), "paper-350");
  EXPECT_EQ(campaign.at("ok").get<int>(), 1);
  EXPECT_EQ(campaign.at("failed").get<int>(), 1);
  EXPECT_EQ(campaign.at("pending").get<int>(), 1);
  const json& failed_row = campaign["evaluations"][1];
  EXPECT_EQ(failed_row.at("status"), "failed");
  EXPECT_TRUE(failed_row.at("uplift_N").is_null());
  EXPECT_EQ(failed_row.at("message"), "command exited with code 3");
  EXPECT_EQ(failed_row.at("fingerprint"), fingerprint);
  // Every stored field, not only the uplift (issue 11).
  const json& ok_row = campaign["evaluations"][0];
  EXPECT_EQ(ok_row.at("baffle_lift_N").get<double>(), 1.5);
  EXPECT_EQ(ok_row.at("outputs").at("drag_N").get<double>(), 80.25);
  EXPECT_EQ(ok_row.at("started_at"), "2026-12-16T10:00:00.000Z");
  EXPECT_EQ(ok_row.at("finished_at"), "2026-12-16T10:00:02.500Z");
  EXPECT_EQ(ok_row.at("run_dir"), "runs/p0");
  EXPECT_EQ(ok_row.at("attempt").get<int>(), 1);
  EXPECT_EQ(ok_row.at("campaign"), "paper-350");

  const CliResult text = work.run({"status", "--store", "study.db"});
  ASSERT_EQ(text.exit_status, 0) << text.err;
  const auto lines = split_lines(text.out);
  ASSERT_EQ(lines.size(), 4u) << text.out;
  EXPECT_NE(lines[0].find("1 ok, 1 failed, 1 pending"), std::string::npos) << lines[0];
  EXPECT_NE(lines[2].find("failed"), std::string::npos) << lines[2];
  EXPECT_NE(lines[2].find("command exited with code 3"), std::string::npos) << lines[2];
  EXPECT_NE(lines[3].find("pending"), std::string::npos) << lines[3];
  EXPECT_EQ(text.out.find(fingerprint), std::string::npos) << "the text shortens fingerprints";
  EXPECT_NE(text.out.find(fingerprint.substr(0, 12)), std::string::npos) << text.out;
}

TEST(StatusCli, MissingStoreIsAnErrorNamingThePath) {
  CliWorkspace work;
  const CliResult r = work.run({"status", "--store", "absent.db"});
  EXPECT_EQ(r.exit_status, 1);
  EXPECT_NE(r.err.find("absent.db"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(work.file("absent.db")));
}

// The paper's table with the uplift of its -17 deg downstream row replaced by "abc"; `line` is set
// to that row's 1-based line number in the file.
std::string table_with_bad_number(std::size_t& line) {
  std::string text;
  line = 0;
  std::size_t number = 0;
  for (const auto& row : split_lines(read_text(paper_table()))) {
    ++number;
    if (row.rfind("downstream,-17,350,-44.89,", 0) == 0) {
      line = number;
      text += "downstream,-17,350,abc," +
              row.substr(std::string("downstream,-17,350,-44.89,").size()) + "\n";
    } else {
      text += row + "\n";
    }
  }
  return text;
}

TEST(ImportCli, BadNumberNamesFileAndLineAndLeavesTheStoreUnchanged) {
  CliWorkspace work;
  std::size_t line = 0;
  work.write("bad.csv", table_with_bad_number(line));
  ASSERT_GT(line, 0u);
  ASSERT_EQ(work.import_paper("study.db").exit_status, 0);
  ASSERT_EQ(stored_rows(work.file("study.db")), 10u);

  const CliResult r = work.run({"import", "--store", "study.db", "bad.csv"});
  EXPECT_EQ(r.exit_status, 1);
  EXPECT_NE(r.err.find("bad.csv:" + std::to_string(line)), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("abc"), std::string::npos) << r.err;
  EXPECT_EQ(split_lines(r.err).size(), 1u) << r.err;
  ResultsStore store(work.file("study.db"));
  EXPECT_EQ(store.evaluations({}).size(), 10u);
  EXPECT_EQ(store.campaigns().size(), 1u);  // no campaign "import:bad" left behind
  EXPECT_EQ(store.integrity_check(), "ok");
}

TEST(ImportCli, FailedImportIntoANewStoreCreatesNoFile) {
  CliWorkspace work;
  std::size_t line = 0;
  work.write("bad.csv", table_with_bad_number(line));
  const CliResult r = work.run({"import", "--store", "new.db", "bad.csv"});
  EXPECT_EQ(r.exit_status, 1);
  EXPECT_FALSE(std::filesystem::exists(work.file("new.db")));
}

}  // namespace
}  // namespace pantopt::test_support
