#include "pantopt/optimize/detail/equalisation_functions.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "pantopt/core/error.hpp"

namespace pantopt::optimize::detail {

namespace {

void require(bool condition, const std::string& message) {
  if (!condition) throw Error("equalisation problem: " + message);
}

std::string number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace

EqualisationFunctions::EqualisationFunctions(const EqualisationProblem& problem,
                                             const surrogate::Surrogate& down,
                                             const surrogate::Surrogate& up)
    : problem_(problem), down_(down), up_(up) {
  require(std::isfinite(problem.angle_min_deg) && std::isfinite(problem.angle_max_deg),
          "angle bounds must be finite (got " + number(problem.angle_min_deg) + " .. " +
              number(problem.angle_max_deg) + " deg)");
  require(problem.angle_min_deg < problem.angle_max_deg,
          "angle_min_deg " + number(problem.angle_min_deg) + " must be below angle_max_deg " +
              number(problem.angle_max_deg));
  require(std::isfinite(problem.static_uplift_N),
          "static_uplift_N must be finite (got " + number(problem.static_uplift_N) + ")");
  require(std::isfinite(problem.window.min_N) && std::isfinite(problem.window.max_N) &&
              problem.window.min_N <= problem.window.max_N,
          "contact window " + number(problem.window.min_N) + ":" + number(problem.window.max_N) +
              " N must be finite with min <= max");
  require(std::isfinite(problem.robust_k) && problem.robust_k >= 0.0,
          "robust_k (the number of sd held inside the window) must be finite and >= 0 (got " +
              number(problem.robust_k) + ")");
  require(problem.starts >= 1, "starts must be at least 1 (got " + number(problem.starts) + ")");
  for (double extra : problem.extra_inputs) {
    require(std::isfinite(extra), "extra input " + number(extra) + " is not finite");
  }
}

DirectionState EqualisationFunctions::predict(const surrogate::Surrogate& model, double angle_deg,
                                              const char* name) const {
  std::vector<double> input;
  input.reserve(1 + problem_.extra_inputs.size());
  input.push_back(angle_deg);
  input.insert(input.end(), problem_.extra_inputs.begin(), problem_.extra_inputs.end());
  const surrogate::Prediction p = model.predict(input);
  // Built only on failure: this runs for every grid point and every Ipopt evaluation.
  const auto where = [&] {
    return std::string(name) + " surrogate at angle " + number(angle_deg) + " deg";
  };
  if (p.mean_gradient.empty()) throw Error(where() + " returned no mean gradient");
  if (!std::isfinite(p.mean) || !std::isfinite(p.variance) || !std::isfinite(p.mean_gradient[0])) {
    throw Error(where() + " returned a non-finite prediction (mean " + number(p.mean) +
                ", variance " + number(p.variance) + ")");
  }
  DirectionState state{p.mean, std::max(0.0, p.variance), p.mean_gradient[0], 0.0};
  // The variance's gradient enters only the robust window (robust_k > 0).
  if (robust() && p.variance > 0.0) {
    if (p.variance_gradient.empty()) throw Error(where() + " returned no variance gradient");
    if (!std::isfinite(p.variance_gradient[0]))
      throw Error(where() + " returned a non-finite variance gradient");
    state.uplift_variance_gradient_N2_per_deg = p.variance_gradient[0];
  }
  return state;
}

AngleState EqualisationFunctions::at(double angle_deg) const {
  AngleState state;
  state.angle_deg = angle_deg;
  state.direction[kDown] = predict(down_, angle_deg, "downstream");
  state.direction[kUp] = predict(up_, angle_deg, "upstream");
  return state;
}

double EqualisationFunctions::contact_N(const AngleState& state, int direction) const {
  return problem_.static_uplift_N + state.direction[direction].uplift_N;
}

double EqualisationFunctions::lower_contact_N(const AngleState& state, int direction) const {
  const double contact = contact_N(state, direction);
  if (!robust()) return contact;
  return contact - problem_.robust_k * state.direction[direction].uplift_sd_N();
}

double EqualisationFunctions::upper_contact_N(const AngleState& state, int direction) const {
  const double contact = contact_N(state, direction);
  if (!robust()) return contact;
  return contact + problem_.robust_k * state.direction[direction].uplift_sd_N();
}

double EqualisationFunctions::lower_contact_gradient_N_per_deg(const AngleState& state,
                                                               int direction) const {
  const DirectionState& d = state.direction[direction];
  if (!robust()) return d.uplift_gradient_N_per_deg;
  return d.uplift_gradient_N_per_deg - problem_.robust_k * d.uplift_sd_gradient_N_per_deg();
}

double EqualisationFunctions::upper_contact_gradient_N_per_deg(const AngleState& state,
                                                               int direction) const {
  const DirectionState& d = state.direction[direction];
  if (!robust()) return d.uplift_gradient_N_per_deg;
  return d.uplift_gradient_N_per_deg + problem_.robust_k * d.uplift_sd_gradient_N_per_deg();
}

double EqualisationFunctions::direction_violation_N(const AngleState& state, int direction) const {
  return std::max({0.0, problem_.window.min_N - lower_contact_N(state, direction),
                   upper_contact_N(state, direction) - problem_.window.max_N});
}

double EqualisationFunctions::violation_N(const AngleState& state) const {
  return std::max(direction_violation_N(state, kDown), direction_violation_N(state, kUp));
}

}  // namespace pantopt::optimize::detail
