#include "pantopt/surrogate/kriging/hyperparameter_search.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <random>
#include <thread>

#include "pantopt/core/error.hpp"
#include "pantopt/surrogate/kriging/subset.hpp"

namespace pantopt::surrogate::kriging {

namespace {

constexpr unsigned kMaxThreads = 2;
// Above this many samples the starts run on a designed subset of kSubsetSize samples.
constexpr Eigen::Index kSubsetFrom = 400;
constexpr std::size_t kSubsetSize = 250;
// From this many samples a second subset of 2 kSubsetSize samples sets the full-size start.
constexpr Eigen::Index kMiddleFrom = 1000;
constexpr double kPolishFunctionTolerance = 1e-6;

double sigmoid(double t) { return 1.0 / (1.0 + std::exp(-t)); }
double logit(double p) { return std::log(p / (1.0 - p)); }

// Bounds of each log parameter, in order.
std::vector<ParameterBounds> bounds_of(const Problem& problem) {
  std::vector<ParameterBounds> bounds(static_cast<std::size_t>(problem.dim()),
                                      length_scale_bounds());
  if (problem.nugget == NuggetMode::estimated) bounds.push_back(nugget_bounds());
  return bounds;
}

// Cost: minus the log-likelihood per sample, in the unconstrained variables t of the free
// parameters; the held ones (`held[k]`) keep their value in `base` (a bound, see
// search_from_subset).
class NegativeLogLikelihood : public ceres::FirstOrderFunction {
 public:
  NegativeLogLikelihood(const Problem& problem, Eigen::VectorXd base, const std::vector<bool>& held)
      : problem_(problem), bounds_(bounds_of(problem)), base_(std::move(base)) {
    for (Eigen::Index k = 0; k < base_.size(); ++k)
      if (held.empty() || !held[static_cast<std::size_t>(k)]) free_.push_back(k);
  }

  Eigen::VectorXd log_params(const double* t) const {
    Eigen::VectorXd p = base_;
    for (std::size_t j = 0; j < free_.size(); ++j) {
      const ParameterBounds& b = bounds_[static_cast<std::size_t>(free_[j])];
      p[free_[j]] = b.lo + (b.hi - b.lo) * sigmoid(t[j]);
    }
    return p;
  }

  bool Evaluate(const double* t, double* cost, double* gradient) const override {
    ++evaluations_;
    try {
      const LikelihoodValue ll =
          concentrated_log_likelihood(problem_, log_params(t), gradient != nullptr);
      if (!std::isfinite(ll.value)) return false;
      const double n = static_cast<double>(problem_.size());
      *cost = -ll.value / n;
      if (gradient)
        for (std::size_t j = 0; j < free_.size(); ++j) {
          const ParameterBounds& b = bounds_[static_cast<std::size_t>(free_[j])];
          const double s = sigmoid(t[j]);
          gradient[j] = -ll.gradient[free_[j]] / n * (b.hi - b.lo) * s * (1.0 - s);
        }
      return true;
    } catch (const Error&) {
      return false;  // R not positive definite at this point: Ceres shortens the step
    }
  }

  int NumParameters() const override { return static_cast<int>(free_.size()); }
  int evaluations() const { return evaluations_; }
  const std::vector<Eigen::Index>& free_parameters() const { return free_; }

