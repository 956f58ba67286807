// PolynomialLeastSquares: the full polynomial of degree 1 ("linear") or 2 ("quadratic") in all
// inputs, fitted by least squares (column-pivoted QR on inputs scaled to the unit box).
//
// Example:
//   SampleSet data(1);
//   data.add({-17.0}, -44.89);
//   data.add({0.0}, 10.56);
//   data.add({17.0}, 77.95);
//   PolynomialLeastSquares model(1);        // a straight line per output, as in the paper
//   model.fit(data);                         // throws pantopt::Error when the points cannot
//                                            // identify the coefficients
//   Prediction p = model.predict({4.75});    // variance: of the fitted mean, sigma^2 f'(X'X)^-1 f
//
// With noise scales (SampleSet::noise_scales) the fit is weighted least squares, each sample
// weighed by 1 / scale: sigma2 is then the noise variance of a sample of scale 1.
//
// summary() lists the coefficients in raw input units ("c[1]", "c[x1]", "c[x1^2]", "c[x1*x2]"),
// the residual variance "sigma2", and closed-form leave-one-out residuals (hat matrix). With no
// residual degree of freedom the variance is reported as 0 and the LOO error as NaN, with warnings.
#pragma once

#include <memory>

#include "pantopt/surrogate/surrogate.hpp"

namespace pantopt::surrogate {

class PolynomialLeastSquares : public Surrogate {
 public:
  explicit PolynomialLeastSquares(int degree);  // 1 or 2
  PolynomialLeastSquares(const PolynomialLeastSquares& other);
  PolynomialLeastSquares& operator=(const PolynomialLeastSquares& other);
  ~PolynomialLeastSquares() override;

  void fit(const SampleSet& data) override;
  Prediction predict(const std::vector<double>& x) const override;
  FitSummary summary() const override;
  std::unique_ptr<Surrogate> clone() const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pantopt::surrogate
