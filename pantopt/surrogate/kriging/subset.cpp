#include "pantopt/surrogate/kriging/subset.hpp"

#include <limits>

namespace pantopt::surrogate::kriging {

std::vector<Eigen::Index> maximin_subset(const Eigen::MatrixXd& points, std::size_t size) {
  std::vector<Eigen::Index> taken;
  if (points.cols() == 0 || size == 0) return taken;
  Eigen::VectorXd nearest = (points.colwise() - Eigen::VectorXd::Constant(points.rows(), 0.5))
                                .colwise()
                                .squaredNorm()
                                .transpose();
  Eigen::Index next = 0;
  nearest.minCoeff(&next);
  nearest.setConstant(std::numeric_limits<double>::infinity());
  while (taken.size() < size) {
    taken.push_back(next);
    nearest =
        nearest.cwiseMin((points.colwise() - points.col(next)).colwise().squaredNorm().transpose());
    nearest.maxCoeff(&next);
    if (!(nearest[next] > 0.0)) break;  // only repeats of taken points are left
  }
  return taken;
}

Problem subset_of(const Problem& problem, const std::vector<Eigen::Index>& taken) {
  const Eigen::Index m = static_cast<Eigen::Index>(taken.size());
  Problem p = problem;
  p.points.resize(problem.dim(), m);
  p.z.resize(m);
  p.trend.resize(m, problem.trend.cols());
  if (problem.noise_scales.size() > 0) p.noise_scales.resize(m);
  for (Eigen::Index k = 0; k < m; ++k) {
    const Eigen::Index i = taken[static_cast<std::size_t>(k)];
    p.points.col(k) = problem.points.col(i);
    p.z[k] = problem.z[i];
    p.trend.row(k) = problem.trend.row(i);
    if (problem.noise_scales.size() > 0) p.noise_scales[k] = problem.noise_scales[i];
  }
  return p;
}

}  // namespace pantopt::surrogate::kriging
