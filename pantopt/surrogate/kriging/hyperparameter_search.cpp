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

// Cost: minus the log-likelihood per sample, in the unconstrained variables t.
class NegativeLogLikelihood : public ceres::FirstOrderFunction {
 public:
  explicit NegativeLogLikelihood(const Problem& problem)
      : problem_(problem), bounds_(bounds_of(problem)) {}

  Eigen::VectorXd log_params(const double* t) const {
    Eigen::VectorXd p(NumParameters());
    for (int k = 0; k < NumParameters(); ++k) {
      const ParameterBounds& b = bounds_[static_cast<std::size_t>(k)];
      p[k] = b.lo + (b.hi - b.lo) * sigmoid(t[k]);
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
        for (int k = 0; k < NumParameters(); ++k) {
          const ParameterBounds& b = bounds_[static_cast<std::size_t>(k)];
          const double s = sigmoid(t[k]);
          gradient[k] = -ll.gradient[k] / n * (b.hi - b.lo) * s * (1.0 - s);
        }
      return true;
    } catch (const Error&) {
      return false;  // R not positive definite at this point: Ceres shortens the step
    }
  }

  int NumParameters() const override { return static_cast<int>(problem_.num_parameters()); }
  int evaluations() const { return evaluations_; }

 private:
  mutable int evaluations_ = 0;  // Ceres evaluates one problem from one thread
  const Problem& problem_;
  std::vector<ParameterBounds> bounds_;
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

StartOutcome run_start(const Problem& problem, const std::vector<ParameterBounds>& bounds,
                       const ceres::GradientProblemSolver::Options& options,
                       const Eigen::VectorXd& start) {
  std::vector<double> t(static_cast<std::size_t>(start.size()));
  for (Eigen::Index k = 0; k < start.size(); ++k) {
    const ParameterBounds& b = bounds[static_cast<std::size_t>(k)];
    t[static_cast<std::size_t>(k)] = logit((start[k] - b.lo) / (b.hi - b.lo));
  }
  // GradientProblem takes ownership of the function (Ceres API).
  auto* function = new NegativeLogLikelihood(problem);
  const ceres::GradientProblem gradient_problem(function);
  ceres::GradientProblemSolver::Summary summary;
  ceres::Solve(options, gradient_problem, t.data(), &summary);
  // Ceres reports a line-search failure near the optimum as FAILURE: keep the last accepted
  // point whenever its likelihood can be evaluated.
  StartOutcome outcome;
  outcome.log_params = function->log_params(t.data());
  outcome.converged = summary.termination_type == ceres::CONVERGENCE;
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

// Above kSubsetFrom samples: the starts on a designed subset of kSubsetSize samples, then one
// local search at full size from the subset's best (see hyperparameter_search.hpp).
SearchResult search_from_subset(const Problem& problem, int starts, unsigned seed) {
  const std::vector<ParameterBounds> bounds = bounds_of(problem);
  const Problem small = subset_of(problem, maximin_subset(problem.points, kSubsetSize));
  const SearchResult coarse =
      best_of(run_starts(small, bounds, search_options(), start_points(small, starts, seed)));
  // At full size a looser function tolerance: the last L-BFGS iterations there changed the
  // log-likelihood by less than 1e-3 (measured at n = 1000, d = 3 and 5) at O(n^3) each.
  ceres::GradientProblemSolver::Options polish = search_options();
  polish.function_tolerance = kPolishFunctionTolerance;
  // A coarse optimum on a bound (the transform's sigmoid saturated, or exactly 0 or 1: an
  // infinite start) would leave the polish no gradient: start it at most sigmoid(-8) inside.
  constexpr double kEdge = 3.35e-4;
  Eigen::VectorXd start = coarse.log_params;
  for (Eigen::Index k = 0; k < start.size(); ++k) {
    const ParameterBounds& b = bounds[static_cast<std::size_t>(k)];
    const double fraction = std::clamp((start[k] - b.lo) / (b.hi - b.lo), kEdge, 1.0 - kEdge);
    start[k] = b.lo + (b.hi - b.lo) * fraction;
  }
  const StartOutcome polished = run_start(problem, bounds, polish, start);
  if (!std::isfinite(polished.log_likelihood))
    throw Error("kriging: the likelihood could not be evaluated at full size");
  SearchResult best;
  best.log_params = polished.log_params;
  best.log_likelihood = polished.log_likelihood;
  best.converged = polished.converged;
  best.starts_converged = polished.converged ? 1 : 0;
  best.starts_failed = coarse.starts_failed;
  best.subset_evaluations = coarse.evaluations;
  best.evaluations = polished.evaluations;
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
  constexpr double kNearBound = 1e-3;
  for (Eigen::Index k = 0; k < problem.dim(); ++k) {
    const ParameterBounds b = length_scale_bounds();
    if (best.log_params[k] - b.lo < kNearBound || b.hi - best.log_params[k] < kNearBound)
      best.length_scale_at_bound = true;
  }
  if (problem.nugget == NuggetMode::estimated &&
      nugget_bounds().hi - best.log_params[problem.dim()] < kNearBound)
    best.nugget_at_upper_bound = true;
  return best;
}

}  // namespace pantopt::surrogate::kriging
