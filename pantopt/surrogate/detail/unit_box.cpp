#include "pantopt/surrogate/detail/unit_box.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

#include "pantopt/core/error.hpp"

namespace pantopt::surrogate::detail {

UnitBox::UnitBox(const SampleSet& data) {
  const auto d = static_cast<Eigen::Index>(data.dim);
  if (data.size() == 0) throw Error("cannot fit a surrogate to an empty sample set");
  lo = Eigen::VectorXd::Constant(d, std::numeric_limits<double>::infinity());
  Eigen::VectorXd hi = Eigen::VectorXd::Constant(d, -std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < data.size(); ++i)
    for (Eigen::Index k = 0; k < d; ++k) {
      const double v = data.input(i, static_cast<std::size_t>(k));
      lo[k] = std::min(lo[k], v);
      hi[k] = std::max(hi[k], v);
    }
  range = hi - lo;
  for (Eigen::Index k = 0; k < d; ++k)
    if (!(range[k] > 0.0)) range[k] = 1.0;
}

Eigen::VectorXd UnitBox::scale(const std::vector<double>& x) const {
  if (static_cast<Eigen::Index>(x.size()) != lo.size())
    throw Error("surrogate input has " + std::to_string(x.size()) + " values, the model has " +
                std::to_string(lo.size()));
  Eigen::VectorXd u(lo.size());
  for (Eigen::Index k = 0; k < lo.size(); ++k)
    u[k] = (x[static_cast<std::size_t>(k)] - lo[k]) / range[k];
  return u;
}

Eigen::MatrixXd UnitBox::scale_all(const SampleSet& data) const {
  Eigen::MatrixXd u(static_cast<Eigen::Index>(data.size()), lo.size());
  for (std::size_t i = 0; i < data.size(); ++i)
    u.row(static_cast<Eigen::Index>(i)) = scale(data.row(i));
  return u;
}

std::size_t count_distinct_rows(const Eigen::MatrixXd& u) {
  std::vector<Eigen::Index> order(static_cast<std::size_t>(u.rows()));
  std::iota(order.begin(), order.end(), Eigen::Index{0});
  auto less = [&](Eigen::Index a, Eigen::Index b) {
    for (Eigen::Index k = 0; k < u.cols(); ++k)
      if (u(a, k) != u(b, k)) return u(a, k) < u(b, k);
    return false;
  };
  std::sort(order.begin(), order.end(), less);
  std::size_t distinct = order.empty() ? 0 : 1;
  for (std::size_t i = 1; i < order.size(); ++i)
    if (less(order[i - 1], order[i])) ++distinct;
  return distinct;
}

}  // namespace pantopt::surrogate::detail
