#include "pantopt/surrogate/sample_set.hpp"

#include <cmath>
#include <string>

#include "pantopt/core/error.hpp"

namespace pantopt::surrogate {

void SampleSet::add(const std::vector<double>& x, double y) {
  if (x.size() != dim)
    throw Error("sample has " + std::to_string(x.size()) + " inputs, the set expects " +
                std::to_string(dim));
  for (double value : x)
    if (!std::isfinite(value)) throw Error("sample input is not finite");
  if (!std::isfinite(y)) throw Error("sample output is not finite");
  inputs.insert(inputs.end(), x.begin(), x.end());
  outputs.push_back(y);
}

}  // namespace pantopt::surrogate
