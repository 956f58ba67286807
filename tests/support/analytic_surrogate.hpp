// AnalyticSurrogate: a Surrogate given by formulas (mean, its derivative, a constant variance), for
// tests of the optimisers whose answers are known in closed form. Not trained: made from its
// formulas.
//
//   AnalyticSurrogate line = AnalyticSurrogate::line(10.56, 5.2, 4.0);   // 10.56 + 5.2 x, s2 = 4
//   Prediction p = line.predict({2.0});
//   line.set_noise_variance(0.5);   // as a Kriging nugget would report it (default 0)
#pragma once

#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include "pantopt/core/error.hpp"
#include "pantopt/surrogate/surrogate.hpp"

namespace pantopt::test_support {

class AnalyticSurrogate : public surrogate::Surrogate {
 public:
  using Function = std::function<double(double)>;

  AnalyticSurrogate(Function mean, Function mean_derivative, double variance)
      : mean_(std::move(mean)), derivative_(std::move(mean_derivative)), variance_(variance) {}

  static AnalyticSurrogate line(double intercept, double slope, double variance) {
    return {[=](double x) { return intercept + slope * x; }, [=](double) { return slope; },
            variance};
  }
  // Least-squares line through (x_i, y_i).
  static AnalyticSurrogate fitted_line(const std::vector<double>& x, const std::vector<double>& y,
                                       double variance) {
    double mx = 0.0, my = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      mx += x[i] / x.size();
      my += y[i] / y.size();
    }
    double sxy = 0.0, sxx = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      sxy += (x[i] - mx) * (y[i] - my);
      sxx += (x[i] - mx) * (x[i] - mx);
    }
    return line(my - sxy / sxx * mx, sxy / sxx, variance);
  }

  double mean(double x) const { return mean_(x); }

  surrogate::Prediction predict(const std::vector<double>& x) const override {
    last_input_ = x;
    return {mean_(x.at(0)), variance_, {derivative_(x.at(0))}, {0.0}};
  }
  surrogate::FitSummary summary() const override { return {}; }
  const std::vector<double>& last_input() const { return last_input_; }
  double noise_variance() const override { return noise_variance_; }
  void set_noise_variance(double variance) { noise_variance_ = variance; }

 private:
  Function mean_;
  Function derivative_;
  double variance_;
  double noise_variance_ = 0.0;
  mutable std::vector<double> last_input_;
};

}  // namespace pantopt::test_support
