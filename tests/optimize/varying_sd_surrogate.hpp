// VaryingSdSurrogate: a Surrogate given by formulas for the mean and the predictive sd (and their
// derivatives), for tests of the robust window (contact -/+ K sd) whose answers are known in
// closed form. Not trained: made from its formulas.
//
//   VaryingSdSurrogate up = VaryingSdSurrogate::line_with_sd(50.0, 3.0, 1.0, 0.1);  // sd 1 + 0.1x
//   Prediction p = up.predict({2.0});   // variance (1 + 0.1 x)^2, variance_gradient 0.2 (1+0.1x)
#pragma once

#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include "pantopt/core/error.hpp"
#include "pantopt/surrogate/surrogate.hpp"

namespace pantopt::test_support {

class VaryingSdSurrogate : public surrogate::Surrogate {
 public:
  using Function = std::function<double(double)>;

  VaryingSdSurrogate(Function mean, Function mean_derivative, Function sd, Function sd_derivative)
      : mean_(std::move(mean)),
        mean_derivative_(std::move(mean_derivative)),
        sd_(std::move(sd)),
        sd_derivative_(std::move(sd_derivative)) {}

  // mean intercept + slope x, sd sd0 + sd_slope x (keep it positive over the bounds).
  static VaryingSdSurrogate line_with_sd(double intercept, double slope, double sd0,
                                         double sd_slope) {
    return {[=](double x) { return intercept + slope * x; }, [=](double) { return slope; },
            [=](double x) { return sd0 + sd_slope * x; }, [=](double) { return sd_slope; }};
  }

  surrogate::Prediction predict(const std::vector<double>& x) const override {
    const double a = x.at(0), sd = sd_(a);
    return {mean_(a), sd * sd, {mean_derivative_(a)}, {2.0 * sd * sd_derivative_(a)}};
  }
  surrogate::FitSummary summary() const override { return {}; }

 private:
  Function mean_, mean_derivative_, sd_, sd_derivative_;
};

}  // namespace pantopt::test_support
