#include "pantopt/surrogate/polynomial.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <map>
#include <string>

#include "pantopt/core/error.hpp"
#include "pantopt/surrogate/detail/loo_statistics.hpp"
#include "pantopt/surrogate/detail/polynomial_basis.hpp"
#include "pantopt/surrogate/detail/unit_box.hpp"

namespace pantopt::surrogate {

namespace {

std::string degree_name(int degree) { return degree == 1 ? "linear" : "quadratic"; }

// Coefficients of the same polynomial written in raw inputs x, where u_k = (x_k - lo_k) / range_k.
Eigen::VectorXd raw_coefficients(const Eigen::VectorXd& scaled, const detail::UnitBox& box,
                                 int degree) {
  const Eigen::Index d = box.lo.size();
  const Eigen::VectorXd a = box.range.cwiseInverse();
  const Eigen::VectorXd b = -box.lo.cwiseQuotient(box.range);
  Eigen::VectorXd raw = Eigen::VectorXd::Zero(scaled.size());
  raw[0] = scaled[0];
  if (degree >= 1)
    for (Eigen::Index k = 0; k < d; ++k) {
      raw[0] += scaled[1 + k] * b[k];
      raw[1 + k] += scaled[1 + k] * a[k];
    }
  if (degree >= 2) {
    Eigen::Index j = 1 + d;
    for (Eigen::Index k = 0; k < d; ++k)
      for (Eigen::Index l = k; l < d; ++l, ++j) {
        const double c = scaled[j];
        raw[j] += c * a[k] * a[l];
        raw[1 + k] += c * a[k] * b[l];
        raw[1 + l] += c * b[k] * a[l];
        raw[0] += c * b[k] * b[l];
      }
  }
  return raw;
}

}  // namespace

struct PolynomialLeastSquares::Impl {
  int degree = 1;
  detail::UnitBox box;
  Eigen::VectorXd coefficients;  // on the unit-box basis
  Eigen::MatrixXd inverse_gram;  // (X'X)^-1 on the unit-box basis
  double residual_variance = 0.0;
  FitSummary summary;
};

PolynomialLeastSquares::PolynomialLeastSquares(std::unique_ptr<Impl> impl)
    : impl_(std::move(impl)) {}

PolynomialLeastSquares::PolynomialLeastSquares(const PolynomialLeastSquares& other)
    : impl_(std::make_unique<Impl>(*other.impl_)) {}

PolynomialLeastSquares& PolynomialLeastSquares::operator=(const PolynomialLeastSquares& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}

PolynomialLeastSquares::~PolynomialLeastSquares() = default;

PolynomialBuilder::PolynomialBuilder(int degree) : degree_(degree) {
  if (degree != 1 && degree != 2)
    throw Error("polynomial surrogate degree must be 1 or 2, got " + std::to_string(degree));
}

PolynomialLeastSquares PolynomialBuilder::train_polynomial(const SampleSet& data) const {
  return PolynomialLeastSquares(trained(data));
}

std::shared_ptr<const Surrogate> PolynomialBuilder::train(const SampleSet& data) const {
  return std::shared_ptr<const PolynomialLeastSquares>(new PolynomialLeastSquares(trained(data)));
}

std::unique_ptr<PolynomialLeastSquares::Impl> PolynomialBuilder::trained(
    const SampleSet& data) const {
  auto impl = std::make_unique<PolynomialLeastSquares::Impl>();
  PolynomialLeastSquares::Impl& m = *impl;
  m.degree = degree_;
  const std::string name = degree_name(m.degree);
  m.box = detail::UnitBox(data);
  data.check_noise_scales();
  const Eigen::MatrixXd u = m.box.scale_all(data);
  const Eigen::Map<const Eigen::VectorXd> y(data.outputs.data(),
                                            static_cast<Eigen::Index>(data.size()));
  // Weighted least squares with noise scales: each row by 1 / sqrt(scale), so that sigma2 is the
  // noise variance of a sample of scale 1 and the fit weighs each sample by its precision.
  Eigen::VectorXd row_weight = Eigen::VectorXd::Ones(y.size());
  for (std::size_t i = 0; i < data.noise_scales.size(); ++i)
    row_weight[static_cast<Eigen::Index>(i)] = 1.0 / std::sqrt(data.noise_scales[i]);
  const Eigen::MatrixXd design =
      row_weight.asDiagonal() * detail::polynomial_design_matrix(u, m.degree);
  const Eigen::VectorXd weighted_y = row_weight.cwiseProduct(y);
  const Eigen::Index n = design.rows();
  const Eigen::Index p = design.cols();

  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(design);
  if (qr.rank() < p) {
    const std::size_t distinct = detail::count_distinct_rows(u);
    if (distinct < static_cast<std::size_t>(p))
      throw Error(name + " fit needs at least " + std::to_string(p) + " distinct points, got " +
                  std::to_string(distinct));
    throw Error(name + " fit: the " + std::to_string(distinct) +
                " distinct points do not identify the " + std::to_string(p) +
                " coefficients (rank " + std::to_string(qr.rank()) +
                "); add points that vary every input independently");
  }
  m.coefficients = qr.solve(weighted_y);
  const Eigen::MatrixXd r_inverse =
      qr.matrixR().topLeftCorner(p, p).triangularView<Eigen::Upper>().solve(
          Eigen::MatrixXd::Identity(p, p));
  const Eigen::MatrixXd permuted = qr.colsPermutation() * r_inverse;
  m.inverse_gram = permuted * permuted.transpose();

  const Eigen::VectorXd residuals = weighted_y - design * m.coefficients;  // weighted
  const Eigen::Index dof = n - p;
  FitSummary s;
  s.model = name;
  s.samples = static_cast<std::size_t>(n);
  if (dof > 0) {
    m.residual_variance = residuals.squaredNorm() / static_cast<double>(dof);
  } else {
    m.residual_variance = 0.0;
    s.warnings.push_back(name + " fit has no residual degree of freedom (" + std::to_string(n) +
                         " points, " + std::to_string(p) +
                         " coefficients): its variance is unknown and reported as 0");
  }

  // In output units: a sample's LOO error is its weighted one over its weight, with the
  // variance sigma2 scale / (1 - leverage).
  const Eigen::VectorXd leverage = (design * m.inverse_gram).cwiseProduct(design).rowwise().sum();
  const Eigen::VectorXd loo_error =
      residuals.array() / (1.0 - leverage.array()) / row_weight.array();
  const Eigen::VectorXd loo_variance =
      m.residual_variance / (1.0 - leverage.array()) / row_weight.array().square();
  const bool loo_defined = (1.0 - leverage.array()).minCoeff() > 1e-10 && dof > 0;
  if (loo_defined) {
    detail::set_loo_statistics(y, loo_error, loo_variance, s);
  } else {
    s.loo_rmse = std::numeric_limits<double>::quiet_NaN();
    s.q2 = std::numeric_limits<double>::quiet_NaN();
    s.warnings.push_back(name +
                         " fit: leave-one-out residuals are undefined (a point has leverage 1)");
  }

  const Eigen::VectorXd raw = raw_coefficients(m.coefficients, m.box, m.degree);
  const std::vector<std::string> terms = detail::polynomial_term_names(m.box.lo.size(), m.degree);
  for (Eigen::Index j = 0; j < p; ++j)
    s.hyperparameters.emplace_back("c[" + terms[static_cast<std::size_t>(j)] + "]", raw[j]);
  s.hyperparameters.emplace_back("sigma2", m.residual_variance);
  m.summary = std::move(s);
  return impl;
}

Prediction PolynomialLeastSquares::predict(const std::vector<double>& x) const {
  const Impl& m = *impl_;
  const Eigen::VectorXd u = m.box.scale(x);
  const Eigen::VectorXd f = detail::polynomial_basis(u, m.degree);
  const Eigen::MatrixXd jac = detail::polynomial_basis_jacobian(u, m.degree);
  const Eigen::VectorXd af = m.inverse_gram * f;
  Prediction p;
  p.mean = f.dot(m.coefficients);
  p.variance = std::max(0.0, m.residual_variance * f.dot(af));
  const Eigen::VectorXd dmean = jac.transpose() * m.coefficients;
  const Eigen::VectorXd dvar = 2.0 * m.residual_variance * (jac.transpose() * af);
  for (Eigen::Index k = 0; k < u.size(); ++k) {
    p.mean_gradient.push_back(dmean[k] / m.box.range[k]);
    p.variance_gradient.push_back(dvar[k] / m.box.range[k]);
  }
  return p;
}

FitSummary PolynomialLeastSquares::summary() const { return impl_->summary; }

}  // namespace pantopt::surrogate
