// SampleSet: training data for a surrogate: n input rows of dimension dim and n outputs.
//
// Plain storage (row-major), so that headers that pass data around do not pull in Eigen.
//
// Example:
//   SampleSet data(1);               // one input: the baffle angle in deg
//   data.add({-17.0}, -44.89);
//   data.add({0.0}, 10.56);
#pragma once

#include <cstddef>
#include <vector>

namespace pantopt::surrogate {

struct SampleSet {
  explicit SampleSet(std::size_t input_dim = 1) : dim(input_dim) {}

  std::size_t dim;
  std::vector<double> inputs;  // row-major, size() * dim values
  std::vector<double> outputs;

  std::size_t size() const { return outputs.size(); }
  double input(std::size_t row, std::size_t column) const { return inputs[row * dim + column]; }
  std::vector<double> row(std::size_t i) const {
    return {inputs.begin() + static_cast<std::ptrdiff_t>(i * dim),
            inputs.begin() + static_cast<std::ptrdiff_t>((i + 1) * dim)};
  }
  // Throws pantopt::Error when x has the wrong dimension or a value is not finite.
  void add(const std::vector<double>& x, double y);
};

}  // namespace pantopt::surrogate
