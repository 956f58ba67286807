// Correlation kernels (internal): stationary anisotropic correlations written as functions of
// s = sum_k ((u_k - u'_k) / theta_k)^2, with their derivative dk/ds (finite at s = 0), so that
// derivatives in log length-scales and in inputs follow by the chain rule:
//   d k / d log theta_k = dk/ds * (-2 h_k^2),   d k / d u_k = dk/ds * 2 h_k / theta_k.
//
//   CorrelationValue c = correlation(KernelKind::matern52, s);   // c.value, c.ds
//   correlations(KernelKind::matern52, s_array, values, &ds_array);  // vectorised
#pragma once

#include <Eigen/Dense>
#include <cmath>

#include "pantopt/surrogate/surrogate_options.hpp"

namespace pantopt::surrogate::kriging {

struct CorrelationValue {
  double value;
  double ds;
};

// Matern-5/2: (1 + sqrt5 r + 5/3 r^2) exp(-sqrt5 r); Gaussian: exp(-s / 2) (r = sqrt(s)).
inline CorrelationValue correlation(KernelKind kind, double s) {
  if (kind == KernelKind::gaussian) {
    const double k = std::exp(-0.5 * s);
    return {k, -0.5 * k};
  }
  const double a = std::sqrt(5.0 * s);
  const double e = std::exp(-a);
  return {(1.0 + a + a * a / 3.0) * e, -(5.0 / 6.0) * (1.0 + a) * e};
}

// correlation() at every element of s, vectorised (Eigen's exp: equal to std::exp to a few ulps);
// dk/ds into *ds when given.
inline void correlations(KernelKind kind, const Eigen::ArrayXd& s, Eigen::Ref<Eigen::ArrayXd> value,
                         Eigen::ArrayXd* ds) {
  if (kind == KernelKind::gaussian) {
    value = (-0.5 * s).exp();
    if (ds) *ds = -0.5 * value;
    return;
  }
  const Eigen::ArrayXd a = (5.0 * s).sqrt();
  const Eigen::ArrayXd e = (-a).exp();
  value = (1.0 + a + a.square() * (1.0 / 3.0)) * e;
  if (ds) *ds = -(5.0 / 6.0) * (1.0 + a) * e;
}

}  // namespace pantopt::surrogate::kriging
