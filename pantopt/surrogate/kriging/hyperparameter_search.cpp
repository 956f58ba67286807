#include "pantopt/surrogate/kriging/hyperparameter_search.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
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

// One L-BFGS search from `start` (log parameters, inside their bounds) over the parameters not
// `held` (empty: all free); the held ones keep their start value.
StartOutcome run_start(const Problem& problem, const std::vector<ParameterBounds>& bounds,
                       const ceres::GradientProblemSolver::Options& options,
                       const Eigen::VectorXd& start, const std::vector<bool>& held = {}) {
  // GradientProblem takes ownership of the function (Ceres API).
  auto* function = new NegativeLogLikelihood(problem, start, held);
  const ceres::GradientProblem gradient_problem(function);
  std::vector<double> t;
  for (const Eigen::Index k : function->free_parameters()) {
    const ParameterBounds& b = bounds[static_cast<std::size_t>(k)];
    t.push_back(logit((start[k] - b.lo) / (b.hi - b.lo)));
  }
  StartOutcome outcome;
  outcome.converged = true;
  if (!t.empty()) {
    ceres::GradientProblemSolver::Summary summary;
    ceres::Solve(options, gradient_problem, t.data(), &summary);
    outcome.converged = summary.termination_type == ceres::CONVERGENCE;
  }
  // Ceres reports a line-search failure near the optimum as FAILURE: keep the last accepted
  // point whenever its likelihood can be evaluated.
  outcome.log_params = function->log_params(t.data());
  outcome.evaluations = function->evaluations() + 1;
  try {
    outcome.log_likelihood = concentrated_log_likelihood(problem, outcome.log_params, false).value;
  } catch (const Error&) {
  }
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
      start[k] = fraction < 0.5 ? b.lo : b.hi;
    else
      start[k] = b.lo + (b.hi - b.lo) * std::clamp(fraction, kEdge, 1.0 - kEdge);
  }
  return start;
}

// The full-size log-likelihood at `log_params`, -infinity where it cannot be evaluated.
double full_size_log_likelihood(const Problem& problem, const Eigen::VectorXd& log_params) {
  try {
    return concentrated_log_likelihood(problem, log_params, false).value;
  } catch (const Error&) {
    return -std::numeric_limits<double>::infinity();
  }
}

// True when the log-likelihood at `log_params` rises into the box from a held bound (its
// derivative along the inward direction above kInwardSlope per log unit: a move of 0.1 would
// gain more than the polish's tolerance at these sizes).
bool held_bound_pulls_inward(const Problem& problem, const Eigen::VectorXd& log_params,
                             const std::vector<ParameterBounds>& bounds,
                             const std::vector<bool>& held) {
  constexpr double kInwardSlope = 1e-2;
  LikelihoodValue ll;
  try {
    ll = concentrated_log_likelihood(problem, log_params, true);
  } catch (const Error&) {
    return false;  // the polished point evaluated a moment ago: not expected
  }
  for (std::size_t k = 0; k < held.size(); ++k) {
    if (!held[k]) continue;
    const Eigen::Index i = static_cast<Eigen::Index>(k);
    const bool at_upper = log_params[i] == bounds[k].hi;
    if ((at_upper ? -ll.gradient[i] : ll.gradient[i]) > kInwardSlope) return true;
  }
  return false;
}

// Above kSubsetFrom samples (see hyperparameter_search.hpp): the starts on a designed subset of
// kSubsetSize samples; from kMiddleFrom samples one search on the nested subset of twice that
// size, whose move from the first subset's optimum is extrapolated linearly in log n to the full
// size (the optimum's length-scales drift with n: at d = 3 they double per doubling of n); one
// search at full size from the likelier of that and the second subset's optimum. Parameters
// on a bound at the first subset's optimum are held there, and released for one more search
// when the full-size likelihood pulls them inwards.
SearchResult search_from_subset(const Problem& problem, int starts, unsigned seed) {
  const std::vector<ParameterBounds> bounds = bounds_of(problem);
  const Problem small = subset_of(problem, maximin_subset(problem.points, kSubsetSize));
  const SearchResult coarse =
      best_of(run_starts(small, bounds, search_options(), start_points(small, starts, seed)));
  // At full size a looser function tolerance: the last L-BFGS iterations there changed the
  // log-likelihood by less than 1e-3 (measured at n = 1000, d = 3 and 5) at O(n^3) each.
  ceres::GradientProblemSolver::Options polish = search_options();
  polish.function_tolerance = kPolishFunctionTolerance;
  const std::vector<bool> held = near_a_bound(coarse.log_params, bounds);
  const Eigen::VectorXd first = search_start(coarse.log_params, bounds, held);
  int subset_evaluations = coarse.evaluations;
  int full_evaluations = 0;
  StartOutcome polished;
  if (problem.size() >= kMiddleFrom) {
    const std::size_t middle_size = 2 * kSubsetSize;
    const Problem middle = subset_of(problem, maximin_subset(problem.points, middle_size));
    const StartOutcome second = run_start(middle, bounds, polish, first, held);
    subset_evaluations += second.evaluations;
    if (std::isfinite(second.log_likelihood)) {
      const double doublings =
          std::log2(static_cast<double>(problem.size()) / static_cast<double>(middle_size));
      polished = run_start(
          problem, bounds, polish,
          search_start(second.log_params + doublings * (second.log_params - first), bounds, held),
          held);
      full_evaluations += polished.evaluations + 1;
      // An extrapolation that led elsewhere: the search from the second subset's optimum too.
      if (!(polished.log_likelihood >= full_size_log_likelihood(problem, second.log_params))) {
        const StartOutcome direct =
            run_start(problem, bounds, polish, search_start(second.log_params, bounds, held), held);
        full_evaluations += direct.evaluations;
        if (!(polished.log_likelihood >= direct.log_likelihood)) polished = direct;
      }
    }
  }
  if (polished.log_params.size() == 0) {
    polished = run_start(problem, bounds, polish, first, held);
    full_evaluations += polished.evaluations;
  }
  if (!std::isfinite(polished.log_likelihood))
    throw Error("kriging: the likelihood could not be evaluated at full size");
  if (std::find(held.begin(), held.end(), true) != held.end()) {
    ++full_evaluations;
    if (held_bound_pulls_inward(problem, polished.log_params, bounds, held)) {
      const StartOutcome released =
          run_start(problem, bounds, polish, search_start(polished.log_params, bounds, {}));
      full_evaluations += released.evaluations;
      if (released.log_likelihood > polished.log_likelihood) polished = released;
    }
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
  const std::vector<bool> near = near_a_bound(best.log_params, bounds_of(problem));
  best.length_scale_at_bound =
      std::find(near.begin(), near.begin() + problem.dim(), true) != near.begin() + problem.dim();
  if (problem.nugget == NuggetMode::estimated &&
      nugget_bounds().hi - best.log_params[problem.dim()] < kNearBound)
    best.nugget_at_upper_bound = true;
  return best;
}

}  // namespace pantopt::surrogate::kriging
