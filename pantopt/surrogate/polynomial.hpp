// PolynomialLeastSquares: the full polynomial of degree 1 ("linear") or 2 ("quadratic") in all
// inputs, fitted by least squares (column-pivoted QR on inputs scaled to the unit box). A fitted
// model (a copyable value), made by a PolynomialBuilder.
//
// Example:
//   SampleSet data(1);
//   data.add({-17.0}, -44.89);
//   data.add({0.0}, 10.56);
//   data.add({17.0}, 77.95);
//   const PolynomialBuilder line(1);         // a straight line per output, as in the paper
//   PolynomialLeastSquares model = line.train_polynomial(data);  // throws pantopt::Error when
//                                            // the points cannot identify the coefficients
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

#include "pantopt/surrogate/builder.hpp"
#include "pantopt/surrogate/surrogate.hpp"

namespace pantopt::surrogate {

class PolynomialBuilder;

// A fitted polynomial (made by PolynomialBuilder).
class PolynomialLeastSquares : public Surrogate {
 public:
  PolynomialLeastSquares(const PolynomialLeastSquares& other);
  PolynomialLeastSquares& operator=(const PolynomialLeastSquares& other);
  ~PolynomialLeastSquares() override;

  Prediction predict(const std::vector<double>& x) const override;
  FitSummary summary() const override;

 private:
  friend class PolynomialBuilder;
  struct Impl;
  explicit PolynomialLeastSquares(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// Fits the polynomial of one degree. Throws pantopt::Error at construction unless the degree is 1
// or 2.
class PolynomialBuilder : public SurrogateBuilder {
 public:
  explicit PolynomialBuilder(int degree);
  int degree() const { return degree_; }
  // Throws pantopt::Error when the points cannot identify the coefficients (too few distinct
  // points, or points that do not vary every input independently) or a noise scale is invalid.
  PolynomialLeastSquares train_polynomial(const SampleSet& data) const;
  std::shared_ptr<const Surrogate> train(const SampleSet& data) const override;

 private:
  std::unique_ptr<PolynomialLeastSquares::Impl> trained(const SampleSet& data) const;
  int degree_;
};

}  // namespace pantopt::surrogate
