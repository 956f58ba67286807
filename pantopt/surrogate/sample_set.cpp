#include "pantopt/surrogate/sample_set.hpp"

#include <cmath>
#include <string>
#include <utility>

#include "pantopt/core/error.hpp"

namespace pantopt::surrogate {

namespace {

void check_scale(double scale, std::size_t i) {
  if (!std::isfinite(scale) || !(scale > 0.0))
    throw Error("sample " + std::to_string(i + 1) +
                ": the noise scale must be finite and > 0, got " + std::to_string(scale));
}

}  // namespace

void SampleSet::add(const std::vector<double>& x, double y) {
  if (x.size() != dim)
    throw Error("sample has " + std::to_string(x.size()) + " inputs, the set expects " +
                std::to_string(dim));
  for (double value : x)
    if (!std::isfinite(value)) throw Error("sample input is not finite");
  if (!std::isfinite(y)) throw Error("sample output is not finite");
  inputs.insert(inputs.end(), x.begin(), x.end());
  outputs.push_back(y);
  if (!noise_scales.empty()) noise_scales.push_back(1.0);
}

void SampleSet::add(const std::vector<double>& x, double y, double noise_scale) {
  check_scale(noise_scale, size());
  const std::size_t before = size();
  add(x, y);
  noise_scales.resize(before, 1.0);
  noise_scales.push_back(noise_scale);
}

void SampleSet::set_noise_scales(std::vector<double> scales) {
  if (!scales.empty() && scales.size() != size())
    throw Error("noise scales: " + std::to_string(scales.size()) + " values for " +
                std::to_string(size()) + " samples (give one per sample, or none)");
  for (std::size_t i = 0; i < scales.size(); ++i) check_scale(scales[i], i);
  noise_scales = std::move(scales);
}

void SampleSet::check_noise_scales() const {
  if (!noise_scales.empty() && noise_scales.size() != size())
    throw Error("noise scales: " + std::to_string(noise_scales.size()) + " values for " +
                std::to_string(size()) + " samples (give one per sample, or none)");
  for (std::size_t i = 0; i < noise_scales.size(); ++i) check_scale(noise_scales[i], i);
}

}  // namespace pantopt::surrogate