 private:
  mutable int evaluations_ = 0;  // Ceres evaluates one problem from one thread
  const Problem& problem_;
  std::vector<ParameterBounds> bounds_;
  Eigen::VectorXd base_;
  std::vector<Eigen::Index> free_;
};

// Start values in log space: the first one sensible defaults, the others random.
std::vector<Eigen::VectorXd> start_points(const Problem& problem, int starts, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> log_theta(std::log(0.05), std::log(3.0));
  std::uniform_real_distribution<double> log_tau(std::log(1e-8), std::log(1e-1));
  const Eigen::Index d = problem.dim();
  std::vector<Eigen::VectorXd> points;
  for (int s = 0; s < std::max(starts, 1); ++s) {
    Eigen::VectorXd p(problem.num_parameters());
    for (Eigen::Index k = 0; k < d; ++k) p[k] = s == 0 ? std::log(0.5) : log_theta(rng);
    if (problem.nugget == NuggetMode::estimated) p[d] = s == 0 ? std::log(1e-3) : log_tau(rng);
    points.push_back(p);
  }
  return points;
}

struct StartOutcome {
  Eigen::VectorXd log_params;
  double log_likelihood = -std::numeric_limits<double>::infinity();
  bool converged = false;
  int evaluations = 0;  // of the likelihood (with or without its gradient)
};

// The log-likelihood at `log_params`, -infinity where it cannot be evaluated.
double log_likelihood_or_minus_infinity(const Problem& problem, const Eigen::VectorXd& log_params) {
  try {
    return concentrated_log_likelihood(problem, log_params, false).value;
  } catch (const Error&) {
    return -std::numeric_limits<double>::infinity();
  }
}

// One L-BFGS search from `start` (log parameters, inside their bounds) over the parameters not
// `held` (empty: all free); the held ones keep their start value. With every parameter held
// there is nothing to search: the outcome is the start, converged.
StartOutcome run_start(const Problem& problem, const std::vector<ParameterBounds>& bounds,
                       const ceres::GradientProblemSolver::Options& options,
                       const Eigen::VectorXd& start, const std::vector<bool>& held = {}) {
  auto function = std::make_unique<NegativeLogLikelihood>(problem, start, held);
  std::vector<double> t;
  for (const Eigen::Index k : function->free_parameters()) {
    const ParameterBounds& b = bounds[static_cast<std::size_t>(k)];
    t.push_back(logit((start[k] - b.lo) / (b.hi - b.lo)));
  }
  StartOutcome outcome;
  if (t.empty()) {
    outcome.log_params = start;
    outcome.converged = true;
  } else {
    const NegativeLogLikelihood& searched = *function;
    const ceres::GradientProblem gradient_problem(function.release());  // takes ownership
    ceres::GradientProblemSolver::Summary summary;
    ceres::Solve(options, gradient_problem, t.data(), &summary);
    // Ceres reports a line-search failure near the optimum as FAILURE: keep the last accepted
    // point whenever its likelihood can be evaluated.
    outcome.log_params = searched.log_params(t.data());
    outcome.converged = summary.termination_type == ceres::CONVERGENCE;
    outcome.evaluations = searched.evaluations();
  }
  outcome.evaluations += 1;
  outcome.log_likelihood = log_likelihood_or_minus_infinity(problem, outcome.log_params);
  return outcome;
}

// Each start from its own point; up to two threads, results in start order (so they do not
// depend on the scheduling).
std::vector<StartOutcome> run_starts(const Problem& problem,
                                     const std::vector<ParameterBounds>& bounds,
                                     const ceres::GradientProblemSolver::Options& options,
                                     const std::vector<Eigen::VectorXd>& starts_log) {
  std::vector<StartOutcome> outcomes(starts_log.size());
  std::atomic<std::size_t> next{0};
  std::vector<std::exception_ptr> errors(starts_log.size());
  auto worker = [&]() {
    for (std::size_t s = next++; s < starts_log.size(); s = next++) try {
        outcomes[s] = run_start(problem, bounds, options, starts_log[s]);
      } catch (...) {
        errors[s] = std::current_exception();
      }
  };
  const unsigned threads =
      std::min<unsigned>(std::max(1u, std::thread::hardware_concurrency()), kMaxThreads);
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < std::min<std::size_t>(threads, starts_log.size()); ++t)
    pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& error : errors)
    if (error) std::rethrow_exception(error);
  return outcomes;
}

// The best outcome by likelihood (the first of equals); throws when none is finite.
SearchResult best_of(const std::vector<StartOutcome>& outcomes) {
  SearchResult best;
  best.log_likelihood = -std::numeric_limits<double>::infinity();
  for (const StartOutcome& outcome : outcomes) {
    best.evaluations += outcome.evaluations;
    if (!std::isfinite(outcome.log_likelihood)) {
      ++best.starts_failed;
      continue;
    }
    if (outcome.converged) ++best.starts_converged;
    if (outcome.log_likelihood > best.log_likelihood) {
      best.log_likelihood = outcome.log_likelihood;
      best.log_params = outcome.log_params;
    }
  }
  if (best.log_params.size() == 0)
    throw Error("kriging: the likelihood could not be evaluated from any of the " +
                std::to_string(outcomes.size()) + " starts");
  best.converged = best.starts_converged > 0;
  return best;
}

ceres::GradientProblemSolver::Options search_options() {
  ceres::GradientProblemSolver::Options options;
  options.line_search_direction_type = ceres::LBFGS;
  options.max_num_iterations = 200;
  options.function_tolerance = 1e-9;
  options.gradient_tolerance = 1e-7;
  options.parameter_tolerance = 1e-8;
  options.logging_type = ceres::SILENT;
  return options;
}

// A parameter this close (in log units) to a bound is taken to be on it.
constexpr double kNearBound = 1e-3;

// True when a log parameter lies in the upper half of its range (so its nearer bound is hi).
bool in_upper_half(double log_param, const ParameterBounds& b) {
  return log_param - b.lo > 0.5 * (b.hi - b.lo);
}

