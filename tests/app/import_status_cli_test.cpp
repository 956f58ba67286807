// pantopt import and status, end to end: re-importing does not duplicate, a failed import leaves
// the store as it was, status lists every evaluation by campaign.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <tuple>
#include <vector>

#include "pantopt/core/results_store.hpp"
#include "pantopt/core/run_lock.hpp"
#include "support/campaign_workspace.hpp"
#include "support/paper_campaign.hpp"
#include "support/temp_dir.hpp"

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

// Replicate runs are data (noise): two rows at one point, and one less than 1e-6 deg away, are all
// stored (import used to keep only the last of each point and still count them all) and fitted.
TEST(ImportCli, ReplicatesAreStoredAsRowsOfTheirOwnAndFitted) {
  CliWorkspace work;
  std::string table = read_text(paper_table());
  table += "downstream,4.75,350,49.89,,,,replicate\n";
  table += "downstream,4.7500000004,350,50.89,,,,replicate\n";
  work.write("replicates.csv", table);
  const std::size_t rows = data_rows(table);
  ASSERT_EQ(rows, 12u);
  for (int pass = 0; pass < 2; ++pass) {  // importing again finds the same rows unchanged
    const CliResult imported = work.run({"import", "--store", "study.db", "replicates.csv"});
    ASSERT_EQ(imported.exit_status, 0) << imported.err;
    EXPECT_NE(imported.out.find("imported 12 evaluations"), std::string::npos) << imported.out;
    EXPECT_NE(imported.out.find(pass == 0 ? ": 12 new, 0 unchanged, 0 replaced"
                                          : ": 0 new, 12 unchanged, 0 replaced"),
              std::string::npos)
        << imported.out;
    EXPECT_NE(imported.out.find("(10 points, 2 replicates of them kept as rows of their own)"),
              std::string::npos)
        << imported.out;
  }
  EXPECT_EQ(stored_rows(work.file("study.db")), rows);
  std::vector<double> at_475;
  for (const auto& stored : ResultsStore(work.file("study.db")).evaluations({}))
    if (stored.evaluation.point.direction == Direction::downstream &&
        std::abs(*stored.evaluation.point.angle_deg - 4.75) < 1e-6)
      at_475.push_back(*stored.evaluation.uplift_N);
  EXPECT_EQ(at_475, (std::vector<double>{48.89, 49.89, 50.89}));
  const CliResult fit = work.run({"fit", "--store", "study.db", "--json"});
  ASSERT_EQ(fit.exit_status, 0) << fit.err;
  // The fit sees every replicate, averaged into one sample per angle (direction_models.hpp).
  EXPECT_EQ(json::parse(fit.out).at("downstream").at("samples"), 4) << fit.out;
}

// One transaction per import: pantopt killed in the middle of a large import leaves no row of it
// (each row used to be its own transaction, so a kill left part of the table).
TEST(ImportCli, AKilledImportLeavesAllOrNothing) {
  CliWorkspace work;
  std::string table = "direction,angle_deg,speed_kmh,uplift_N\n";
  constexpr int kRows = 40000;
  for (int i = 0; i < kRows; ++i)
    table += std::string(i % 2 ? "upstream," : "downstream,") +
             std::to_string(-17.0 + 34.0 * i / kRows) + ",350," + std::to_string(10.0 + 0.001 * i) +
             "\n";
  work.write("big.csv", table);
  const std::string wal = work.file("study.db-wal");
  {
    BackgroundPantopt import(work.file("."), {"import", "--store", "study.db", "big.csv"});
    // Killed once the write-ahead log holds some rows' pages (each row's commit, before).
    const auto wal_grew = [&] {
      std::error_code ignored;
      const auto size = std::filesystem::file_size(wal, ignored);
      return (!ignored && size > 256 * 1024) || !import.running();
    };
    ASSERT_TRUE(wait_until(wal_grew, std::chrono::seconds(60)));
    if (import.running()) import.kill_group_and_wait();
  }
  const std::size_t stored =
      std::filesystem::exists(work.file("study.db")) ? stored_rows(work.file("study.db")) : 0;
  EXPECT_TRUE(stored == 0 || stored == static_cast<std::size_t>(kRows))
      << stored << " of " << kRows << " rows stored after the kill";
  EXPECT_EQ(work.run({"import", "--store", "study.db", "big.csv"}).exit_status, 0);
  EXPECT_EQ(stored_rows(work.file("study.db")), static_cast<std::size_t>(kRows));
}

