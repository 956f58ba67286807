#include "pantopt/pantograph/calibration.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "pantopt/core/error.hpp"

namespace pantopt::pantograph {
namespace {

using Packed = std::array<double, AeroModelParameters::kCount>;

// Physical bounds and the generic start of the packed values (pack() order).
constexpr Packed kLower = {4.5,  -0.05, 1e-4, -0.05, 1e-4, -0.05, 1e-4,
                           1e-4, -20.0, 1e-5, -20.0, 1e-5, 0.5,   0.5};
constexpr Packed kUpper = {6.0, 0.05, 0.5, 0.05, 0.5, 0.05, 0.5,
                           0.5, 20.0, 1.0, 20.0, 1.0, 90.0, 90.0};
constexpr Packed kStart = {5.3,  0.0, 0.05, 0.0, 0.05, 0.0,  0.05,
                           0.05, 0.0, 0.01, 0.0, 0.01, 20.0, 20.0};

struct AllResiduals {
  bool operator()(double const* const* p, double* residuals) const {
    Packed packed;
    std::copy(p[0], p[0] + AeroModelParameters::kCount, packed.begin());
    for (std::size_t i = 0; i < targets->size(); ++i) {
      const CalibrationTarget& t = (*targets)[i];
      residuals[i] =
          t.weight * (value(t, model->evaluate(t.point, packed)) - t.value) / t.tolerance;
    }
    return true;
  }
  static double value(const CalibrationTarget& t, const AeroModelOutput& out) {
    if (t.quantity == "uplift_N") return out.uplift_N;
    if (t.quantity == "baffle_lift_N") return out.baffle_lift_N;
    if (t.quantity == "drag_N") return out.drag_N;
    if (t.quantity == "strip_lift_N") return out.strip_lift_N;
    if (t.quantity == "panhead_lift_N") return out.panhead_lift_N;
    if (t.quantity == "strip_drag_N") return out.strip_drag_N;
    if (t.quantity == "panhead_drag_N") return out.panhead_drag_N;
    throw Error("unknown calibration quantity '" + t.quantity + "'");
  }
  const AeroModel* model;
  const std::vector<CalibrationTarget>* targets;
};

// Packed indices the targets cannot identify.
std::vector<int> held_indices(const std::vector<CalibrationTarget>& targets) {
  auto has = [&](auto predicate) { return std::any_of(targets.begin(), targets.end(), predicate); };
  auto quantity = [&](const char* name) {
    return has([&](const CalibrationTarget& t) { return t.quantity == name; });
  };
  auto baffle_in = [&](Direction d) {
    return has(
        [&](const CalibrationTarget& t) { return t.point.direction == d && t.point.angle_deg; });
  };
  std::vector<int> held;
  if (!quantity("strip_lift_N")) held.push_back(1);
  if (!quantity("drag_N") && !quantity("strip_drag_N") && !quantity("panhead_drag_N")) {
    for (int i : {2, 4, 6, 7}) held.push_back(i);
  }
  if (!baffle_in(Direction::downstream)) held.insert(held.end(), {8, 9});
  if (!baffle_in(Direction::upstream)) held.insert(held.end(), {10, 11});
  if (!baffle_in(Direction::downstream) && !baffle_in(Direction::upstream)) {
    held.insert(held.end(), {12, 13});
  }
  std::sort(held.begin(), held.end());
  return held;
}

}  // namespace

bool CalibrationResidual::pass() const { return std::abs(residual()) <= target.tolerance; }

bool CalibrationResult::all_pass() const {
  return std::all_of(residuals.begin(), residuals.end(),
                     [](const CalibrationResidual& r) { return r.pass(); });
}

double model_value(const AeroModel& model, const CalibrationTarget& target) {
  return AllResiduals::value(target, model.evaluate(target.point));
}

std::vector<CalibrationResidual> model_residuals(const AeroModel& model,
                                                 const std::vector<CalibrationTarget>& targets) {
  std::vector<CalibrationResidual> residuals;
  for (const CalibrationTarget& t : targets) residuals.push_back({t, model_value(model, t)});
  return residuals;
}

CalibrationResult calibrate_aero_model(const std::vector<CalibrationTarget>& targets,
                                       const AeroModelParameters& template_parameters,
                                       const std::string& geometry_dir) {
  if (targets.empty()) throw Error("calibrating the model needs at least one target, got none");
  for (const CalibrationTarget& t : targets) calibration_tolerance(t.quantity, t.value);
  const AeroModel model(template_parameters, geometry_dir);
  const std::vector<int> held = held_indices(targets);
  const Packed from_template = template_parameters.pack();
  Packed p = kStart;
  for (int i : held) p[i] = from_template[i];

  ceres::Problem problem;
  auto* cost = new ceres::DynamicNumericDiffCostFunction<AllResiduals, ceres::CENTRAL>(
      new AllResiduals{&model, &targets});
  cost->AddParameterBlock(AeroModelParameters::kCount);
  cost->SetNumResiduals(static_cast<int>(targets.size()));
  problem.AddResidualBlock(cost, nullptr, p.data());
  for (int i = 0; i < AeroModelParameters::kCount; ++i) {
    problem.SetParameterLowerBound(p.data(), i, std::min(kLower[i], p[i]));
    problem.SetParameterUpperBound(p.data(), i, std::max(kUpper[i], p[i]));
  }
  if (!held.empty()) {
    problem.SetManifold(p.data(), new ceres::SubsetManifold(AeroModelParameters::kCount, held));
  }

  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = 500;
  options.function_tolerance = 1e-14;
  options.gradient_tolerance = 1e-14;
  options.parameter_tolerance = 1e-12;
  options.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);

  CalibrationResult result;
  result.parameters = template_parameters.with_packed(p);
  result.converged = summary.IsSolutionUsable() && summary.termination_type == ceres::CONVERGENCE;
  result.iterations = static_cast<int>(summary.iterations.size());
  result.solver_report = summary.BriefReport();
  for (int i : held) result.held.emplace_back(AeroModelParameters::packed_name(i));
  result.residuals = model_residuals(AeroModel(result.parameters, geometry_dir), targets);
  return result;
}

std::string format_residual_table(const std::vector<CalibrationResidual>& residuals) {
  std::ostringstream out;
  char line[240];
  std::snprintf(line, sizeof line, "%-10s %6s %6s %-15s %-8s %10s %10s %9s %8s %s\n", "direction",
                "angle", "km/h", "quantity", "source", "published", "model", "residual", "bound",
                "check");
  out << line;
  int passed = 0;
  for (const CalibrationResidual& r : residuals) {
    char angle[32] = "none";
    if (r.target.point.angle_deg)
      std::snprintf(angle, sizeof angle, "%.2f", *r.target.point.angle_deg);
    std::snprintf(line, sizeof line, "%-10s %6s %6.1f %-15s %-8s %10.2f %10.2f %+9.3f %8.2f %s\n",
                  to_string(r.target.point.direction).c_str(), angle, r.target.point.speed_kmh,
                  r.target.quantity.c_str(), r.target.source.c_str(), r.target.value, r.model,
                  r.residual(), r.target.tolerance, r.pass() ? "PASS" : "FAIL");
    out << line;
    passed += r.pass() ? 1 : 0;
  }
  std::snprintf(line, sizeof line, "%d of %zu within their bounds\n", passed, residuals.size());
  out << line;
  return out.str();
}

}  // namespace pantopt::pantograph
