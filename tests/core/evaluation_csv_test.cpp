#include "pantopt/core/evaluation_csv.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "pantopt/core/error.hpp"
#include "support/temp_dir.hpp"

namespace pantopt {
namespace {

const std::string kPaperTable = std::string(PANTOPT_DATA_DIR) + "/paper/uplift_350kmh.csv";

std::vector<Evaluation> parse(const std::string& text, const std::string& name = "uplift.csv") {
  std::istringstream in(text);
  return read_evaluations_csv(in, name);
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const Error& e) {
    return e.what();
  }
  return "no pantopt::Error thrown";
}

const Evaluation& row(const std::vector<Evaluation>& rows, Direction direction,
                      std::optional<double> angle_deg) {
  for (const Evaluation& e : rows)
    if (e.point.direction == direction && e.point.angle_deg == angle_deg) return e;
  throw std::runtime_error("no such row");
}

TEST(EvaluationCsv, ReadsThePapersTable) {
  const std::vector<Evaluation> rows = read_evaluations_csv(kPaperTable);
  ASSERT_EQ(rows.size(), 10u);
  for (const Evaluation& e : rows) {
    EXPECT_TRUE(e.ok());
    EXPECT_EQ(e.point.speed_kmh, 350.0);
  }
  const Evaluation& up = row(rows, Direction::upstream, 4.75);
  EXPECT_EQ(*up.uplift_N, 49.15);
  EXPECT_EQ(*up.baffle_lift_N, 1.89);
  EXPECT_EQ(up.source, "table5");
  EXPECT_TRUE(up.outputs.empty());  // the table 5 rows leave the part lifts empty

  const Evaluation& bare = row(rows, Direction::downstream, std::nullopt);
  EXPECT_EQ(*bare.uplift_N, -27.10);
  EXPECT_FALSE(bare.baffle_lift_N);
  EXPECT_EQ(bare.source, "table3");

  const Evaluation& minus17 = row(rows, Direction::downstream, -17.0);
  EXPECT_EQ(*minus17.uplift_N, -44.89);
  EXPECT_EQ(*minus17.baffle_lift_N, -17.91);
  EXPECT_EQ(minus17.outputs.at("baffle_upper_lift_N"), 12.92);
  EXPECT_EQ(minus17.outputs.at("baffle_lower_lift_N"), -62.73);
  EXPECT_EQ(minus17.outputs.size(), 2u);
  EXPECT_EQ(*row(rows, Direction::upstream, 17.0).uplift_N, 26.15);
}

TEST(EvaluationCsv, AcceptsDirectionSpellingsQuotesBlanksAndWindowsLineEnds) {
  const std::vector<Evaluation> rows = parse(
      "\xEF\xBB\xBF# comment\r\n"
      "\r\n"
      "direction, angle_deg ,speed_kmh,uplift_N,source\r\n"
      "knuckle-downstream, -17 ,\"350\",+12.5,\"CFD, run \"\"7\"\"\"\r\n"
      "  # an indented comment\r\n"
      "KU,,300,1e1,\"two\nlines\"\r\n");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].point.direction, Direction::downstream);
  EXPECT_EQ(*rows[0].point.angle_deg, -17.0);
  EXPECT_EQ(rows[0].point.speed_kmh, 350.0);
  EXPECT_EQ(*rows[0].uplift_N, 12.5);
  EXPECT_EQ(rows[0].source, "CFD, run \"7\"");
  EXPECT_EQ(rows[1].point.direction, Direction::upstream);
  EXPECT_FALSE(rows[1].point.angle_deg);
  EXPECT_EQ(*rows[1].uplift_N, 10.0);
  EXPECT_EQ(rows[1].source, "two\nlines");
}

TEST(EvaluationCsv, SourceDefaultsToTheFileName) {
  const std::vector<Evaluation> rows =
      parse("direction,angle_deg,speed_kmh,uplift_N,source\nup,0,350,81.47,\nup,17,350,26.15,cfd\n",
            "/some/where/old_study.csv");
  EXPECT_EQ(rows[0].source, "old_study.csv");
  EXPECT_EQ(rows[1].source, "cfd");
  EXPECT_EQ(parse("direction,angle_deg,speed_kmh,uplift_N\nup,0,350,81.47\n", "a/b.csv")[0].source,
            "b.csv");
}