// `pantopt ARGS` as the user nobody (setpriv), in `work`; a store there that root made is then
// neither writable nor in a writable folder.
CliResult run_as_nobody(const CliWorkspace& work, const std::string& args) {
  const std::string command = "cd '" + work.path().string() +
                              "' && /usr/bin/setpriv --reuid=65534 --regid=65534 --clear-groups " +
                              PANTOPT_EXE + " " + args + " > .nobody.out 2> .nobody.err";
  const int status = std::system(command.c_str());
  CliResult result;
  result.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = read_text(work.file(".nobody.out"));
  result.err = read_text(work.file(".nobody.err"));
  return result;
}

// status, fit, optimize, export and report read a store they may not write (a colleague's, a
// read-only mount): they used to fail to open it at all.
TEST(StatusCli, AReadOnlyStoreServesEveryReadingCommandWithoutRecording) {
  if (::geteuid() != 0 || !std::filesystem::exists("/usr/bin/setpriv"))
    GTEST_SKIP() << "needs root and setpriv to run pantopt as another user";
  CliWorkspace work;
  ASSERT_EQ(work.import_paper("study.db").exit_status, 0);
  const std::string store = work.file("study.db");
  ASSERT_FALSE(std::filesystem::exists(store + "-wal"));
  std::filesystem::permissions(work.path(), std::filesystem::perms(0755));
  std::filesystem::permissions(store, std::filesystem::perms(0444));
  const std::string before = read_text(store);

  const CliResult status = run_as_nobody(work, "status --store study.db --json");
  ASSERT_EQ(status.exit_status, 0) << status.err;
  EXPECT_EQ(json::parse(status.out).at("campaigns")[0].at("evaluations").size(), 10u);
  const CliResult fit = run_as_nobody(work, "fit --store study.db --json");
  ASSERT_EQ(fit.exit_status, 0) << fit.err;
  EXPECT_NE(fit.err.find("is read-only here: the fits are not recorded"), std::string::npos)
      << fit.err;
  EXPECT_EQ(json::parse(fit.out).at("downstream").at("samples"), 4);  // 4 angles
  const CliResult optimum = run_as_nobody(work, "optimize --store study.db --json");
  ASSERT_EQ(optimum.exit_status, 0) << optimum.err;
  EXPECT_NE(optimum.err.find("the optimum is not recorded"), std::string::npos) << optimum.err;
  EXPECT_TRUE(json::parse(optimum.out).contains("angle_deg")) << optimum.out;
  const CliResult exported = run_as_nobody(work, "export --store study.db --format json");
  ASSERT_EQ(exported.exit_status, 0) << exported.err;
  EXPECT_EQ(json::parse(exported.out).at("evaluations").size(), 10u) << exported.out;
  // The report goes to a fresh folder that the user nobody may write (removed with it).
  const TempDir report_dir("pantopt-ro-report");
  std::filesystem::permissions(report_dir.path(), std::filesystem::perms::all);
  const std::string report = (report_dir.path() / "study.html").string();
  const CliResult reported = run_as_nobody(work, "report --store study.db --out '" + report + "'");
  EXPECT_EQ(reported.exit_status, 0) << reported.err;
  EXPECT_NE(read_text(report).find("<svg"), std::string::npos);
  EXPECT_EQ(read_text(store), before);
  // Its owner still records there.
  std::filesystem::permissions(store, std::filesystem::perms(0644));
  const CliResult owner_fit = work.run({"fit", "--store", "study.db"});
  EXPECT_EQ(owner_fit.exit_status, 0) << owner_fit.err;
  EXPECT_EQ(owner_fit.err.find("read-only"), std::string::npos) << owner_fit.err;
  EXPECT_EQ(ResultsStore(store).count_fits(), 2u);
}

