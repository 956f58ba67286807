// Hyperparameter search (internal): maximises the concentrated log-likelihood over the log
// length-scales (and log nugget) with Ceres' L-BFGS from several starts. Bounds are imposed by a
// smooth reparametrisation log theta = lo + (hi - lo) * sigmoid(t), so the problem stays
// unconstrained: length-scales in [0.01, 10] (unit-box units), nugget in [1e-10, 10].
// Above 400 samples the starts run on a designed subset of 250 samples (maximin_subset) and one
// local search at full size continues from the subset's best: far fewer evaluations at full
// size (each O(n^3)); up to 400 samples every start runs at full size. From 1000 samples a
// search on the nested subset of 500 (from the first subset's optimum) comes between, and the
// full-size search starts from the move between the two optima extrapolated linearly in log n,
// at most 2 log units per parameter (the optimum drifts with n; in the d = 3 benchmark its
// length-scales grow 1.5-2x per doubling), with a search from the 500-sample optimum too when
// that one ends less likely. Parameters within 1e-3 (log units) of a bound at the first
// subset's optimum are held exactly on it (the sigmoid leaves them almost no gradient); those
// the full-size likelihood pulls inwards are released for one more search, from 5 % of their
// range inside, until none does.
//
//   SearchResult best = maximise_likelihood(problem, 5, 1);   // start 0: theta = 0.5, tau = 1e-3
//   Factorisation f = factorise(problem, best.log_params);
#pragma once

#include <string>
#include <vector>

#include "pantopt/surrogate/kriging/likelihood.hpp"

namespace pantopt::surrogate::kriging {

struct ParameterBounds {
  double lo;
  double hi;
};
ParameterBounds length_scale_bounds();  // log theta
ParameterBounds nugget_bounds();        // log tau

struct SearchResult {
  Eigen::VectorXd log_params;
  double log_likelihood = 0.0;
  bool converged = false;  // at least one start reached Ceres' convergence criteria
  int starts_converged = 0;
  int starts_failed = 0;       // starts where the likelihood could not be evaluated
  int evaluations = 0;         // of the likelihood at full size
  int subset_evaluations = 0;  // on the designed subsets (0 when the search ran at full size)
  bool length_scale_at_bound = false;        // within 1e-3 (log units) of either bound
  bool length_scale_at_lower_bound = false;  // of the lower one: neighbours barely correlated
  bool nugget_at_upper_bound = false;
};

// Throws pantopt::Error when no start gives a finite likelihood.
SearchResult maximise_likelihood(const Problem& problem, int starts, unsigned seed);

}  // namespace pantopt::surrogate::kriging
