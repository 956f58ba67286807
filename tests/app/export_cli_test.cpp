// pantopt export, end to end: every stored field of every row (ok, failed, pending, no-baffle,
// extra outputs, component loads, times, run directories, full fingerprints) in CSV and JSON, and
// the round trip export -> import into a new store -> export giving the same bytes; status --json
// lists the same fields.
#include <sys/stat.h>

#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "pantopt/core/evaluation_csv.hpp"
#include "pantopt/core/results_store.hpp"
#include "support/pantopt_process.hpp"

namespace pantopt::test_support {
namespace {

using nlohmann::json;

const std::string kFingerprint =
    "command:9f1c2a7b55e04d3a8c6b1e2f3a4b5c6d;geometry=data/pantographs/generic-1600.toml";

// A store with rows of every kind in two campaigns.
void write_store(const std::string& path) {
  ResultsStore store(path);
  const auto paper = store.ensure_campaign("paper-350", "[campaign]\nname = \"paper-350\"\n", "h1");
  Evaluation ok;
  ok.point = {4.75, Direction::upstream, 350.0};
  ok.status = EvaluationStatus::ok;
  ok.uplift_N = 49.15000000000001;  // needs all 17 digits
  ok.baffle_lift_N = 1.89;
  ok.outputs = {{"drag_N", 80.25}, {"baffle_upper_lift_N", -1e-7}};
  ok.components_json = R"({"panhead":{"Fx_N":1.5,"Fz_N":10.25}})";
  ok.source = "command";
  ok.started_at = "2026-12-16T10:00:00.000Z";
  ok.finished_at = "2026-12-16T10:03:20.125Z";
  ok.run_dir = "/scratch/runs/a 4.75, up";
  ok.job_id = "42";
  ok.attempt = 2;
  store.record_evaluation(paper, kFingerprint, ok);

  Evaluation failed;
  failed.point = {17.0, Direction::downstream, 350.0};
  failed.status = EvaluationStatus::failed;
  failed.message = "command exited with code 3: \"mesh failed\",\nsee log";
  failed.source = "command";
  failed.started_at = "2026-12-16T10:00:00.500Z";
  failed.finished_at = "2026-12-16T10:00:09.000Z";
  failed.run_dir = "/scratch/runs/p17";
  store.record_evaluation(paper, kFingerprint, failed);

  Evaluation pending;
  pending.point = {-17.0, Direction::upstream, 350.0};
  pending.status = EvaluationStatus::pending;
  pending.source = "command";
  pending.started_at = "2026-12-16T10:05:00.000Z";
  pending.run_dir = "/scratch/runs/m17";
  pending.job_id = "43";
  store.record_evaluation(paper, kFingerprint, pending);

  const auto imported = store.ensure_campaign("#other", "imported from t.csv", "");
  Evaluation bare;
  bare.point = {std::nullopt, Direction::downstream, 300.0};
  bare.status = EvaluationStatus::ok;
  bare.uplift_N = -27.1;
  bare.source = "table3";
  bare.outputs = {{"frame_lift_N", 3.5}};
  store.record_evaluation(imported, "import", bare);
}

TEST(ExportCli, CsvRoundTripThroughImportGivesTheSameBytes) {
  CliWorkspace work;
  write_store(work.file("a.db"));
  const CliResult first = work.run({"export", "--store", "a.db", "--format", "csv"});
  ASSERT_EQ(first.exit_status, 0) << first.err;
  ASSERT_EQ(work.run({"export", "--store", "a.db", "--out", "a.csv"}).exit_status, 0);
  EXPECT_EQ(read_text(work.file("a.csv")), first.out) << "--out writes what stdout shows";

  const CliResult imported = work.run({"import", "--store", "b.db", "a.csv"});
  ASSERT_EQ(imported.exit_status, 0) << imported.err;
  EXPECT_NE(imported.out.find("campaigns '#other', 'paper-350'"), std::string::npos)
      << imported.out;
  const CliResult second = work.run({"export", "--store", "b.db", "--format", "csv"});
  ASSERT_EQ(second.exit_status, 0) << second.err;
  EXPECT_EQ(second.out, first.out);

  // The rows as stored, field for field.
  const auto a = ResultsStore(work.file("a.db")).evaluations({});
  const auto b = ResultsStore(work.file("b.db")).evaluations({});
  ASSERT_EQ(b.size(), 4u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Evaluation &x = a[i].evaluation, &y = b[i].evaluation;
    EXPECT_EQ(b[i].campaign, a[i].campaign);
    EXPECT_EQ(b[i].fingerprint, a[i].fingerprint);
    EXPECT_EQ(y.point.key(), x.point.key());
    EXPECT_EQ(y.status, x.status);
    EXPECT_EQ(y.uplift_N, x.uplift_N);
    EXPECT_EQ(y.baffle_lift_N, x.baffle_lift_N);
    EXPECT_EQ(y.outputs, x.outputs);
    EXPECT_EQ(y.components_json, x.components_json);
    EXPECT_EQ(y.source, x.source);
    EXPECT_EQ(y.message, x.message);
    EXPECT_EQ(y.started_at, x.started_at);
    EXPECT_EQ(y.finished_at, x.finished_at);
    EXPECT_EQ(y.run_dir, x.run_dir);
    EXPECT_EQ(y.job_id, x.job_id);
    EXPECT_EQ(y.attempt, x.attempt);
  }
  EXPECT_EQ(*b[0].evaluation.uplift_N, 49.15000000000001);
  EXPECT_EQ(b[0].fingerprint, kFingerprint) << "in full";
  EXPECT_EQ(b[1].evaluation.message, "command exited with code 3: \"mesh failed\",\nsee log");
}

// Numbers whose shortest text is in exponent form were written so ("1e+05", "2e+06", "3e-04"):
// from 1e-4 to below 1e15 they are plain decimals now, as in the JSON export, and read back.
TEST(ExportCli, LargeAndSmallOutputsArePlainDecimalsInCsv) {
  CliWorkspace work;
  {
    ResultsStore store(work.file("a.db"));
    Evaluation e;
    e.point = {0.0003, Direction::downstream, 100.0};
    e.status = EvaluationStatus::ok;
    e.uplift_N = 100000.0;
    e.outputs = {{"cells", 2e6}, {"residual", 1e-7}};
    e.source = "table";
    store.record_evaluation(store.ensure_campaign("big", "", ""), "import", e);
  }
  const CliResult first = work.run({"export", "--store", "a.db"});
  ASSERT_EQ(first.exit_status, 0) << first.err;
  const auto lines = split_lines(first.out);
  ASSERT_EQ(lines.size(), 3u) << first.out;  // the comment, the header, the row
  EXPECT_EQ(lines[2].rfind("big,import,downstream,0.0003,100,ok,100000,,2000000,1e-07,table,", 0),
            0u)
      << lines[2];
  work.write("a.csv", first.out);
  ASSERT_EQ(work.run({"import", "--store", "b.db", "a.csv"}).exit_status, 0);
  const auto rows = ResultsStore(work.file("b.db")).evaluations({});
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(*rows[0].evaluation.point.angle_deg, 0.0003);
  EXPECT_EQ(*rows[0].evaluation.uplift_N, 100000.0);
  EXPECT_EQ(rows[0].evaluation.outputs.at("cells"), 2e6);
  EXPECT_EQ(rows[0].evaluation.outputs.at("residual"), 1e-7);
}

TEST(ExportCli, JsonRoundTripThroughImportGivesTheSameBytes) {
  CliWorkspace work;
  write_store(work.file("a.db"));
  const CliResult first = work.run({"export", "--store", "a.db", "--format", "json"});
  ASSERT_EQ(first.exit_status, 0) << first.err;
  const json document = json::parse(first.out);
  EXPECT_EQ(document.at("format_version"), 1);
  const json& rows = document.at("evaluations");
  ASSERT_EQ(rows.size(), 4u);
  const json& ok = rows[0];
  EXPECT_EQ(ok.at("campaign"), "paper-350");
  EXPECT_EQ(ok.at("fingerprint"), kFingerprint);
  EXPECT_EQ(ok.at("angle_deg").get<double>(), 4.75);
  EXPECT_EQ(ok.at("direction"), "upstream");
  EXPECT_EQ(ok.at("uplift_N").get<double>(), 49.15000000000001);
  EXPECT_EQ(ok.at("baffle_lift_N").get<double>(), 1.89);
  EXPECT_EQ(ok.at("outputs").at("drag_N").get<double>(), 80.25);
  EXPECT_EQ(ok.at("components").at("panhead").at("Fz_N").get<double>(), 10.25);
  EXPECT_EQ(ok.at("run_dir"), "/scratch/runs/a 4.75, up");
  EXPECT_EQ(ok.at("job_id"), "42");
  EXPECT_EQ(ok.at("attempt"), 2);
  EXPECT_EQ(rows[1].at("status"), "failed");
  EXPECT_TRUE(rows[1].at("uplift_N").is_null());
  EXPECT_EQ(rows[2].at("status"), "pending");
  EXPECT_TRUE(rows[3].at("angle_deg").is_null());
  EXPECT_EQ(rows[3].at("speed_kmh").get<double>(), 300.0);

  work.write("a.json", first.out);
  const CliResult imported = work.run({"import", "--store", "b.db", "a.json"});
  ASSERT_EQ(imported.exit_status, 0) << imported.err;
  const CliResult second = work.run({"export", "--store", "b.db", "--format", "json"});
  ASSERT_EQ(second.exit_status, 0) << second.err;
  EXPECT_EQ(second.out, first.out);
  // And across formats: the JSON-imported store exports the same CSV as the original.
  EXPECT_EQ(work.run({"export", "--store", "b.db"}).out,
            work.run({"export", "--store", "a.db"}).out);

  // A later format, or an implausible point, is refused naming it; nothing is imported.
  const auto refused = [&](json changed, const std::string& says) {
    work.write("changed.json", changed.dump());
    const CliResult r = work.run({"import", "--store", "c.db", "changed.json"});
    EXPECT_EQ(r.exit_status, 1) << changed.dump();
    EXPECT_NE(r.err.find(says), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(work.file("c.db")));
  };
  json later = document;
  later["format_version"] = 99;
  refused(later, "changed.json: format_version '99' is not one this pantopt reads");
  json stopped = document;
  stopped["evaluations"][1]["speed_kmh"] = 0;
  refused(stopped,
          "changed.json: evaluation 2: field 'speed_kmh' must be from 1 to 1000 km/h, got 0");
  json turned = document;
  turned["evaluations"][0]["angle_deg"] = -120;
  refused(turned, "changed.json: evaluation 1: field 'angle_deg' must be within +/-90 deg");
}

TEST(ExportCli, CampaignSelectsItsRowsAndAMistypedOneGetsASuggestion) {
  CliWorkspace work;
  write_store(work.file("a.db"));
  const CliResult one =
      work.run({"export", "--store", "a.db", "--campaign", "paper-350", "--format", "json"});
  ASSERT_EQ(one.exit_status, 0) << one.err;
  EXPECT_EQ(json::parse(one.out).at("evaluations").size(), 3u);
  const CliResult typo = work.run({"export", "--store", "a.db", "--campaign", "paper-305"});
  EXPECT_EQ(typo.exit_status, 1);
  EXPECT_NE(typo.err.find("no campaign 'paper-305'"), std::string::npos) << typo.err;
  EXPECT_NE(typo.err.find("did you mean 'paper-350'?"), std::string::npos) << typo.err;
  EXPECT_EQ(work.run({"export", "--store", "a.db", "--format", "xml"}).exit_status, 2);
  EXPECT_EQ(work.run({"export", "--store", "missing.db"}).exit_status, 1);
}

// --out naming the store (by its name, a companion file or a link) would destroy every evaluation:
// export and report refuse it, and the store stays as it was.
TEST(ExportCli, AnOutputNamingTheStoreIsRefusedAndTheStoreIsKept) {
  CliWorkspace work;
  write_store(work.file("a.db"));
  const std::string before = read_text(work.file("a.db"));
  std::filesystem::create_symlink(work.file("a.db"), work.file("link.html"));
  for (const char* command : {"export", "report"})
    for (const char* out : {"a.db", "./a.db", "link.html", "a.db-wal"}) {
      std::vector<std::string> args = {command, "--store", "a.db", "--out", out};
      if (std::string(command) == "report") args.insert(args.end(), {"--campaign", "paper-350"});
      const CliResult refused = work.run(args);
      EXPECT_EQ(refused.exit_status, 1) << command << " " << out;
      EXPECT_NE(refused.err.find("--out '" + std::string(out) + "' is the store a.db"),
                std::string::npos)
          << refused.err;
      EXPECT_EQ(read_text(work.file("a.db")), before) << command << " " << out;
    }
  EXPECT_EQ(work.run({"status", "--store", "a.db"}).exit_status, 0);
}

// calibrate --out wrote its TOML over any file: over the store it had just read (every evaluation
// lost), over its -wal file, over another store. It now refuses them as export and report do, and
// every --out refuses an SQLite database that is not the store it reads.
TEST(ExportCli, NoOutputIsWrittenOverTheStoreOrAnotherSqliteDatabase) {
  CliWorkspace work;
  write_store(work.file("a.db"));
  write_store(work.file("other.db"));
  const std::string store = read_text(work.file("a.db"));
  const std::string other = read_text(work.file("other.db"));
  for (const char* out : {"a.db", "a.db-wal"}) {
    const CliResult refused = work.run({"calibrate", "--store", "a.db", "--out", out});
    EXPECT_EQ(refused.exit_status, 1) << out;
    EXPECT_NE(refused.err.find("--out '" + std::string(out) + "' is the store a.db"),
              std::string::npos)
        << refused.err;
  }
  const std::string database =
      "--out 'other.db' is an SQLite database (a results store?): writing there would destroy "
      "what it holds; give another file";
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"calibrate", "--out", "other.db"},
        {"calibrate", "--store", "a.db", "--out", "other.db"},
        {"export", "--store", "a.db", "--out", "other.db"},
        {"report", "--store", "a.db", "--campaign", "paper-350", "--out", "other.db"}}) {
    const CliResult refused = work.run(args);
    EXPECT_EQ(refused.exit_status, 1) << args[0];
    EXPECT_NE(refused.err.find(database), std::string::npos) << refused.err;
  }
  EXPECT_EQ(read_text(work.file("a.db")), store);
  EXPECT_EQ(read_text(work.file("other.db")), other);
  // A parameter file may be replaced: calibrate writes it whole.
  work.write("model.toml", "# an older calibration\n");
  const CliResult written = work.run({"calibrate", "--out", "model.toml"});
  EXPECT_EQ(written.exit_status, 0) << written.err;
  EXPECT_EQ(read_text(work.file("model.toml")).rfind("# built-in model", 0), 0u);
}