// A store with a second hard link (`ln study.db copy.db`, meant as a copy): SQLite keeps its
// journal beside each name, so writers through both names could corrupt it. import (and run)
// refuse it, before taking the lock; the reading commands read it without recording.
TEST(StatusCli, AStoreWithHardLinksIsReadButNotWritten) {
  CliWorkspace work;
  ASSERT_EQ(work.import_paper("study.db").exit_status, 0);
  const std::string store = work.file("study.db");
  std::filesystem::create_hard_link(store, work.file("copy.db"));
  const std::size_t fits = ResultsStore::open_read_only(store).count_fits();
  const CliResult imported = work.run({"import", "--store", "copy.db", paper_table()});
  EXPECT_EQ(imported.exit_status, 1);
  EXPECT_NE(imported.err.find("copy.db: the results store has 2 hard links"), std::string::npos)
      << imported.err;
  EXPECT_FALSE(std::filesystem::exists(work.file("copy.db.lock")));
  const CliResult fit = work.run({"fit", "--store", "copy.db", "--json"});
  ASSERT_EQ(fit.exit_status, 0) << fit.err;
  EXPECT_NE(fit.err.find("copy.db has 2 hard links, so it is opened read-only (writing through "
                         "more than one name could corrupt it): the fits are not recorded"),
            std::string::npos)
      << fit.err;
  EXPECT_EQ(json::parse(fit.out).at("downstream").at("samples"), 4);
  EXPECT_EQ(ResultsStore::open_read_only(store).count_fits(), fits);
  // Read immutable: no journal files are left beside the second name.
  EXPECT_FALSE(std::filesystem::exists(work.file("copy.db-wal")));
  EXPECT_FALSE(std::filesystem::exists(work.file("copy.db-shm")));
  // Reached through a symbolic link, the refusal names the file it leads to.
  std::filesystem::create_symlink("copy.db", work.file("link.db"));
  const CliResult linked = work.run({"import", "--store", "link.db", paper_table()});
  EXPECT_EQ(linked.exit_status, 1);
  EXPECT_NE(
      linked.err.find("link.db (" + std::filesystem::canonical(work.file("copy.db")).string() +
                      "): the results store has 2 hard links"),
      std::string::npos)
      << linked.err;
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

// A bad cell is quoted short and escaped: a 200 KB cell by its first bytes and its size (it was
// echoed in full), a NUL byte as \x00 with the rest of the message after it (it ended there).
TEST(ImportCli, ABadCellIsQuotedShortAndWithItsControlCharactersEscaped) {
  CliWorkspace work;
  const std::string header = "direction,angle_deg,speed_kmh,uplift_N\n";
  work.write("long.csv", header + "downstream,0,350," + std::string(200000, '7') + "x\n");
  const CliResult long_cell = work.run({"import", "--store", "s.db", "long.csv"});
  EXPECT_EQ(long_cell.exit_status, 1);
  EXPECT_NE(long_cell.err.find("long.csv:2: column 'uplift_N': '777"), std::string::npos)
      << long_cell.err.substr(0, 300);
  EXPECT_NE(long_cell.err.find("...' (200001 bytes) is not a number"), std::string::npos)
      << long_cell.err.substr(0, 300);
  EXPECT_LT(long_cell.err.size(), 300u) << long_cell.err.substr(0, 300);

  work.write("nul.csv", header + "downstream,0,350,4" + std::string(1, '\0') + "7.5\n");
  const CliResult nul = work.run({"import", "--store", "s.db", "nul.csv"});
  EXPECT_EQ(nul.exit_status, 1);
  EXPECT_NE(nul.err.find("nul.csv:2: column 'uplift_N': '4\\x007.5' is not a number"),
            std::string::npos)
      << nul.err;
  EXPECT_EQ(nul.err.find('\0'), std::string::npos) << nul.err;
  EXPECT_EQ(split_lines(nul.err).size(), 1u) << nul.err;
  EXPECT_FALSE(std::filesystem::exists(work.file("s.db")));
}

// A read of a read-only store in a folder its user may write leaves the WAL companions with the
// store's mode then (SQLite's rule); once the store is writable again, the error names them.
TEST(StatusCli, ACompanionLeftReadOnlyByAReadIsNamedWhenWritingFails) {
  if (::geteuid() != 0 || !std::filesystem::exists("/usr/bin/setpriv"))
    GTEST_SKIP() << "needs root and setpriv to run pantopt as another user";
  CliWorkspace work;
  ASSERT_EQ(work.import_paper("study.db").exit_status, 0);
  const std::string store = work.file("study.db");
  ASSERT_EQ(::chown(work.path().c_str(), 65534, 65534), 0);
  ASSERT_EQ(::chown(store.c_str(), 65534, 65534), 0);
  std::filesystem::permissions(store, std::filesystem::perms(0444));
  ASSERT_EQ(run_as_nobody(work, "optimize --store study.db").exit_status, 0);
  std::filesystem::permissions(store, std::filesystem::perms(0644));
  if (!std::filesystem::exists(store + "-shm")) GTEST_SKIP() << "this SQLite made no -shm";
  const CliResult fit = run_as_nobody(work, "fit --store study.db");
  EXPECT_EQ(fit.exit_status, 1);
  EXPECT_NE(fit.err.find("attempt to write a readonly database (the store is writable but "
                         "study.db-shm is not: made by a read of the store while it was "
                         "read-only; with no pantopt using the store, delete it or make it "
                         "writable)"),
            std::string::npos)
      << fit.err;
}

const std::string kUpliftHeader = "direction,angle_deg,speed_kmh,uplift_N\n";
const std::string kDay1 = kUpliftHeader +
                          "downstream,0,350,10\nupstream,0,350,80\ndownstream,10,350,40\n"
                          "upstream,10,350,50\n";
const std::string kDay2 = kUpliftHeader + "downstream,0,350,11\nupstream,0,350,79\n";

// The stored uplifts, in the store's order.
std::vector<double> stored_uplifts(const std::string& path) {
  std::vector<double> uplifts;
  for (const auto& stored : ResultsStore(path).evaluations({}))
    uplifts.push_back(*stored.evaluation.uplift_N);
  return uplifts;
}

// (direction, angle, replicate, uplift) of every stored row, sorted: what a fit sees.
std::vector<std::tuple<std::string, double, int, double>> stored_replicates(
    const std::string& path) {
  std::vector<std::tuple<std::string, double, int, double>> rows;
  for (const auto& stored : ResultsStore(path).evaluations({})) {
    const Evaluation& e = stored.evaluation;
    rows.emplace_back(to_string(e.point.direction), *e.point.angle_deg, e.replicate, *e.uplift_N);
  }
  std::sort(rows.begin(), rows.end());
  return rows;
}

// A second day's table at the points of the first used to replace its rows without a word
// ("imported 2 evaluations"), under import:<stem> and under --campaign alike; one command with
// both tables kept them as replicates. Now a change of a stored row is refused naming the row,
// before anything is written, unless --replace or --add-replicates says which is meant.
TEST(ImportCli, ATableChangingStoredRowsIsRefusedUnlessReplacedOrAddedAsReplicates) {
  CliWorkspace work;
  work.write("day1/uplift.csv", kDay1);
  work.write("day2/uplift.csv", kDay2);
  const CliResult first = work.run({"import", "--store", "dd.db", "day1/uplift.csv"});
  ASSERT_EQ(first.exit_status, 0) << first.err;
  EXPECT_EQ(first.out,
            "imported 4 evaluations from day1/uplift.csv into campaign 'import:uplift' of dd.db: "
            "4 new, 0 unchanged, 0 replaced\n");
  const CliResult again = work.run({"import", "--store", "dd.db", "day1/uplift.csv"});
  ASSERT_EQ(again.exit_status, 0) << again.err;  // the same table again changes nothing
  EXPECT_NE(again.out.find(": 0 new, 4 unchanged, 0 replaced\n"), std::string::npos) << again.out;

  const std::string refusal =
      "pantopt: error: day2/uplift.csv:2: angle 0 deg, downstream, 350 km/h of campaign "
      "'import:uplift': uplift_N 10 stored, 11 in the table; 2 rows of this import would change "
      "rows stored in dd.db, so nothing was imported: give --replace to replace the stored rows "
      "by the table's, or --add-replicates to keep both as replicates\n";
  const CliResult second = work.run({"import", "--store", "dd.db", "day2/uplift.csv"});
  EXPECT_EQ(second.exit_status, 1);
  EXPECT_TRUE(second.out.empty()) << second.out;
  EXPECT_EQ(second.err, refusal);
  EXPECT_EQ(stored_uplifts(work.file("dd.db")), (std::vector<double>{10, 80, 40, 50}));

  // Under --campaign, from tables of other names: the same.
  work.write("monday.csv", kDay1);
  work.write("tuesday.csv", kDay2);
  ASSERT_EQ(
      work.run({"import", "--store", "c.db", "--campaign", "tests", "monday.csv"}).exit_status, 0);
  const CliResult other =
      work.run({"import", "--store", "c.db", "--campaign", "tests", "tuesday.csv"});
  EXPECT_EQ(other.exit_status, 1);
  EXPECT_NE(other.err.find("tuesday.csv:2: angle 0 deg, downstream, 350 km/h of campaign 'tests': "
                           "uplift_N 10 stored, 11 in the table; 2 rows"),
            std::string::npos)
      << other.err;
  EXPECT_EQ(stored_uplifts(work.file("c.db")), (std::vector<double>{10, 80, 40, 50}));

  const CliResult both =
      work.run({"import", "--store", "dd.db", "--replace", "--add-replicates", "day2/uplift.csv"});
  EXPECT_EQ(both.exit_status, 2) << both.err;  // one or the other

  const CliResult replaced =
      work.run({"import", "--store", "dd.db", "--replace", "day2/uplift.csv"});
  ASSERT_EQ(replaced.exit_status, 0) << replaced.err;
  EXPECT_NE(replaced.out.find(": 0 new, 0 unchanged, 2 replaced\n"), std::string::npos)
      << replaced.out;
  EXPECT_EQ(stored_uplifts(work.file("dd.db")), (std::vector<double>{11, 79, 40, 50}));

  // --add-replicates keeps both, as one command with both tables does.
  ASSERT_EQ(work.run({"import", "--store", "add.db", "day1/uplift.csv"}).exit_status, 0);
  const CliResult added =
      work.run({"import", "--store", "add.db", "--add-replicates", "day2/uplift.csv"});
  ASSERT_EQ(added.exit_status, 0) << added.err;
  EXPECT_NE(added.out.find(": 2 new, 0 unchanged, 0 replaced (2 added as replicates of rows "
                           "stored before)\n"),
            std::string::npos)
      << added.out;
  const CliResult together =
      work.run({"import", "--store", "one.db", "day1/uplift.csv", "day2/uplift.csv"});
  ASSERT_EQ(together.exit_status, 0) << together.err;
  EXPECT_EQ(stored_replicates(work.file("add.db")).size(), 6u);
  EXPECT_EQ(stored_replicates(work.file("add.db")), stored_replicates(work.file("one.db")));
}

// An import changes the results a `pantopt run` works on, so that its next run is refused
// ("holds results that no longer apply"): it is refused while a run holds the store's lock.
TEST(ImportCli, AnImportIsRefusedWhileARunHoldsTheStore) {
  CliWorkspace work;
  work.write("day1/uplift.csv", kDay1);
  {
    const RunLock run = RunLock::acquire(work.file("dd.db"), LockHolder::run);  // as `pantopt run`
    const CliResult r = work.run({"import", "--store", "dd.db", "day1/uplift.csv"});
    EXPECT_EQ(r.exit_status, 1);
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_NE(
        r.err.find("/dd.db) is in use by pantopt run (pid " + std::to_string(::getpid()) + " on "),
        std::string::npos)
        << r.err;
    EXPECT_FALSE(std::filesystem::exists(work.file("dd.db")));
  }
  const CliResult after = work.run({"import", "--store", "dd.db", "day1/uplift.csv"});
  EXPECT_EQ(after.exit_status, 0) << after.err;
}

// The lock names the command that holds it: an import refused by another import says so.
TEST(ImportCli, AnImportIsRefusedWhileAnotherImportHoldsTheStoreNamingIt) {
  CliWorkspace work;
  work.write("day1/uplift.csv", kDay1);
  const RunLock importing = RunLock::acquire(work.file("dd.db"), LockHolder::import);
  const CliResult r = work.run({"import", "--store", "dd.db", "day1/uplift.csv"});
  EXPECT_EQ(r.exit_status, 1);
  EXPECT_NE(
      r.err.find("/dd.db) is in use by pantopt import (pid " + std::to_string(::getpid()) + " on "),
      std::string::npos)
      << r.err;
}

// A killed `pantopt run` leaves its note in the lock file, for the next run to say that it took
// the lock over; an import in between emptied it. It leaves the note as it found it now.
TEST(ImportCli, AnImportLeavesTheNoteOfAKilledRunForTheNextRun) {
  CliWorkspace work;
  work.write("day1/uplift.csv", kDay1);
  const std::string killed = "pantopt run, pid 4242 on node7, started 2026-12-17T10:00:00Z\n";
  work.write("dd.db.lock", killed);
  const CliResult r = work.run({"import", "--store", "dd.db", "day1/uplift.csv"});
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_EQ(read_text(work.file("dd.db.lock")), killed);
}

// Campaign names follow the rule of campaign files: an export's campaign "a\nb\e[31m" was
// imported and printed raw, forging a line and recolouring the terminal.
TEST(ImportCli, ACampaignNameWithControlCharactersIsRefusedAndNamesArePrintedEscaped) {
  CliWorkspace work;
  work.write("day1/uplift.csv", kDay1);
  ASSERT_EQ(work.run({"import", "--store", "dd.db", "day1/uplift.csv"}).exit_status, 0);
  const CliResult exported = work.run({"export", "--store", "dd.db", "--format", "json"});
  ASSERT_EQ(exported.exit_status, 0) << exported.err;
  std::string text = exported.out;
  const std::string name = "\"import:uplift\"";
  for (auto at = text.find(name); at != std::string::npos; at = text.find(name))
    text.replace(at, name.size(), R"("a\nb\u001b[31m")");
  work.write("bad.json", text);
  const CliResult r = work.run({"import", "--store", "t.db", "bad.json"});
  EXPECT_EQ(r.exit_status, 1);
  EXPECT_EQ(r.err,
            "pantopt: error: bad.json: evaluation 1: campaign 'a\\x0ab\\x1b[31m' must not hold "
            "control characters (newlines, tabs, escapes)\n");
  EXPECT_FALSE(std::filesystem::exists(work.file("t.db")));
  const CliResult option =
      work.run({"import", "--store", "t.db", "--campaign", "a\nb", "day1/uplift.csv"});
  EXPECT_EQ(option.exit_status, 2);
  EXPECT_NE(option.err.find("--campaign: campaign 'a\\x0ab' must not hold control characters"),
            std::string::npos)
      << option.err;

  // A store that holds such a name (written by an earlier pantopt): the warning of a fit over
  // several campaigns escapes it.
  ASSERT_EQ(work.import_paper("paper.db").exit_status, 0);
  ResultsStore(work.file("paper.db")).ensure_campaign("a\nb\x1b[31m", "an earlier pantopt's", "");
  const CliResult fit = work.run({"fit", "--store", "paper.db"});
  EXPECT_EQ(fit.exit_status, 0) << fit.err;
  EXPECT_NE(fit.err.find("holds 2 campaigns (import:uplift_350kmh, a\\x0ab\\x1b[31m)"),
            std::string::npos)
      << fit.err;
  EXPECT_EQ(fit.err.find('\x1b'), std::string::npos) << fit.err;
}

// An empty table made an empty campaign "import:NAME": the store then held two campaigns, and
// optimize fell back from the run's problem (its window and static uplift) to the paper's.
TEST(ImportCli, AnEmptyTableStoresNothingAndTheRunsProblemStaysTheDefault) {
  CliWorkspace work;
  work.write("at-300.toml", paper_campaign("at-300", "speed_kmh = 300", "window_N = [110, 180]",
                                           "static_uplift_N = 70"));
  ASSERT_FALSE(run_json(work, "at-300.toml").is_null());
  work.write("empty.csv", "direction,angle_deg,speed_kmh,uplift_N\n");
  const CliResult imported = work.run({"import", "--store", "at-300.db", "empty.csv"});
  ASSERT_EQ(imported.exit_status, 0) << imported.err;
  EXPECT_EQ(imported.out,
            "imported 0 evaluations from empty.csv: the table has no rows, nothing stored\n");

  const CliResult status = work.run({"status", "--store", "at-300.db", "--json"});
  ASSERT_EQ(status.exit_status, 0) << status.err;
  EXPECT_EQ(json::parse(status.out).at("campaigns").size(), 1u);
  const CliResult answer = work.run({"optimize", "--store", "at-300.db", "--json"});
  ASSERT_EQ(answer.exit_status, 0) << answer.err;
  const json document = json::parse(answer.out);
  EXPECT_EQ(document.at("problem_source"), "campaign at-300");
  EXPECT_DOUBLE_EQ(document.at("static_uplift_N").get<double>(), 70.0);
  EXPECT_EQ(answer.err.find("holds 2 campaigns"), std::string::npos) << answer.err;
  // Into a store that does not exist: none is made.
  const CliResult fresh = work.run({"import", "--store", "new.db", "empty.csv"});
  EXPECT_EQ(fresh.exit_status, 0) << fresh.err;
  EXPECT_FALSE(std::filesystem::exists(work.file("new.db")));
  EXPECT_FALSE(std::filesystem::exists(work.file("new.db.lock")));
}

// A JSON export saved with a UTF-8 byte order mark (Windows editors, PowerShell 5) was read as a
// CSV table: "header lacks required column 'direction'".
TEST(ImportCli, AJsonExportWithAByteOrderMarkImports) {
  CliWorkspace work;
  ASSERT_EQ(work.import_paper("a.db").exit_status, 0);
  const CliResult exported = work.run({"export", "--store", "a.db", "--format", "json"});
  ASSERT_EQ(exported.exit_status, 0) << exported.err;
  work.write("bom.json", "\xEF\xBB\xBF" + exported.out);
  const CliResult imported = work.run({"import", "--store", "b.db", "bom.json"});
  ASSERT_EQ(imported.exit_status, 0) << imported.err;
  EXPECT_EQ(stored_rows(work.file("b.db")), 10u);
}

}  // namespace
}  // namespace pantopt::test_support
