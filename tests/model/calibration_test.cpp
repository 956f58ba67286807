// The reduced model against the paper's published numbers, and its calibration.
#include "pantopt/core/pantograph/calibration.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "pantopt/core/error.hpp"
#include "pantopt/core/pantograph/model_evaluator.hpp"
#include "pantopt/core/pantograph/reduced_model_file.hpp"

namespace pantopt {
namespace {

const std::string kPublished = std::string(PANTOPT_DATA_DIR) + "/paper/uplift_350kmh.csv";
const std::string kCommitted = std::string(PANTOPT_DATA_DIR) + "/models/reduced-350.toml";

TEST(ReducedModelCalibration, CommittedModelReproducesEveryPublishedNumberWithin3N) {
  const std::vector<PublishedUplift> rows = read_published_uplifts(kPublished);
  ModelEvaluator model(load_reduced_model_parameters(kCommitted), kCommitted);
  int uplifts = 0, baffle_lifts = 0, no_baffle = 0;
  std::printf("%-10s %6s %-13s %10s %10s %9s\n", "direction", "angle", "quantity", "published",
              "model", "residual");
  auto check = [&](const PublishedUplift& row, const char* quantity, double published,
                   double modelled) {
    const double residual = modelled - published;
    std::printf(
        "%-10s %6s %-13s %10.2f %10.2f %+9.3f\n", to_string(row.point.direction).c_str(),
        row.point.angle_deg ? std::to_string(*row.point.angle_deg).substr(0, 6).c_str() : "none",
        quantity, published, modelled, residual);
    EXPECT_LE(std::abs(residual), 3.0) << row.point.describe() << " " << quantity;
  };
  for (const PublishedUplift& row : rows) {
    const Evaluation e = model.evaluate(row.point, {});
    ASSERT_TRUE(e.ok()) << e.message;
    check(row, "uplift_N", row.uplift_N, *e.uplift_N);
    ++uplifts;
    if (!row.point.angle_deg) ++no_baffle;
    if (row.baffle_lift_N) {
      check(row, "baffle_lift_N", *row.baffle_lift_N, *e.baffle_lift_N);
      ++baffle_lifts;
    }
  }
  // Tables 3 and 5: 8 rows with a baffle and 2 without, 8 installed baffle lifts.
  EXPECT_EQ(uplifts, 10);
  EXPECT_EQ(no_baffle, 2);
  EXPECT_EQ(baffle_lifts, 8);
}

TEST(ReducedModelCalibration, RecalibratingReproducesTheCommittedParameters) {
  const CalibrationResult fit = calibrate_reduced_model(read_published_uplifts(kPublished));
  std::cout << fit.solver_report << "\n" << format_residual_table(fit);
  EXPECT_TRUE(fit.converged) << fit.solver_report;
  ASSERT_EQ(fit.residuals.size(), 18u);
  EXPECT_LE(fit.max_abs_N, 3.0);

  const auto committed = load_reduced_model_parameters(kCommitted).pack();
  const auto recalibrated = fit.parameters.pack();
  for (int i = 0; i < ReducedModelParameters::kCount; ++i) {
    EXPECT_NEAR(recalibrated[i], committed[i], 1e-5 * std::max(1.0, std::abs(committed[i])))
        << ReducedModelParameters::packed_name(i);
  }
  EXPECT_EQ(fit.parameters.reference_speed_kmh, 350.0);
}

TEST(ReducedModelCalibration, ResidualTableMatchesTheModelItDescribes) {
  const CalibrationResult fit = calibrate_reduced_model(read_published_uplifts(kPublished));
  const ReducedModel model(fit.parameters);
  double sum_squares = 0.0;
  for (const CalibrationResidual& r : fit.residuals) {
    const ReducedModelOutput out = model.evaluate(r.point);
    const double modelled = r.quantity == "uplift_N" ? out.uplift_N : out.baffle_lift_N;
    EXPECT_NEAR(r.model_N, modelled, 1e-9) << r.point.describe() << " " << r.quantity;
    sum_squares += r.residual_N() * r.residual_N();
  }
  EXPECT_NEAR(fit.rms_N, std::sqrt(sum_squares / fit.residuals.size()), 1e-12);
}

TEST(ReducedModelCalibration, RejectsTooFewPublishedNumbers) {
  std::vector<PublishedUplift> rows = read_published_uplifts(kPublished);
  rows.resize(3);  // downstream only: 5 numbers, no upstream baffle row
  EXPECT_THROW(calibrate_reduced_model(rows), Error);
}

TEST(ReducedModelCalibration, RejectsARowWithoutABaffleForADirection) {
  std::vector<PublishedUplift> rows;
  for (const PublishedUplift& row : read_published_uplifts(kPublished)) {
    if (row.point.direction == Direction::downstream || !row.point.angle_deg) rows.push_back(row);
  }
  try {
    calibrate_reduced_model(rows);
    FAIL() << "expected pantopt::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("upstream"), std::string::npos) << e.what();
  }
}

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

TEST(ReadPublishedUplifts, ReadsTheTablesRows) {
  const std::vector<PublishedUplift> rows = read_published_uplifts(kPublished);
  ASSERT_EQ(rows.size(), 10u);
  EXPECT_EQ(rows[0].point.direction, Direction::downstream);
  EXPECT_FALSE(rows[0].point.angle_deg.has_value());
  EXPECT_DOUBLE_EQ(rows[0].uplift_N, -27.10);
  EXPECT_FALSE(rows[0].baffle_lift_N.has_value());
  EXPECT_DOUBLE_EQ(*rows[9].point.angle_deg, 4.75);
  EXPECT_DOUBLE_EQ(*rows[9].baffle_lift_N, 1.89);
  EXPECT_EQ(rows[9].source, "table5");
}

TEST(ReadPublishedUplifts, NamesAMissingColumn) {
  const std::string path =
      write_temp("pantopt-model-no_lift.csv", "direction,angle_deg,speed_kmh,uplift_N\n");
  try {
    read_published_uplifts(path);
    FAIL() << "expected pantopt::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("baffle_lift_N"), std::string::npos) << e.what();
  }
}

TEST(ReadPublishedUplifts, NamesTheLineOfABadNumber) {
  const std::string path = write_temp("pantopt-model-bad.csv",
                                      "# comment\n"
                                      "direction,angle_deg,speed_kmh,uplift_N,baffle_lift_N\n"
                                      "downstream,4.75,350,48.89,76.35\n"
                                      "upstream,4.75,fast,49.15,1.89\n");
  try {
    read_published_uplifts(path);
    FAIL() << "expected pantopt::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("pantopt-model-bad.csv:4"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("fast"), std::string::npos) << e.what();
  }
}

TEST(ReadPublishedUplifts, MissingFileIsAnError) {
  EXPECT_THROW(read_published_uplifts(testing::TempDir() + "pantopt-model-does-not-exist.csv"),
               Error);
}

}  // namespace
}  // namespace pantopt
