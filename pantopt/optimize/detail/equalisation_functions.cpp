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
  // An empty window (min above max, as the EN 50367 rule's upper limit can fall below a fixed
  // lower one) is a problem no angle satisfies: run() reports the least-violating angle.
  require(std::isfinite(problem.window.min_N) && std::isfinite(problem.window.max_N),
          "contact window " + number(problem.window.min_N) + ":" + number(problem.window.max_N) +
              " N must be finite");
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
  return state_of(angle_deg, name, p.mean, p.variance,
                  p.mean_gradient.empty() ? nullptr : p.mean_gradient.data(),
                  p.variance_gradient.empty() ? nullptr : p.variance_gradient.data());
}

DirectionState EqualisationFunctions::state_of(double angle_deg, const char* name, double mean,
                                               double variance, const double* mean_gradient,
                                               const double* variance_gradient) const {
  // Built only on failure: this runs for every grid point and every Ipopt evaluation.
  const auto where = [&] {
    return std::string(name) + " surrogate at angle " + number(angle_deg) + " deg";
  };
  if (mean_gradient == nullptr) throw Error(where() + " returned no mean gradient");
  if (!std::isfinite(mean) || !std::isfinite(variance) || !std::isfinite(mean_gradient[0])) {
    throw Error(where() + " returned a non-finite prediction (mean " + number(mean) +
                ", variance " + number(variance) + ")");
  }
  DirectionState state{mean, std::max(0.0, variance), mean_gradient[0], 0.0};
  // The variance's gradient enters only the robust window (robust_k > 0).
  if (robust() && variance > 0.0) {
    if (variance_gradient == nullptr) throw Error(where() + " returned no variance gradient");
    if (!std::isfinite(variance_gradient[0]))
      throw Error(where() + " returned a non-finite variance gradient");
    state.uplift_variance_gradient_N2_per_deg = variance_gradient[0];
  }
  return state;
}

std::vector<AngleState> EqualisationFunctions::at_all(const std::vector<double>& angles_deg) const {
  const std::size_t dim = 1 + problem_.extra_inputs.size();
  std::vector<double> points;
  points.reserve(angles_deg.size() * dim);
  for (double angle : angles_deg) {
    points.push_back(angle);
    points.insert(points.end(), problem_.extra_inputs.begin(), problem_.extra_inputs.end());
  }
  std::vector<AngleState> states(angles_deg.size());
  const std::array<const surrogate::Surrogate*, 2> models{&down_, &up_};
  const std::array<const char*, 2> names{"downstream", "upstream"};
  for (int d : {kDown, kUp}) {
    const surrogate::BatchPrediction b =
        models[d]->predict_batch(points, dim, surrogate::PredictOutputs::with_gradients);
    const bool gradients = b.mean_gradient.size() == angles_deg.size() * dim;
    const bool variance_gradients = b.variance_gradient.size() == angles_deg.size() * dim;
    for (std::size_t i = 0; i < angles_deg.size(); ++i) {
      states[i].angle_deg = angles_deg[i];
      states[i].direction[d] =
          state_of(angles_deg[i], names[d], b.mean[i], b.variance[i],
                   gradients ? &b.mean_gradient[i * dim] : nullptr,
                   variance_gradients ? &b.variance_gradient[i * dim] : nullptr);
    }
  }
  return states;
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