TEST(EvaluationCsv, KeepsUnknownNumericColumnsAsOutputsAndSkipsTheirEmptyCells) {
  const std::vector<Evaluation> rows = parse(
      "direction,angle_deg,speed_kmh,uplift_N,drag_N,notes\nup,0,350,1,,\ndown,0,350,2,3.5,\n");
  EXPECT_TRUE(rows[0].outputs.empty());
  EXPECT_EQ(rows[1].outputs, (std::map<std::string, double>{{"drag_N", 3.5}}));
}

TEST(EvaluationCsv, ErrorsNameFileLineColumnAndValue) {
  const std::string header = "# a\n# b\ndirection,angle_deg,speed_kmh,uplift_N,baffle_lift_N,x\n";
  EXPECT_EQ(error_of(header + "up,0,350,1,,\nup,1,350,2,,\n\nup,2,350,abc,,\n"),
            "uplift.csv:7: column 'uplift_N': 'abc' is not a number");
  EXPECT_EQ(error_of("# a\n# b\ndirection,angle_deg,speed_kmh,baffle_lift_N\n"),
            "uplift.csv:3: header lacks required column 'uplift_N'");
  EXPECT_EQ(error_of(header + "up,0,350,1,,fine\n"),
            "uplift.csv:4: column 'x': 'fine' is not a number");
  EXPECT_EQ(error_of(header + "up,0,350,,,\n"), "uplift.csv:4: column 'uplift_N' is empty");
  EXPECT_EQ(error_of(header + "up,0,,1,,\n"), "uplift.csv:4: column 'speed_kmh' is empty");
  EXPECT_EQ(error_of(header + "up,4.75deg,350,1,,\n"),
            "uplift.csv:4: column 'angle_deg': '4.75deg' is not a number");
  EXPECT_EQ(error_of(header + "up,0,350,inf,,\n"),
            "uplift.csv:4: column 'uplift_N': 'inf' is not a finite number");
  EXPECT_EQ(error_of(header + "up,0,350,1\n"),
            "uplift.csv:4: 4 fields, but the header has 6 columns");
  EXPECT_EQ(error_of(header + "\"up,0,350,1,,\n"), "uplift.csv:4: quoted field is not closed");
  EXPECT_NE(error_of(header + "sideways,0,350,1,,\n")
                .find("uplift.csv:4: column 'direction': "
                      "unknown direction 'sideways'"),
            std::string::npos);
  EXPECT_EQ(error_of("direction,angle_deg,speed_kmh,uplift_N,uplift_N\n"),
            "uplift.csv:1: header names column 'uplift_N' twice");
  EXPECT_EQ(error_of("# only comments\n").rfind("uplift.csv: no header line", 0), 0u);
  // Implausible points (core/design_point.hpp): the q-scaling of the model over speed divides by
  // the dynamic pressure, and 0 km/h would make it infinite.
  EXPECT_EQ(error_of(header + "up,0,0,1,,\n"),
            "uplift.csv:4: column 'speed_kmh': must be from 1 to 1000 km/h, got 0");
  EXPECT_EQ(error_of(header + "up,0,-350,1,,\n"),
            "uplift.csv:4: column 'speed_kmh': must be from 1 to 1000 km/h, got -350");
  EXPECT_EQ(error_of(header + "up,1e308,350,1,,\n"),
            "uplift.csv:4: column 'angle_deg': must be within +/-90 deg, got 1e+308");
  EXPECT_EQ(error_of(header + "up,,1000,1,,\nup,-90,1,1,,\n"),
            "no pantopt::Error thrown");  // edges
}

TEST(EvaluationCsv, NamesAFileThatCannotBeOpened) {
  try {
    read_evaluations_csv("/nonexistent/uplift.csv");
    FAIL() << "no exception";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "evaluations table '/nonexistent/uplift.csv' cannot be read: No such file or "
                 "directory");
  }
}

