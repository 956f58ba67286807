// UnitBox (internal): the affine map of raw inputs onto [0, 1]^d taken from a data set's bounding
// box, used by every surrogate so that length-scales and coefficients are well scaled.
//
//   UnitBox box(data);                       // per input: lo and range (1 where constant)
//   Eigen::VectorXd u = box.scale(x);        // du_k/dx_k = 1 / box.range[k]
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "pantopt/surrogate/sample_set.hpp"

namespace pantopt::surrogate::detail {

struct UnitBox {
  UnitBox() = default;
  explicit UnitBox(const SampleSet& data);

  Eigen::VectorXd scale(const std::vector<double>& x) const;
  Eigen::MatrixXd scale_all(const SampleSet& data) const;  // n x d

  Eigen::VectorXd lo;
  Eigen::VectorXd range;  // hi - lo, or 1 for an input that is constant in the data
};

// Number of distinct input rows (exact comparison).
std::size_t count_distinct_rows(const Eigen::MatrixXd& u);

}  // namespace pantopt::surrogate::detail
