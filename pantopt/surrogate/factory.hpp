// Surrogate factory: builds a model from its options, so that the CLI and campaign files choose a
// model without knowing its class. The options, their names and their rule:
// surrogate/surrogate_options.hpp.
//
// Example:
//   SurrogateOptions options;                 // Kriging, Matern-5/2, constant trend, no nugget
//   options.kind = parse_model_kind("linear");
//   std::unique_ptr<Surrogate> model = make_surrogate(options);
#pragma once

#include <memory>

#include "pantopt/surrogate/surrogate.hpp"
#include "pantopt/surrogate/surrogate_options.hpp"

namespace pantopt::surrogate {

// Throws pantopt::Error when the options break validate()'s rule.
std::unique_ptr<Surrogate> make_surrogate(const SurrogateOptions& options);

}  // namespace pantopt::surrogate