// Which parameters of `log_params` are within kNearBound of a bound.
std::vector<bool> near_a_bound(const Eigen::VectorXd& log_params,
                               const std::vector<ParameterBounds>& bounds) {
  std::vector<bool> near(static_cast<std::size_t>(log_params.size()));
  for (std::size_t k = 0; k < near.size(); ++k) {
    const double p = log_params[static_cast<Eigen::Index>(k)];
    near[k] = p - bounds[k].lo < kNearBound || bounds[k].hi - p < kNearBound;
  }
  return near;
}

// A search start from `log_params`: the `held` parameters (empty: none) exactly on their nearer
// bound, the others at least kEdge of their range inside (an optimum on a bound saturates the
// transform's sigmoid, or is an infinite start: the search would have no gradient there).
Eigen::VectorXd search_start(const Eigen::VectorXd& log_params,
                             const std::vector<ParameterBounds>& bounds,
                             const std::vector<bool>& held) {
  constexpr double kEdge = 3.35e-4;  // sigmoid(-8)
  Eigen::VectorXd start = log_params;
  for (Eigen::Index k = 0; k < start.size(); ++k) {
    const ParameterBounds& b = bounds[static_cast<std::size_t>(k)];
    const double fraction = (start[k] - b.lo) / (b.hi - b.lo);
    if (!held.empty() && held[static_cast<std::size_t>(k)])
      start[k] = in_upper_half(start[k], b) ? b.hi : b.lo;
    else
      start[k] = b.lo + (b.hi - b.lo) * std::clamp(fraction, kEdge, 1.0 - kEdge);
  }
  return start;
}

// Which of the `held` parameters (each on a bound) stay held at `log_params`: those where the
// full-size log-likelihood does not rise into the box by more than kInwardSlope per log unit
// (below it, leaving the bound would gain under 1e-3 for a move of 0.1). All stay held when the
// gradient cannot be evaluated.
std::vector<bool> bounds_still_held(const Problem& problem, const Eigen::VectorXd& log_params,
                                    const std::vector<ParameterBounds>& bounds,
                                    const std::vector<bool>& held) {
  constexpr double kInwardSlope = 1e-2;
  LikelihoodValue ll;
  try {
    ll = concentrated_log_likelihood(problem, log_params, true);
  } catch (const Error&) {
    return held;
  }
  std::vector<bool> still = held;
  for (std::size_t k = 0; k < held.size(); ++k) {
    if (!held[k]) continue;
    const Eigen::Index i = static_cast<Eigen::Index>(k);
    const bool at_upper = in_upper_half(log_params[i], bounds[k]);
    if ((at_upper ? -ll.gradient[i] : ll.gradient[i]) > kInwardSlope) still[k] = false;
  }
  return still;
}

