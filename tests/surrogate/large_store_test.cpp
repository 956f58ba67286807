// Beyond 2000 samples KrigingBuilder trains on a designed subset of 2000, says so, and stays accurate on
// a smooth function.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "pantopt/surrogate/kriging.hpp"

namespace pantopt::surrogate {
namespace {

TEST(KrigingLargeStore, FitsADesignedSubsetAndSaysSo) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-17.0, 17.0), speed(200.0, 400.0);
  const auto f = [](double a, double v) {
    return 40.0 + 2.0 * a + 3.0 * std::sin(a / 3.0) * v / 300.0;
  };
  SampleSet data(2);
  for (int i = 0; i < 2300; ++i) {
    const double a = angle(rng), v = speed(rng);
    data.add({a, v}, f(a, v));
  }
  SurrogateOptions options;
  options.starts = 1;
  const Kriging model = KrigingBuilder(options).train_kriging(data);
  const FitSummary s = model.summary();
  EXPECT_EQ(s.samples, 2000u);
  EXPECT_NE(s.model.find("on a designed subset of 2000 of 2300 samples"), std::string::npos)
      << s.model;
  bool warned = false;
  for (const std::string& w : s.warnings)
    warned = warned || w.find("exact-fit limit of 2000") != std::string::npos;
  EXPECT_TRUE(warned);
  double worst = 0.0;
  for (int i = 0; i < 200; ++i) {
    const double a = angle(rng), v = speed(rng);
    worst = std::max(worst, std::abs(model.predict({a, v}).mean - f(a, v)));
  }
  EXPECT_LT(worst, 1e-3);  // the function's range is about 70
}

}  // namespace
}  // namespace pantopt::surrogate