TEST(EvaluationCsv, WrittenTablesReadBackToTheSameEvaluations) {
  std::vector<Evaluation> rows = read_evaluations_csv(kPaperTable);
  rows[0].source = " spaced, \"quoted\" ";
  rows[1].outputs["odd,name"] = 0.1 + 0.2;  // not 0.3: the text must keep every bit
  rows[2].point.angle_deg = 1.0 / 3.0;

  test_support::TempDir dir;
  const std::string path = dir.file("export.csv");
  {
    std::ofstream out(path);
    write_evaluations_csv(out, rows);
  }
  const std::vector<Evaluation> back = read_evaluations_csv(path);
  ASSERT_EQ(back.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(back[i].point.angle_deg, rows[i].point.angle_deg) << i;
    EXPECT_EQ(back[i].point.direction, rows[i].point.direction) << i;
    EXPECT_EQ(back[i].point.speed_kmh, rows[i].point.speed_kmh) << i;
    EXPECT_EQ(back[i].uplift_N, rows[i].uplift_N) << i;
    EXPECT_EQ(back[i].baffle_lift_N, rows[i].baffle_lift_N) << i;
    EXPECT_EQ(back[i].outputs, rows[i].outputs) << i;
    EXPECT_EQ(back[i].source, rows[i].source) << i;
  }
}

TEST(EvaluationCsv, RefusesToWriteWhatATableCannotHold) {
  std::vector<Evaluation> rows = read_evaluations_csv(kPaperTable);
  rows[3].status = EvaluationStatus::failed;
  std::ostringstream out;
  EXPECT_THROW(write_evaluations_csv(out, rows), Error);
  rows = read_evaluations_csv(kPaperTable);
  rows[3].outputs["source"] = 1.0;
  EXPECT_THROW(write_evaluations_csv(out, rows), Error);
}

TEST(EvaluationCsv, StoredRowsOfEveryStatusRoundTripToTheSameText) {
  StoredEvaluation ok;
  ok.campaign = "#c, 1";  // a leading '#' and a comma: quoted
  ok.fingerprint = "command:abc;geometry=x.toml";
  ok.evaluation.point = {0.1, Direction::upstream, 350.0};
  ok.evaluation.status = EvaluationStatus::ok;
  ok.evaluation.uplift_N = 0.30000000000000004;
  ok.evaluation.outputs = {{"drag_N", 1.0}};
  ok.evaluation.components_json = R"({"panhead":{"Fz_N":1}})";
  ok.evaluation.attempt = 3;
  StoredEvaluation failed;
  failed.campaign = "c";
  failed.fingerprint = "f";
  failed.evaluation.point = {std::nullopt, Direction::downstream, 300.0};
  failed.evaluation.status = EvaluationStatus::failed;
  failed.evaluation.message = " two\nlines, \"quoted\" ";
  failed.evaluation.run_dir = "/runs/p 1";
  StoredEvaluation pending = failed;
  pending.evaluation.status = EvaluationStatus::pending;
  pending.evaluation.job_id = "77";
  pending.evaluation.message.clear();

  std::ostringstream first;
  write_stored_evaluations_csv(first, {ok, failed, pending});
  std::istringstream in(first.str());
  const std::vector<StoredEvaluation> back = read_stored_evaluations_csv(in, "export.csv");
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(back[0].campaign, "#c, 1");
  EXPECT_EQ(back[0].fingerprint, ok.fingerprint);
  EXPECT_EQ(*back[0].evaluation.uplift_N, 0.30000000000000004);
  EXPECT_EQ(back[0].evaluation.components_json, ok.evaluation.components_json);
  EXPECT_EQ(back[0].evaluation.attempt, 3);
  EXPECT_EQ(back[1].evaluation.status, EvaluationStatus::failed);
  EXPECT_FALSE(back[1].evaluation.uplift_N);
  EXPECT_FALSE(back[1].evaluation.point.angle_deg);
  EXPECT_EQ(back[1].evaluation.message, failed.evaluation.message);
  EXPECT_EQ(back[1].evaluation.source, "") << "an export's empty source stays empty";
  EXPECT_EQ(back[1].evaluation.outputs.size(), 0u) << "an empty output cell is not measured";
  EXPECT_EQ(back[2].evaluation.status, EvaluationStatus::pending);
  EXPECT_EQ(back[2].evaluation.job_id, "77");
  std::ostringstream second;
  write_stored_evaluations_csv(second, back);
  EXPECT_EQ(second.str(), first.str());
}

TEST(EvaluationCsv, AnExportsAttemptMustBeAWholeNumber) {
  EXPECT_NE(error_of("direction,angle_deg,speed_kmh,uplift_N,attempt\n"
                     "downstream,1,350,2,1.5\n")
                .find("uplift.csv:2: column 'attempt': '1.5' is not a whole number >= 1"),
            std::string::npos);
}

}  // namespace
}  // namespace pantopt
