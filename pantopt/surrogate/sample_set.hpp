// SampleSet: training data for a surrogate: n input rows of dimension dim and n outputs, and
// optionally one relative noise scale per sample.
//
// Plain storage (row-major), so that headers that pass data around do not pull in Eigen.
//
// Noise scales: empty (the default) means every sample has the same noise; otherwise one positive
// finite value s_i per sample, the noise variance of sample i relative to the others: a Kriging
// nugget tau then puts tau * s_i on the correlation diagonal instead of tau (heteroscedastic
// noise of known shape, unknown level). Scales are ignored by models without a nugget and by least
// squares. add() without a scale appends 1 when the set carries scales; add() with a scale fills
// the earlier samples with 1 first.
//
// Example:
//   SampleSet data(1);               // one input: the baffle angle in deg
//   data.add({-17.0}, -44.89);
//   data.add({0.0}, 10.56);
//   data.set_noise_scales({1.0, 4.0});  // the second sample's noise variance is 4 times larger
#pragma once

#include <cstddef>
#include <vector>

namespace pantopt::surrogate {

struct SampleSet {
  explicit SampleSet(std::size_t input_dim = 1) : dim(input_dim) {}

  std::size_t dim;
  std::vector<double> inputs;  // row-major, size() * dim values
  std::vector<double> outputs;
  std::vector<double> noise_scales;  // empty: all 1; else size() positive finite values

  std::size_t size() const { return outputs.size(); }
  double input(std::size_t row, std::size_t column) const { return inputs[row * dim + column]; }
  std::vector<double> row(std::size_t i) const {
    return {inputs.begin() + static_cast<std::ptrdiff_t>(i * dim),
            inputs.begin() + static_cast<std::ptrdiff_t>((i + 1) * dim)};
  }
  // Throws pantopt::Error when x has the wrong dimension or a value is not finite.
  void add(const std::vector<double>& x, double y);
  // Also throws when noise_scale is not finite and > 0.
  void add(const std::vector<double>& x, double y, double noise_scale);
  // Empty (all 1), or one finite value > 0 per sample; throws pantopt::Error otherwise.
  void set_noise_scales(std::vector<double> scales);
  // Throws pantopt::Error when noise_scales is neither empty nor size() finite values > 0.
  void check_noise_scales() const;
};

}  // namespace pantopt::surrogate
