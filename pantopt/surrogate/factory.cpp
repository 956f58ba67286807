#include "pantopt/surrogate/factory.hpp"

#include "pantopt/core/error.hpp"
#include "pantopt/surrogate/kriging.hpp"
#include "pantopt/surrogate/polynomial.hpp"

namespace pantopt::surrogate {

ModelKind parse_model_kind(const std::string& text) {
  if (text == "kriging") return ModelKind::kriging;
  if (text == "linear") return ModelKind::linear;
  if (text == "quadratic") return ModelKind::quadratic;
  throw Error("unknown surrogate model '" + text + "' (expected kriging, linear or quadratic)");
}

KernelKind parse_kernel_kind(const std::string& text) {
  if (text == "matern52") return KernelKind::matern52;
  if (text == "gaussian") return KernelKind::gaussian;
  throw Error("unknown kriging kernel '" + text + "' (expected matern52 or gaussian)");
}

TrendKind parse_trend_kind(const std::string& text) {
  if (text == "constant") return TrendKind::constant;
  if (text == "linear") return TrendKind::linear;
  if (text == "quadratic") return TrendKind::quadratic;
  throw Error("unknown kriging trend '" + text + "' (expected constant, linear or quadratic)");
}

std::string to_string(ModelKind kind) {
  switch (kind) {
    case ModelKind::kriging:
      return "kriging";
    case ModelKind::linear:
      return "linear";
    case ModelKind::quadratic:
      return "quadratic";
  }
  return "?";
}

std::string to_string(KernelKind kind) {
  return kind == KernelKind::matern52 ? "matern52" : "gaussian";
}

std::string to_string(TrendKind kind) {
  switch (kind) {
    case TrendKind::constant:
      return "constant";
    case TrendKind::linear:
      return "linear";
    case TrendKind::quadratic:
      return "quadratic";
  }
  return "?";
}

std::unique_ptr<Surrogate> make_surrogate(const SurrogateOptions& options) {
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
