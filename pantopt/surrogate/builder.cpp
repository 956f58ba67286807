#include "pantopt/surrogate/builder.hpp"

#include "pantopt/surrogate/kriging.hpp"
#include "pantopt/surrogate/polynomial.hpp"

namespace pantopt::surrogate {

std::unique_ptr<SurrogateBuilder> make_builder(const SurrogateOptions& options) {
  validate(options);
  switch (options.kind) {
    case ModelKind::linear:
      return std::make_unique<PolynomialBuilder>(1);
    case ModelKind::quadratic:
      return std::make_unique<PolynomialBuilder>(2);
    case ModelKind::kriging:
      break;
  }
  if (options.choose_kernel || options.nugget == NuggetMode::automatic)
    return std::make_unique<KrigingSelection>(options);
  return std::make_unique<KrigingBuilder>(options);
}

}  // namespace pantopt::surrogate
