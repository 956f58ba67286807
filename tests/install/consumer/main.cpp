// Uses an installed pantopt through find_package(pantopt) and pantopt::doe: a design from doe, one
// Kriging model per running direction fitted on it (surrogate), their equal-uplift angle (optimize,
// Ipopt). Exits 0 when the predictions and the angle are right, 1 otherwise.
//
//   consumer               the check above, then prints "consumer: ok (pantopt VERSION)"
//   consumer --data-dir    prints the data folder pantopt finds from where consumer runs
#include <cmath>
#include <cstring>
#include <iostream>
#include <memory>

#include "pantopt/core/version.hpp"
#include "pantopt/doe/design.hpp"
#include "pantopt/optimize/equalisation.hpp"
#include "pantopt/pantograph/data_paths.hpp"
#include "pantopt/surrogate/builder.hpp"

namespace {

double down_N(double angle_deg) { return 30.0 + 2.0 * angle_deg; }
double up_N(double angle_deg) { return 40.0 + angle_deg; }  // equal to down_N at 10 deg

bool near(const char* what, double value, double expected, double tolerance) {
  const bool ok = std::fabs(value - expected) <= tolerance;
  if (!ok) std::cerr << "consumer: " << what << " = " << value << ", expected " << expected << "\n";
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace pantopt;
  if (argc == 2 && std::strcmp(argv[1], "--data-dir") == 0) {
    std::cout << pantograph::pantopt_data_dir() << "\n";
    return 0;
  }
  surrogate::SampleSet down(1), up(1);
  for (const auto& row : doe::grid_design(doe::InputBox{{-17.0}, {17.0}}, 7)) {
    down.add(row, down_N(row[0]));
    up.add(row, up_N(row[0]));
  }
  const surrogate::SurrogateOptions options;  // Kriging, Matern-5/2, constant trend
  const std::unique_ptr<surrogate::SurrogateBuilder> builder = surrogate::make_builder(options);
  const std::shared_ptr<const surrogate::Surrogate> model_down = builder->train(down);
  const std::shared_ptr<const surrogate::Surrogate> model_up = builder->train(up);

  bool ok = near("down at a sample (0 deg)", model_down->predict({0.0}).mean, down_N(0.0), 1e-6);
  ok =
      near("down between samples (4 deg)", model_down->predict({4.0}).mean, down_N(4.0), 0.5) && ok;
  ok = near("up between samples (-9 deg)", model_up->predict({-9.0}).mean, up_N(-9.0), 0.5) && ok;

  const optimize::Optimum best =
      optimize::EqualisationSolver(optimize::EqualisationProblem{}, *model_down, *model_up).run();
  ok = near("equal-uplift angle", best.angle_deg, 10.0, 0.2) && ok;
  if (!best.feasible) {
    std::cerr << "consumer: the optimum is not feasible: " << best.status << "\n";
    ok = false;
  }
  if (!ok) return 1;
  std::cout << "consumer: ok (pantopt " << kVersion << ", angle " << best.angle_deg << " deg)\n";
  return 0;
}
