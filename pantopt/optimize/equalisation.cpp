#include "pantopt/optimize/equalisation.hpp"

#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "pantopt/core/error.hpp"
#include "pantopt/core/number_text.hpp"
#include "pantopt/optimize/detail/equalisation_functions.hpp"
#include "pantopt/optimize/detail/grid_starts.hpp"
#include "pantopt/optimize/detail/ipopt_solve.hpp"
#include "pantopt/optimize/detail/limit_report.hpp"

namespace pantopt::optimize {

namespace {

using detail::AngleState;
using detail::EqualisationFunctions;
using detail::kDown;
using detail::kFeasibilityToleranceN;
using detail::kUp;
using detail::SolveOutcome;

// Grid over the angle bounds: Ipopt's starts (next to each root and local minimum it brackets), a
// safeguard against starts that all miss the feasible set or the global minimum, the start of the
// least-violation solve, and the objective's scale.
constexpr int kGridPoints = 1001;
// A converged start this close to a root of m_down - m_up (|m_down - m_up| <= this times the
// grid's rms slope) ends the starts.
constexpr double kRootToleranceDeg = 1e-4;
// Below this |d(m_down - m_up)/dx| the root's standard deviation is reported as infinite.
constexpr double kFlatSlopeNPerDeg = 1e-9;

struct GridScan {
  std::optional<AngleState> best_feasible;  // smallest (m_down - m_up)^2 inside the window
  AngleState least_violating;
  double least_violation_N = std::numeric_limits<double>::infinity();
  double rms_slope_N_per_deg = 0.0;  // of m_down - m_up
  // Ipopt's starts, best first: grid angles next to a root of m_down - m_up or at a local minimum
  // of its square, inside the window before outside, then by (m_down - m_up)^2.
  std::vector<double> starts_deg;
};

GridScan scan(const EqualisationFunctions& f) {
  const EqualisationProblem& p = f.problem();
  GridScan grid;
  double slope_sum_sq = 0.0;
  std::vector<double> angles(kGridPoints);
  for (int i = 0; i < kGridPoints; ++i)
    angles[static_cast<std::size_t>(i)] =
        p.angle_min_deg + (p.angle_max_deg - p.angle_min_deg) * i / (kGridPoints - 1.0);
  const std::vector<AngleState> states = f.at_all(angles);
  for (const AngleState& s : states) {
    slope_sum_sq += s.mismatch_gradient_N_per_deg() * s.mismatch_gradient_N_per_deg();
    const double violation = f.violation_N(s);
    if (violation < grid.least_violation_N) {
      grid.least_violation_N = violation;
      grid.least_violating = s;
    }
    if (violation <= kFeasibilityToleranceN &&
        (!grid.best_feasible || s.objective_N2() < grid.best_feasible->objective_N2())) {
      grid.best_feasible = s;
    }
  }
  grid.rms_slope_N_per_deg = std::sqrt(slope_sum_sq / kGridPoints);
  grid.starts_deg = detail::grid_starts(f, states, p.starts);
  return grid;
}

struct Candidate {
  SolveOutcome outcome;
  AngleState state;
  double violation_N = 0.0;
  bool feasible() const { return violation_N <= kFeasibilityToleranceN; }
};

Candidate candidate(const EqualisationFunctions& f, SolveOutcome outcome) {
  Candidate c{std::move(outcome), {}, 0.0};
  c.state = f.at(c.outcome.angle_deg);
  c.violation_N = f.violation_N(c.state);
  return c;
}

// Feasible candidates only: converged before not converged, then the smallest objective.
const Candidate* best_feasible(const std::vector<Candidate>& candidates) {
  const Candidate* best = nullptr;
  for (const Candidate& c : candidates) {
    if (!c.feasible()) continue;
    const bool better = best == nullptr || (c.outcome.converged && !best->outcome.converged) ||
                        (c.outcome.converged == best->outcome.converged &&
                         c.state.objective_N2() < best->state.objective_N2());
    if (better) best = &c;
  }
  return best;
}

std::string distinct_statuses(const std::vector<Candidate>& candidates) {
  std::set<std::string> seen;
  std::string text;
  for (const Candidate& c : candidates) {
    if (!seen.insert(c.outcome.status).second) continue;
    text += (text.empty() ? "" : "/") + c.outcome.status;
  }
  return text;
}

Optimum report(const EqualisationFunctions& f, const AngleState& s, SolveStatus code,
               std::string status) {
  const EqualisationProblem& p = f.problem();
  Optimum o;
  o.angle_deg = s.angle_deg;
  DirectionResult* results[2] = {&o.down, &o.up};
  for (int d : {kDown, kUp}) {
    results[d]->uplift_N = s.direction[d].uplift_N;
    results[d]->uplift_sd_N = std::sqrt(s.direction[d].uplift_variance_N2);
    results[d]->contact_N = f.contact_N(s, d);
  }
  o.window = p.window;
  o.violation_N = f.violation_N(s);
  o.feasible = o.violation_N <= kFeasibilityToleranceN;
  o.mismatch_N = s.mismatch_N();
  o.mismatch_sd_N =
      std::sqrt(s.direction[kDown].uplift_variance_N2 + s.direction[kUp].uplift_variance_N2);
  const double slope = std::abs(s.mismatch_gradient_N_per_deg());
  if (slope < kFlatSlopeNPerDeg) {
    o.root_sd_deg = std::numeric_limits<double>::infinity();
    status += "; d(m_down - m_up)/dx ~ 0 at the angle, root_sd_deg infinite";
  } else {
    o.root_sd_deg = o.mismatch_sd_N / slope;
  }
  o.status = std::move(status);
  o.solve_status = code;
  o.active_constraints = detail::active_constraints(f, s);
  o.broken_limits = detail::broken_limits(f, s);
  return o;
}

}  // namespace

std::string to_string(WindowSide side) { return side == WindowSide::min ? "min" : "max"; }

EqualisationSolver::EqualisationSolver(EqualisationProblem problem,
                                       const surrogate::Surrogate& down,
                                       const surrogate::Surrogate& up)
    : problem_(std::move(problem)), down_(down), up_(up) {
  EqualisationFunctions validate(problem_, down_, up_);
}

Optimum EqualisationSolver::run() const {
  const EqualisationFunctions f(problem_, down_, up_);
  const GridScan grid = scan(f);
  detail::IpoptSettings settings;
  settings.print = problem_.print_ipopt;
  // With f / slope^2 the scaled objective's gradient is about twice the distance to the root in
  // deg (where |D'| is about the rms slope), so Ipopt's tolerance reads as an angle accuracy.
  if (grid.rms_slope_N_per_deg > kFlatSlopeNPerDeg) {
    settings.objective_scale = 1.0 / (grid.rms_slope_N_per_deg * grid.rms_slope_N_per_deg);
  }

  detail::IpoptSession ipopt(f, settings);
  std::vector<Candidate> candidates;
  // An empty window has no inside for the equalisation solves to start from or reach (and its
  // bounds, min above max, are no Ipopt problem): the least-violation solve answers it alone.
  const bool empty_window = problem_.window.min_N > problem_.window.max_N;
  // (m_down - m_up)^2 >= 0: once a start converges inside the window to a root (to
  // kRootToleranceDeg), no other start can do better than that.
  const double root_mismatch_N = kRootToleranceDeg * grid.rms_slope_N_per_deg;
  for (double start : empty_window ? std::vector<double>{} : grid.starts_deg) {
    candidates.push_back(candidate(f, ipopt.solve_equalisation(start)));
    const Candidate& c = candidates.back();
    if (c.outcome.converged && c.feasible() && std::abs(c.state.mismatch_N()) <= root_mismatch_N)
      break;
  }
  // Safeguard: the grid saw a feasible angle better than every start reached; start from it.
  const Candidate* best = best_feasible(candidates);
  if (!empty_window && grid.best_feasible &&
      (best == nullptr || grid.best_feasible->objective_N2() < best->state.objective_N2())) {
    candidates.push_back(candidate(f, ipopt.solve_equalisation(grid.best_feasible->angle_deg)));
    best = best_feasible(candidates);
  }

  if (best != nullptr && best->outcome.converged)
    return report(f, best->state, SolveStatus::solved, best->outcome.status);
  const std::string statuses = distinct_statuses(candidates);
  if (!empty_window && grid.best_feasible &&
      (best == nullptr || grid.best_feasible->objective_N2() < best->state.objective_N2())) {
    return report(f, *grid.best_feasible, SolveStatus::no_start_converged,
                  "no start converged to a feasible point (" + statuses +
                      "); best feasible grid angle reported");
  }
  if (best != nullptr) {
    return report(f, best->state, SolveStatus::no_start_converged,
                  "no start converged to a feasible point (" + statuses +
                      "); best feasible Ipopt point reported");
  }

  // No angle keeps both directions inside the window: report the least-violating angle.
  const Candidate fallback =
      candidate(f, ipopt.solve_least_violation(grid.least_violating.angle_deg));
  const bool use_solve = fallback.violation_N <= grid.least_violation_N;
  const AngleState& least = use_solve ? fallback.state : grid.least_violating;
  // A window narrower than the grid step that every start missed: say so rather than "infeasible".
  const bool reached = f.violation_N(least) <= kFeasibilityToleranceN;
  const std::string least_status =
      "least violation: " + fallback.outcome.status + (use_solve ? "" : ", grid angle reported");
  // An empty window within the feasibility tolerance is reached like any narrow window.
  if (empty_window && !reached)
    return report(f, least, SolveStatus::infeasible,
                  "infeasible: the contact window is empty (its min " +
                      format_compact(problem_.window.min_N) + " N is above its max " +
                      format_compact(problem_.window.max_N) +
                      " N), so no contact force lies in it (" + least_status + ")");
  const std::string verdict = reached
                                  ? "only the least-violation solve reached the window"
                                  : "infeasible: no angle keeps both contact forces in the window";
  return report(f, least,
                reached ? SolveStatus::least_violation_reached_window : SolveStatus::infeasible,
                verdict + " (equalisation: " + (statuses.empty() ? "not run" : statuses) + "; " +
                    least_status + ")");
}

Optimum EqualisationSolver::at(double angle_deg) const {
  constexpr double kBoundToleranceDeg = 1e-6;
  if (!std::isfinite(angle_deg) || angle_deg < problem_.angle_min_deg - kBoundToleranceDeg ||
      angle_deg > problem_.angle_max_deg + kBoundToleranceDeg)
    throw Error("angle " + std::to_string(angle_deg) + " deg lies outside the angle bounds [" +
                std::to_string(problem_.angle_min_deg) + ", " +
                std::to_string(problem_.angle_max_deg) + "] deg");
  const EqualisationFunctions f(problem_, down_, up_);
  return report(f, f.at(angle_deg), SolveStatus::evaluated_at_angle, "evaluated at angle");
}

}  // namespace pantopt::optimize
