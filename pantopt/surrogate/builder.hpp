// Surrogate builders: what makes a fitted surrogate from a sample set. A builder's options are
// checked once, in its constructor; train() returns a new immutable model (a Surrogate has no
// "not fitted yet" state and is shared by std::shared_ptr<const Surrogate>, never refitted).
// make_builder() turns options into a builder, so that the CLI and campaign files choose a model
// without knowing its class. The options, their names and their rule:
// surrogate/surrogate_options.hpp. The builders: KrigingBuilder and KrigingSelection
// (kriging.hpp), PolynomialBuilder (polynomial.hpp).
//
// Example:
//   SurrogateOptions options = user_defaults();  // Kriging, kernel auto, nugget auto
//   std::unique_ptr<SurrogateBuilder> builder = make_builder(options);  // throws: invalid options
//   SampleSet data(1);
//   for (double angle_deg : {-17.0, 0.0, 17.0}) data.add({angle_deg}, 10.0 + 3.0 * angle_deg);
//   std::shared_ptr<const Surrogate> model = builder->train(data);  // throws: unusable data
//   double mean_N = model->predict({4.75}).mean;
#pragma once

#include <memory>

#include "pantopt/surrogate/surrogate.hpp"
#include "pantopt/surrogate/surrogate_options.hpp"

namespace pantopt::surrogate {

class SurrogateBuilder {
 public:
  virtual ~SurrogateBuilder() = default;
  // A model fitted to data; the same data give the same model. Throws pantopt::Error when the
  // data cannot be fitted (too few or aligned points, non-finite statistics, ...).
  virtual std::shared_ptr<const Surrogate> train(const SampleSet& data) const = 0;
};

// The builder of the options: PolynomialBuilder for linear and quadratic; for Kriging a
// KrigingBuilder, or a KrigingSelection when the kernel is "auto" (choose_kernel) or the nugget
// automatic. Throws pantopt::Error when the options break validate()'s rule.
std::unique_ptr<SurrogateBuilder> make_builder(const SurrogateOptions& options);

}  // namespace pantopt::surrogate