// --out: a regular file is replaced whole, keeping its mode; a link is written through and kept;
// a FIFO without a reader and a directory are errors (no hang); and a store reached through a
// link has its companion files beside its target, refused there too.
TEST(ExportCli, OutReplacesAFileWholeWritesThroughALinkAndNeverHangsOnAFifo) {
  namespace fs = std::filesystem;
  CliWorkspace work;
  write_store(work.file("a.db"));
  const CliResult expected = work.run({"export", "--store", "a.db"});
  ASSERT_EQ(expected.exit_status, 0) << expected.err;

  work.write("old.csv", "old\n");
  fs::permissions(work.file("old.csv"), fs::perms(0640));
  ASSERT_EQ(work.run({"export", "--store", "a.db", "--out", "old.csv"}).exit_status, 0);
  EXPECT_EQ(read_text(work.file("old.csv")), expected.out);
  EXPECT_EQ(fs::status(work.file("old.csv")).permissions() & fs::perms::all, fs::perms(0640));

  work.write("target.csv", "");
  fs::create_symlink("target.csv", work.file("link.csv"));
  ASSERT_EQ(work.run({"export", "--store", "a.db", "--out", "link.csv"}).exit_status, 0);
  EXPECT_TRUE(fs::is_symlink(work.file("link.csv")));
  EXPECT_EQ(read_text(work.file("target.csv")), expected.out);

  ASSERT_EQ(::mkfifo(work.file("fifo").c_str(), 0600), 0);
  const CliResult fifo = work.run({"export", "--store", "a.db", "--out", "fifo"});
  EXPECT_EQ(fifo.exit_status, 1);
  EXPECT_NE(fifo.err.find("cannot write to fifo"), std::string::npos) << fifo.err;
  fs::create_directory(work.file("folder"));
  EXPECT_NE(work.run({"export", "--store", "a.db", "--out", "folder"}).err.find("is a directory"),
            std::string::npos);

  fs::create_symlink("a.db", work.file("store-link.db"));
  const CliResult lock = work.run({"export", "--store", "store-link.db", "--out", "a.db.lock"});
  EXPECT_EQ(lock.exit_status, 1);
  EXPECT_NE(lock.err.find("is the store store-link.db (its .lock file)"), std::string::npos)
      << lock.err;
  EXPECT_FALSE(fs::exists(work.file("a.db.lock")));
}

