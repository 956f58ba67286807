// bench_kriging_gbench: Google Benchmark timings of the Kriging's pieces and of one refinement
// step, on synthetic data (no files):
//   BM_LikelihoodGradient/n    concentrated log-likelihood + gradient, d = 3 (internal API)
//   BM_Fit/n                   Kriging fit, d = 3, Matern-5/2, one start
//   BM_PredictBatch/n/outputs  5000 points, d = 3; outputs 0 mean, 1 mean+variance, 2 +gradients
//   BM_IpoptSolve/n            EqualisationSolver::run() on two fitted direction models, n angles
//   BM_RefinementStep/n        fit both directions (the campaigns' default surrogate: kernel and
//                              nugget chosen, 5 starts each), solve, propose the next angle
//   BM_RefinementPart/n/part   its parts: 0 the fits, 1 the Ipopt solve, 2 the proposal
// CPU times of the refinement benchmarks are the process's (every thread).
//
//   build/bench/bench_kriging_gbench --benchmark_filter=Refinement
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "pantopt/doe/batch_proposal.hpp"
#include "pantopt/optimize/equalisation.hpp"
#include "pantopt/surrogate/builder.hpp"
#include "pantopt/surrogate/kriging.hpp"
#include "pantopt/surrogate/kriging/likelihood.hpp"
#include "pantopt/surrogate/surrogate_options.hpp"

namespace {

using namespace pantopt;

// Hartmann-3-like smooth function on [0, 1]^3 at Latin-hypercube-ish random points.
surrogate::SampleSet smooth_3d(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  surrogate::SampleSet data(3);
  for (int i = 0; i < n; ++i) {
    const double a = unit(rng), b = unit(rng), c = unit(rng);
    data.add({a, b, c}, std::exp(-3.0 * (a - 0.3) * (a - 0.3)) * std::sin(4.0 * b) + c * c);
  }
  return data;
}

// The two directions' uplift (N) over the angle (deg), smooth and with a root near 4.8 deg.
surrogate::SampleSet direction_data(int n, bool down) {
  surrogate::SampleSet data(1);
  for (int i = 0; i < n; ++i) {
    const double a = -17.0 + 34.0 * i / (n - 1.0) + (i % 2 ? 0.013 : 0.0);
    data.add({a}, down ? 40.0 + 2.1 * a + 0.02 * a * a : 44.0 + 1.3 * a - 0.01 * a * a);
  }
  return data;
}

surrogate::SurrogateOptions one_start() {
  surrogate::SurrogateOptions o;
  o.starts = 1;
  return o;
}

void BM_LikelihoodGradient(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const surrogate::SampleSet data = smooth_3d(n, 1);
  Eigen::MatrixXd points(n, 3);
  Eigen::VectorXd z(n);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) points(i, k) = data.inputs[3 * i + k];
    z[i] = data.outputs[i];
  }
  z = (z.array() - z.mean()) / std::sqrt((z.array() - z.mean()).square().mean());
  const auto problem = surrogate::kriging::make_problem(points, z, surrogate::KernelKind::matern52,
                                                        0, surrogate::NuggetMode::none, 0.0);
  const Eigen::VectorXd log_params = Eigen::VectorXd::Constant(3, std::log(0.5));
  for (auto _ : state)
    benchmark::DoNotOptimize(
        surrogate::kriging::concentrated_log_likelihood(problem, log_params, true).value);
}
BENCHMARK(BM_LikelihoodGradient)->Arg(100)->Arg(1000)->Arg(2000)->Unit(benchmark::kMillisecond);

void BM_Fit(benchmark::State& state) {
  const surrogate::SampleSet data = smooth_3d(static_cast<int>(state.range(0)), 2);
  for (auto _ : state) {
    const surrogate::Kriging model = surrogate::KrigingBuilder(one_start()).train_kriging(data);
    benchmark::DoNotOptimize(model.summary().log_likelihood);
  }
}
BENCHMARK(BM_Fit)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

void BM_PredictBatch(benchmark::State& state) {
  const surrogate::Kriging model =
      surrogate::KrigingBuilder(one_start())
          .train_kriging(smooth_3d(static_cast<int>(state.range(0)), 3));
  const std::vector<double> points = smooth_3d(5000, 4).inputs;
  const auto outputs = static_cast<surrogate::PredictOutputs>(state.range(1));
  for (auto _ : state) benchmark::DoNotOptimize(model.predict_batch(points, 3, outputs).mean[0]);
}
BENCHMARK(BM_PredictBatch)->ArgsProduct({{100, 1000}, {0, 1, 2}})->Unit(benchmark::kMillisecond);

void BM_IpoptSolve(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const surrogate::KrigingBuilder builder(one_start());
  const surrogate::Kriging down = builder.train_kriging(direction_data(n, true));
  const surrogate::Kriging up = builder.train_kriging(direction_data(n, false));
  const optimize::EqualisationSolver solver(optimize::EqualisationProblem{}, down, up);
  for (auto _ : state) benchmark::DoNotOptimize(solver.run().angle_deg);
}
BENCHMARK(BM_IpoptSolve)->Arg(10)->Arg(100)->Unit(benchmark::kMillisecond);

// A refinement step's data: n angles per direction and their models, fitted as a campaign does
// with the campaigns' default surrogate (user_defaults(): kernel and nugget chosen by likelihood,
// 2 x 2 candidates of 5 starts each).
struct StepData {
  doe::DirectionModels models;
  std::vector<double> evaluated;

  explicit StepData(int n) {
    models.samples = {direction_data(n, true), direction_data(n, false)};
    for (std::size_t i = 0; i < models.samples[0].size(); ++i)
      evaluated.push_back(models.samples[0].inputs[i]);
    fit();
  }
  void fit() {
    models.builder = surrogate::make_builder(surrogate::user_defaults());
    for (std::size_t d = 0; d < 2; ++d) models.models[d] = models.builder->train(models.samples[d]);
  }
};

// One step: fit both directions, solve, propose the next angle.
void BM_RefinementStep(benchmark::State& state) {
  StepData step(static_cast<int>(state.range(0)));
  const doe::ProposalSettings settings;
  for (auto _ : state) {
    step.fit();
    const optimize::EqualisationSolver solver(optimize::EqualisationProblem{},
                                              step.models.model(Direction::downstream),
                                              step.models.model(Direction::upstream));
    const optimize::Optimum best = solver.run();
    benchmark::DoNotOptimize(
        doe::propose_angles(step.models, best.angle_deg, step.evaluated, settings));
  }
}
BENCHMARK(BM_RefinementStep)
    ->Arg(10)
    ->Arg(30)
    ->Arg(100)
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond);

// The step's parts: 0 the two fits, 1 the Ipopt solve, 2 the proposal.
void BM_RefinementPart(benchmark::State& state) {
  StepData step(static_cast<int>(state.range(0)));
  const int part = static_cast<int>(state.range(1));
  const optimize::EqualisationSolver solver(optimize::EqualisationProblem{},
                                            step.models.model(Direction::downstream),
                                            step.models.model(Direction::upstream));
  const optimize::Optimum best = solver.run();
  const doe::ProposalSettings settings;
  for (auto _ : state) {
    if (part == 0) step.fit();
    if (part == 1) benchmark::DoNotOptimize(solver.run().angle_deg);
    if (part == 2)
      benchmark::DoNotOptimize(
          doe::propose_angles(step.models, best.angle_deg, step.evaluated, settings));
  }
}
BENCHMARK(BM_RefinementPart)
    ->ArgsProduct({{10, 30, 100}, {0, 1, 2}})
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
