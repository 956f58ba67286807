#include "pantopt/surrogate/factory.hpp"

#include <gtest/gtest.h>

#include "pantopt/core/error.hpp"
#include "support/sample_data.hpp"

namespace pantopt::surrogate {
namespace {

TEST(SurrogateFactory, NamesRoundTrip) {
  for (ModelKind kind : {ModelKind::kriging, ModelKind::linear, ModelKind::quadratic})
    EXPECT_EQ(parse_model_kind(to_string(kind)), kind);
  for (KernelKind kind : {KernelKind::matern52, KernelKind::gaussian})
    EXPECT_EQ(parse_kernel_kind(to_string(kind)), kind);
  for (TrendKind kind : {TrendKind::constant, TrendKind::linear, TrendKind::quadratic})
    EXPECT_EQ(parse_trend_kind(to_string(kind)), kind);
}

TEST(SurrogateFactory, UnknownNamesListTheAcceptedOnes) {
  try {
    parse_model_kind("cubic");
    FAIL() << "expected pantopt::Error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "unknown surrogate model 'cubic' (expected kriging, linear or quadratic)");
  }
  EXPECT_THROW(parse_kernel_kind("matern32"), Error);
  EXPECT_THROW(parse_trend_kind("cubic"), Error);
}

TEST(SurrogateFactory, BuildsTheRequestedModel) {
  const SampleSet data = test_support::sample_1d(6);
  SurrogateOptions options;
  options.kernel = KernelKind::gaussian;
  options.trend = TrendKind::linear;
  auto kriging = make_surrogate(options);
  kriging->fit(data);
  EXPECT_EQ(kriging->summary().model, "kriging(gaussian, linear trend)");
  options.kind = ModelKind::quadratic;
  auto quadratic = make_surrogate(options);
  quadratic->fit(data);
  EXPECT_EQ(quadratic->summary().model, "quadratic");
  auto copy = quadratic->clone();
  EXPECT_EQ(copy->predict({1.0}).mean, quadratic->predict({1.0}).mean);
}

}  // namespace
}  // namespace pantopt::surrogate