// Above kSubsetFrom samples (see hyperparameter_search.hpp): the starts on a designed subset of
// kSubsetSize samples; from kMiddleFrom samples one search on the nested subset of twice that
// size, whose move from the first subset's optimum is extrapolated linearly in log n to the full
// size (the optimum's length-scales drift with n: in the d = 3 benchmark they grow 1.5-2x per
// doubling), at most kMaxExtrapolation per log parameter; one search at full size from there,
// and one from the second subset's optimum when the first ends less likely than that point.
// Parameters on a bound at the first subset's optimum are held there; those the full-size
// likelihood pulls inwards are released for one more search, until none does.
SearchResult search_from_subset(const Problem& problem, int starts, unsigned seed) {
  constexpr double kMaxExtrapolation = 2.0;  // log units (a factor of 7.4)
  const std::vector<ParameterBounds> bounds = bounds_of(problem);
  // Greedy maximin subsets are nested: the first kSubsetSize of the larger one are the smaller.
  const bool two_subsets = problem.size() >= kMiddleFrom;
  const std::vector<Eigen::Index> order =
      maximin_subset(problem.points, two_subsets ? 2 * kSubsetSize : kSubsetSize);
  const std::vector<Eigen::Index> first_taken(
      order.begin(),
      order.begin() + static_cast<std::ptrdiff_t>(std::min(order.size(), kSubsetSize)));
  const Problem small = subset_of(problem, first_taken);
  const SearchResult coarse =
      best_of(run_starts(small, bounds, search_options(), start_points(small, starts, seed)));
  // At full size a looser function tolerance: the last L-BFGS iterations there changed the
  // log-likelihood by less than 1e-3 (measured at n = 1000, d = 3 and 5) at O(n^3) each.
  ceres::GradientProblemSolver::Options polish = search_options();
  polish.function_tolerance = kPolishFunctionTolerance;
  const std::vector<bool> held = near_a_bound(coarse.log_params, bounds);
  const Eigen::VectorXd first = search_start(coarse.log_params, bounds, held);
  auto search_at_full_size = [&](const Eigen::VectorXd& from, const std::vector<bool>& hold) {
    return run_start(problem, bounds, polish, search_start(from, bounds, hold), hold);
  };
  int subset_evaluations = coarse.evaluations;
  int full_evaluations = 0;
  StartOutcome polished;
  if (two_subsets && order.size() > first_taken.size()) {  // fewer when points repeat
    const Problem middle = subset_of(problem, order);
    const StartOutcome second = run_start(middle, bounds, polish, first, held);
    subset_evaluations += second.evaluations;
    if (std::isfinite(second.log_likelihood)) {
      const double steps = std::log(static_cast<double>(problem.size()) / order.size()) /
                           std::log(static_cast<double>(order.size()) / first_taken.size());
      const Eigen::VectorXd move = (steps * (second.log_params - first))
                                       .cwiseMax(-kMaxExtrapolation)
                                       .cwiseMin(kMaxExtrapolation);
      polished = search_at_full_size(second.log_params + move, held);
      // An extrapolation that led elsewhere: the search from the second subset's optimum too
      // (one more evaluation, of the likelihood there).
      full_evaluations += polished.evaluations + 1;
      if (!(polished.log_likelihood >=
            log_likelihood_or_minus_infinity(problem, second.log_params))) {
        const StartOutcome direct = search_at_full_size(second.log_params, held);
        full_evaluations += direct.evaluations;
        if (!(polished.log_likelihood >= direct.log_likelihood)) polished = direct;
      }
    }
  }
  if (!std::isfinite(polished.log_likelihood)) {  // no second subset, or nothing finite from it
    polished = run_start(problem, bounds, polish, first, held);
    full_evaluations += polished.evaluations;
  }
  if (!std::isfinite(polished.log_likelihood))
    throw Error("kriging: the likelihood could not be evaluated at full size");
  // Releasing one bound can make another pull inwards: check again after each release (at most
  // once per held parameter).
  std::vector<bool> hold = held;
  while (std::find(hold.begin(), hold.end(), true) != hold.end()) {
    ++full_evaluations;
    const std::vector<bool> still = bounds_still_held(problem, polished.log_params, bounds, hold);
    if (still == hold) break;
    // A released parameter starts 5 % of its range inside (at sigmoid(-8), where search_start
    // would put it, the transform leaves it too little gradient to leave the bound).
    Eigen::VectorXd from = polished.log_params;
    for (std::size_t k = 0; k < hold.size(); ++k)
      if (hold[k] && !still[k]) {
        const ParameterBounds& b = bounds[k];
        const Eigen::Index i = static_cast<Eigen::Index>(k);
        from[i] += (in_upper_half(from[i], b) ? -0.05 : 0.05) * (b.hi - b.lo);
      }
    const StartOutcome released = search_at_full_size(from, still);
    full_evaluations += released.evaluations;
    if (!(released.log_likelihood > polished.log_likelihood)) break;
    polished = released;
    hold = still;
  }
  SearchResult best;
  best.log_params = polished.log_params;
  best.log_likelihood = polished.log_likelihood;
  best.converged = polished.converged;
  best.starts_converged = polished.converged ? 1 : 0;
  best.starts_failed = coarse.starts_failed;
  best.subset_evaluations = subset_evaluations;
  best.evaluations = full_evaluations;
  return best;
}

}  // namespace

ParameterBounds length_scale_bounds() { return {std::log(0.01), std::log(10.0)}; }
ParameterBounds nugget_bounds() { return {std::log(1e-10), std::log(10.0)}; }

SearchResult maximise_likelihood(const Problem& problem, int starts, unsigned seed) {
  SearchResult best;
  bool done = false;
  if (problem.size() > kSubsetFrom) try {
      best = search_from_subset(problem, starts, seed);
      done = true;
    } catch (const Error&) {
      // the subset's likelihood could not be evaluated: search at full size
    }
  if (!done)
    best = best_of(run_starts(problem, bounds_of(problem), search_options(),
                              start_points(problem, starts, seed)));
  const ParameterBounds b = length_scale_bounds();
  for (Eigen::Index k = 0; k < problem.dim(); ++k) {
    const bool at_lower = best.log_params[k] - b.lo < kNearBound;
    best.length_scale_at_lower_bound = best.length_scale_at_lower_bound || at_lower;
    best.length_scale_at_bound =
        best.length_scale_at_bound || at_lower || b.hi - best.log_params[k] < kNearBound;
  }
  if (problem.nugget == NuggetMode::estimated &&
      nugget_bounds().hi - best.log_params[problem.dim()] < kNearBound)
    best.nugget_at_upper_bound = true;
  return best;
}

}  // namespace pantopt::surrogate::kriging
