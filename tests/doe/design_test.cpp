#include "pantopt/doe/design.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "pantopt/core/error.hpp"

namespace pantopt::doe {
namespace {

const InputBox kAngleBox{{-17.0}, {17.0}};
const InputBox kAngleSpeedBox{{-17.0, 250.0}, {17.0, 400.0}};

void expect_inside(const DesignRows& rows, const InputBox& box) {
  for (const auto& row : rows) {
    ASSERT_EQ(row.size(), box.lower.size());
    for (std::size_t j = 0; j < row.size(); ++j) {
      EXPECT_GE(row[j], box.lower[j]);
      EXPECT_LE(row[j], box.upper[j]);
    }
  }
}

TEST(Design, GridHasBothEndsAndEvenSpacing) {
  const DesignRows rows = grid_design(kAngleBox, 3);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_DOUBLE_EQ(rows[0][0], -17.0);
  EXPECT_DOUBLE_EQ(rows[1][0], 0.0);
  EXPECT_DOUBLE_EQ(rows[2][0], 17.0);
  EXPECT_EQ(grid_design(kAngleSpeedBox, 4).size(), 16u);
}

TEST(Design, LatinHypercubeHasOnePointPerStratumInEveryInput) {
  const int n = 8;
  const DesignRows rows = latin_hypercube_design(kAngleSpeedBox, n, 7);
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(n));
  expect_inside(rows, kAngleSpeedBox);
  for (std::size_t j = 0; j < 2; ++j) {
    std::set<int> strata;
    for (const auto& row : rows) {
      const double unit =
          (row[j] - kAngleSpeedBox.lower[j]) / (kAngleSpeedBox.upper[j] - kAngleSpeedBox.lower[j]);
      strata.insert(static_cast<int>(std::floor(unit * n)));
    }
    EXPECT_EQ(strata.size(), static_cast<std::size_t>(n)) << "input " << j;
  }
  EXPECT_EQ(rows, latin_hypercube_design(kAngleSpeedBox, n, 7)) << "deterministic for a seed";
}

// The maximin criterion: the smallest distance between two rows, in the unit box.
double min_unit_distance(const DesignRows& rows) {
  double best = 1e300;
  for (std::size_t a = 0; a < rows.size(); ++a)
    for (std::size_t b = a + 1; b < rows.size(); ++b)
      best = std::min(
          best, std::hypot((rows[a][0] - rows[b][0]) / 34.0, (rows[a][1] - rows[b][1]) / 150.0));
  return best;
}

TEST(Design, MaximinSpreadsPointsBetterThanOneRandomHypercube) {
  const double chosen = min_unit_distance(latin_hypercube_design(kAngleSpeedBox, 10, 3, 200));
  const double single = min_unit_distance(latin_hypercube_design(kAngleSpeedBox, 10, 3, 1));
  EXPECT_GT(chosen, single);
}

TEST(Design, MaximinOfManyCandidatesBeatsTheMedianPlainHypercube) {
  // The criterion of 101 plain (single-candidate) hypercubes over seeds: the best of 200
  // candidates beats their median for every seed, by far (measured: 1.6 to 2.1 times for seeds
  // 1 to 5).
  std::vector<double> plain;
  for (unsigned seed = 1000; seed < 1101; ++seed)
    plain.push_back(min_unit_distance(latin_hypercube_design(kAngleSpeedBox, 10, seed, 1)));
  std::nth_element(plain.begin(), plain.begin() + 50, plain.end());
  const double median = plain[50];
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const double chosen = min_unit_distance(latin_hypercube_design(kAngleSpeedBox, 10, seed));
    EXPECT_GT(chosen, 1.4 * median) << "seed " << seed;
  }
}

TEST(Design, SobolPointsAreDistinctAndInside) {
  const DesignRows rows = sobol_design(kAngleSpeedBox, 16);
  ASSERT_EQ(rows.size(), 16u);
  expect_inside(rows, kAngleSpeedBox);
  std::set<std::vector<double>> distinct(rows.begin(), rows.end());
  EXPECT_EQ(distinct.size(), rows.size());
  // Points 0..2^k-1 of a Sobol sequence stratify each input into 2^k equal intervals; Boost skips
  // the origin, so the first 2^k - 1 points it gives fall in distinct intervals.
  std::set<int> strata;
  for (int i = 0; i < 15; ++i)
    strata.insert(static_cast<int>(std::floor((rows[i][0] + 17.0) / 34.0 * 16)));
  EXPECT_EQ(strata.size(), 15u);
}

TEST(Design, BadBoxesAndCountsAreErrors) {
  EXPECT_THROW(grid_design({{1.0}, {1.0}}, 3), Error);
  EXPECT_THROW(latin_hypercube_design(kAngleBox, 0, 1), Error);
  EXPECT_THROW(sobol_design({{0.0, 1.0}, {1.0}}, 4), Error);
}

}  // namespace
}  // namespace pantopt::doe
