// Designed subsets (internal): a space-filling choice of samples by greedy maximin in the unit
// box, for the exact fit beyond its size limit and for the likelihood search's starting fit.
//
//   std::vector<Eigen::Index> taken = maximin_subset(problem.points, 250);   // d x n points
//   Problem small = subset_of(problem, taken);
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "pantopt/surrogate/kriging/likelihood.hpp"

namespace pantopt::surrogate::kriging {

// Indices of up to `size` columns of `points` (d x n, unit box): the column nearest the box
// centre, then repeatedly the column farthest from those taken (ties to the lowest index); stops
// early when only repeats of taken points are left. Depends on the points alone; O(n size d).
std::vector<Eigen::Index> maximin_subset(const Eigen::MatrixXd& points, std::size_t size);

// The problem restricted to the samples `taken`, in that order.
Problem subset_of(const Problem& problem, const std::vector<Eigen::Index>& taken);

}  // namespace pantopt::surrogate::kriging
