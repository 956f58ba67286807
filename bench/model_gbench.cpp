// bench_model_gbench: Google Benchmark timing of the built-in pantograph model (the `model`
// evaluator, data/models/reduced-350.toml): one evaluate() per iteration, reported as
// evaluations per second (items_per_second). ModelEvaluator's header promises tens of
// microseconds per point; the unit test ModelEvaluator.IsDeterministic checks only the values.
//   BM_ModelEvaluate/baffle     a point with a baffle angle (5.8 deg, downstream, 300 km/h)
//   BM_ModelEvaluate/no_baffle  a point without a baffle
//
//   build/bench/bench_model_gbench
#include <benchmark/benchmark.h>

#include <optional>
#include <string>

#include "pantopt/pantograph/aero_model_file.hpp"
#include "pantopt/pantograph/model_evaluator.hpp"

namespace {

using namespace pantopt;

void BM_ModelEvaluate(benchmark::State& state, std::optional<double> angle_deg) {
  const std::string path = std::string(PANTOPT_DATA_DIR) + "/models/reduced-350.toml";
  const pantograph::ModelEvaluator model(pantograph::load_aero_model_parameters(path), path);
  const DesignPoint point{angle_deg, Direction::downstream, 300.0};
  for (auto _ : state) benchmark::DoNotOptimize(model.evaluate(point, {}).uplift_N);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK_CAPTURE(BM_ModelEvaluate, baffle, std::optional<double>(5.8))
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ModelEvaluate, no_baffle, std::optional<double>())
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
