#include "pantopt/surrogate/factory.hpp"

#include "pantopt/surrogate/kriging.hpp"
#include "pantopt/surrogate/polynomial.hpp"

namespace pantopt::surrogate {

std::unique_ptr<Surrogate> make_surrogate(const SurrogateOptions& options) {
  validate(options);
  switch (options.kind) {
    case ModelKind::linear:
      return std::make_unique<PolynomialLeastSquares>(1);
    case ModelKind::quadratic:
      return std::make_unique<PolynomialLeastSquares>(2);
    case ModelKind::kriging:
      break;
  }
  return std::make_unique<Kriging>(options);
}

}  // namespace pantopt::surrogate
