// The builder contract (builder.hpp): options are checked when a builder is made, not when it
// trains; train() on the same data gives the same model; a trained model is immutable and shared,
// so training another model leaves it as it was; make_builder() picks the builder of the options.
#include "pantopt/surrogate/builder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "pantopt/core/error.hpp"
#include "pantopt/surrogate/kriging.hpp"
#include "pantopt/surrogate/polynomial.hpp"
#include "support/sample_data.hpp"

namespace pantopt::surrogate {
namespace {

// The message of the pantopt::Error that f throws, or "(no error)".
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SurrogateBuilder, NamesRoundTrip) {
  for (ModelKind kind : {ModelKind::kriging, ModelKind::linear, ModelKind::quadratic})
    EXPECT_EQ(parse_model_kind(to_string(kind)), kind);
  for (KernelKind kind : {KernelKind::matern52, KernelKind::gaussian})
    EXPECT_EQ(parse_kernel_kind(to_string(kind)), kind);
  for (TrendKind kind : {TrendKind::constant, TrendKind::linear, TrendKind::quadratic})
    EXPECT_EQ(parse_trend_kind(to_string(kind)), kind);
}

TEST(SurrogateBuilder, UnknownNamesListTheAcceptedOnes) {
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

TEST(SurrogateBuilder, MakeBuilderBuildsTheRequestedModel) {
  const SampleSet data = test_support::sample_1d(6);
  SurrogateOptions options;
  options.kernel = KernelKind::gaussian;
  options.trend = TrendKind::linear;
  const auto kriging = make_builder(options);
  EXPECT_NE(dynamic_cast<const KrigingBuilder*>(kriging.get()), nullptr);
  EXPECT_EQ(kriging->train(data)->summary().model, "kriging(gaussian, linear trend)");
  options.kind = ModelKind::quadratic;
  const auto quadratic = make_builder(options);
  const auto* polynomial = dynamic_cast<const PolynomialBuilder*>(quadratic.get());
  ASSERT_NE(polynomial, nullptr);
  EXPECT_EQ(polynomial->degree(), 2);
  EXPECT_EQ(quadratic->train(data)->summary().model, "quadratic");
  options.kind = ModelKind::linear;
  EXPECT_EQ(make_builder(options)->train(data)->summary().model, "linear");
}

// Kernel "auto" and nugget "auto" are a selection over single-mode builders, in the order of
// kernel_kinds() (outer) and nugget none, estimated (inner).
TEST(SurrogateBuilder, AutomaticChoicesAreASelectionOfCandidatesInOrder) {
  SurrogateOptions options = user_defaults();
  options.trend = TrendKind::linear;
  options.starts = 3;
  const auto builder = make_builder(options);
  const auto* selection = dynamic_cast<const KrigingSelection*>(builder.get());
  ASSERT_NE(selection, nullptr);
  const std::vector<KrigingBuilder>& candidates = selection->candidates();
  ASSERT_EQ(candidates.size(), 4u);
  const KernelKind kernels[] = {KernelKind::matern52, KernelKind::matern52, KernelKind::gaussian,
                                KernelKind::gaussian};
  const NuggetMode nuggets[] = {NuggetMode::none, NuggetMode::estimated, NuggetMode::none,
                                NuggetMode::estimated};
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    SCOPED_TRACE(i);
    const SurrogateOptions& c = candidates[i].options();
    EXPECT_EQ(c.kernel, kernels[i]);
    EXPECT_EQ(c.nugget, nuggets[i]);
    EXPECT_FALSE(c.choose_kernel);
    EXPECT_EQ(c.trend, TrendKind::linear);  // the rest as asked
    EXPECT_EQ(c.starts, 3);
  }
  options.choose_kernel = false;  // nugget auto only: two candidates of the one kernel
  options.kernel = KernelKind::gaussian;
  EXPECT_EQ(KrigingSelection(options).candidates().size(), 2u);
  options.nugget = NuggetMode::fixed;  // no choice left: a plain KrigingBuilder
  options.nugget_value = 1e-6;
  EXPECT_NE(dynamic_cast<const KrigingBuilder*>(make_builder(options).get()), nullptr);
  options.nugget = NuggetMode::none;
  options.choose_kernel = true;  // kernel auto only: one candidate per kernel
  EXPECT_EQ(KrigingSelection(options).candidates().size(), kernel_kinds().size());
}

// Invalid options throw when the builder is made; a valid builder throws only at train(), for
// data it cannot fit.
TEST(SurrogateBuilder, InvalidOptionsThrowAtConstructionNotAtTrain) {
  SurrogateOptions bad_nugget;
  bad_nugget.nugget = NuggetMode::fixed;
  bad_nugget.nugget_value = -1.0;
  EXPECT_EQ(error_of([&] { make_builder(bad_nugget); }),
            "the fixed nugget must be a finite number >= 0, got -1");
  EXPECT_EQ(error_of([&] { KrigingBuilder{bad_nugget}; }),
            "kriging: the fixed nugget must be a finite number >= 0, got -1");
  bad_nugget.nugget_value = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(KrigingSelection{bad_nugget}, Error);
  EXPECT_THROW(make_builder(bad_nugget), Error);
  // A KrigingBuilder fits one kernel and one nugget mode: a choice is a KrigingSelection.
  const std::string choice = error_of([] { KrigingBuilder{user_defaults()}; });
  EXPECT_NE(choice.find("KrigingSelection"), std::string::npos) << choice;
  SurrogateOptions automatic;
  automatic.nugget = NuggetMode::automatic;
  EXPECT_THROW(KrigingBuilder{automatic}, Error);
  EXPECT_THROW(KrigingSelection(std::vector<KrigingBuilder>{}), Error);
  for (int degree : {0, 3, -1})
    EXPECT_EQ(error_of([&] { PolynomialBuilder{degree}; }),
              "polynomial surrogate degree must be 1 or 2, got " + std::to_string(degree));

  // Valid builders are made without data; unusable data throw at train().
  SurrogateOptions quadratic_trend;
  quadratic_trend.trend = TrendKind::quadratic;
  const KrigingBuilder kriging(quadratic_trend);
  const PolynomialBuilder line(1);
  SampleSet two(1);
  two.add({0.0}, 1.0);
  two.add({0.0}, 2.0);
  EXPECT_EQ(error_of([&] { kriging.train(two); }),
            "kriging with a quadratic trend in 1 inputs needs at least 4 points, got 2");
  EXPECT_EQ(error_of([&] { line.train(two); }),
            "linear fit needs at least 2 distinct points, got 1");
  EXPECT_EQ(error_of([&] { kriging.train(test_support::sample_1d(6)); }), "(no error)");
}

void expect_same_model(const Surrogate& a, const Surrogate& b, std::size_t dim,
                       const std::vector<double>& points) {
  const BatchPrediction pa = a.predict_batch(points, dim, PredictOutputs::with_gradients);
  const BatchPrediction pb = b.predict_batch(points, dim, PredictOutputs::with_gradients);
  EXPECT_EQ(pa.mean, pb.mean);
  EXPECT_EQ(pa.variance, pb.variance);
  EXPECT_EQ(pa.mean_gradient, pb.mean_gradient);
  EXPECT_EQ(pa.variance_gradient, pb.variance_gradient);
  const FitSummary sa = a.summary(), sb = b.summary();
  EXPECT_EQ(sa.model, sb.model);
  EXPECT_EQ(sa.hyperparameters, sb.hyperparameters);
  EXPECT_EQ(sa.warnings, sb.warnings);
  EXPECT_EQ(a.noise_variance(), b.noise_variance());
}

std::vector<SurrogateOptions> every_kind() {
  std::vector<SurrogateOptions> result(6);
  result[1] = user_defaults();               // a selection
  result[2].nugget = NuggetMode::estimated;  // a nugget estimated
  result[3].nugget = NuggetMode::fixed;
  result[3].nugget_value = 1e-4;
  result[4].kind = ModelKind::linear;
  result[5].kind = ModelKind::quadratic;
  return result;
}

// A noisy 2-D sample: every model has something to estimate.
SampleSet noisy_2d() {
  SampleSet data = test_support::sample_2d(18, test_support::wavy_2d);
  for (std::size_t i = 0; i < data.size(); ++i) data.outputs[i] += 0.4 * std::sin(5.1 * i * i);
  return data;
}

TEST(SurrogateBuilder, TrainingTheSameDataTwiceGivesTheSameModel) {
  const SampleSet data = noisy_2d();
  const std::vector<double> points{-16.0, 210.0, -3.3, 305.0, 0.0, 300.0, 8.8, 251.0, 16.9, 399.0};
  for (const SurrogateOptions& options : every_kind()) {
    const auto builder = make_builder(options);
    const auto first = builder->train(data);
    const auto second = builder->train(data);
    SCOPED_TRACE(first->summary().model);
    EXPECT_NE(first.get(), second.get());
    expect_same_model(*first, *second, 2, points);
  }
}

// Models are shared, not copied: training another model from the same builder (the same data
// changed, or other data) leaves a model already trained, and every holder of it, as it was.
TEST(SurrogateBuilder, ASharedModelIsUnaffectedByTrainingAnother) {
  const SampleSet data = noisy_2d();
  SampleSet other = data;
  for (double& y : other.outputs) y = 3.0 * y + 7.0;
  other.add({1.0, 333.0}, 12.0);
  const std::vector<double> points{-12.0, 220.0, 2.5, 350.0, 14.0, 280.0};
  for (const SurrogateOptions& options : every_kind()) {
    const auto builder = make_builder(options);
    const std::shared_ptr<const Surrogate> model = builder->train(data);
    const std::shared_ptr<const Surrogate> holder = model;  // a second holder of the same model
    SCOPED_TRACE(model->summary().model);
    const BatchPrediction before = model->predict_batch(points, 2, PredictOutputs::mean_variance);
    const FitSummary summary_before = model->summary();
    const auto another = builder->train(other);
    const BatchPrediction after = holder->predict_batch(points, 2, PredictOutputs::mean_variance);
    EXPECT_EQ(after.mean, before.mean);
    EXPECT_EQ(after.variance, before.variance);
    EXPECT_EQ(holder->summary().samples, summary_before.samples);
    EXPECT_EQ(holder->summary().hyperparameters, summary_before.hyperparameters);
    // The other model is a different one (so the comparison above could fail).
    EXPECT_NE(another->predict_batch(points, 2, PredictOutputs::mean).mean, before.mean);
    EXPECT_EQ(another->summary().samples, data.size() + 1);
  }
}

// A Kriging value copy is independent of conditioning the original on more samples.
TEST(SurrogateBuilder, AKrigingCopyIsUnaffectedByConditioningTheOriginal) {
  const Kriging model = KrigingBuilder().train_kriging(test_support::sample_1d(6));
  const Kriging copy = model;
  const double before = copy.predict({4.0}).mean;
  SampleSet extra(1);
  extra.add({4.0}, before + 5.0);
  const Kriging conditioned = model.conditioned_on(extra);
  EXPECT_NEAR(conditioned.predict({4.0}).mean, before + 5.0, 1e-6);
  EXPECT_EQ(copy.predict({4.0}).mean, before);
  EXPECT_EQ(model.predict({4.0}).mean, before);
  EXPECT_EQ(model.summary().samples, 6u);
}

}  // namespace
}  // namespace pantopt::surrogate