// The commands that fit a store's evaluations say when they pool several campaigns, and a
// mistyped --campaign gets the nearest name.
TEST(ExportCli, FittingAStoreOfSeveralCampaignsWarnsAndATypoGetsASuggestion) {
  CliWorkspace work;
  write_store(work.file("a.db"));
  for (const char* command : {"fit", "optimize", "predict"}) {
    const CliResult pooled = work.run({command, "--store", "a.db"});
    EXPECT_NE(pooled.err.find("warning: a.db holds 2 campaigns (paper-350, "), std::string::npos)
        << command << ": " << pooled.err;
    EXPECT_NE(pooled.err.find("give --campaign NAME"), std::string::npos) << pooled.err;
    const CliResult typo = work.run({command, "--store", "a.db", "--campaign", "paper-305"});
    EXPECT_EQ(typo.exit_status, 1) << command;
    EXPECT_NE(typo.err.find("no campaign 'paper-305' in a.db (did you mean 'paper-350'?)"),
              std::string::npos)
        << command << ": " << typo.err;
  }
}

TEST(ExportCli, ImportWithCampaignOverridesTheExportsCampaignsAndOldTablesStillImport) {
  CliWorkspace work;
  write_store(work.file("a.db"));
  ASSERT_EQ(work.run({"export", "--store", "a.db", "--out", "a.csv"}).exit_status, 0);
  ASSERT_EQ(work.run({"import", "--store", "c.db", "--campaign", "all", "a.csv"}).exit_status, 0);
  const auto rows = ResultsStore(work.file("c.db")).evaluations({});
  ASSERT_EQ(rows.size(), 4u);
  for (const auto& row : rows) EXPECT_EQ(row.campaign, "all");
  EXPECT_EQ(rows[0].fingerprint, kFingerprint);

  // The paper's table (no export columns) imports as before: status ok, source per row.
  ASSERT_EQ(work.import_paper("d.db").exit_status, 0);
  for (const auto& row : ResultsStore(work.file("d.db")).evaluations({})) {
    EXPECT_EQ(row.fingerprint, "import");
    EXPECT_EQ(row.campaign, "import:uplift_350kmh");
    EXPECT_TRUE(row.evaluation.ok());
    EXPECT_FALSE(row.evaluation.source.empty());
  }
  // A failed row of an export needs no uplift; an ok row does.
  work.write("bad.csv",
             "campaign,fingerprint,direction,angle_deg,speed_kmh,status,uplift_N\n"
             "c,f,downstream,1,350,ok,\n");
  const CliResult bad = work.run({"import", "--store", "e.db", "bad.csv"});
  EXPECT_EQ(bad.exit_status, 1);
  EXPECT_NE(bad.err.find("bad.csv:2: column 'uplift_N' is empty"), std::string::npos) << bad.err;
  work.write("bad-status.csv",
             "direction,angle_deg,speed_kmh,status,uplift_N\n"
             "downstream,1,350,done,1\n");
  const CliResult bad_status = work.run({"import", "--store", "e.db", "bad-status.csv"});
  EXPECT_EQ(bad_status.exit_status, 1);
  EXPECT_NE(bad_status.err.find("bad-status.csv:2: column 'status'"), std::string::npos)
      << bad_status.err;
}

}  // namespace
}  // namespace pantopt::test_support
