// Surrogate factory: builds a model from its user-facing name and options, so that the CLI and
// campaign files choose a model without knowing its class.
//
//   SurrogateOptions options;                 // Kriging, Matern-5/2, constant trend, no nugget
//   options.kind = parse_model_kind("linear");
//   std::unique_ptr<Surrogate> model = make_surrogate(options);
#pragma once

#include <memory>
#include <string>

#include "pantopt/surrogate/surrogate.hpp"

namespace pantopt::surrogate {

enum class ModelKind { kriging, linear, quadratic };
enum class KernelKind { matern52, gaussian };
enum class TrendKind { constant, linear, quadratic };
// automatic: fit without and with an estimated nugget and keep the nugget only when the data
// support it (log-likelihood gain above kNoiseEvidenceLogLik): noise-free data stay interpolated,
// noisy data get smoothed.
enum class NuggetMode { none, fixed, estimated, automatic };
inline constexpr double kNoiseEvidenceLogLik = 2.0;

struct SurrogateOptions {
  ModelKind kind = ModelKind::kriging;
  KernelKind kernel = KernelKind::matern52;
  TrendKind trend = TrendKind::constant;
  NuggetMode nugget = NuggetMode::none;
  // Fit with both kernels and keep the one of higher likelihood (campaign files: kernel = "auto").
  bool choose_kernel = false;
  double nugget_value = 0.0;  // relative to the standardised output variance (fixed mode)
  int starts = 5;             // likelihood optimiser starts
  unsigned seed = 1;          // for the random starts
};

// Parsers throw pantopt::Error naming the text and the accepted names.
ModelKind parse_model_kind(const std::string& text);    // kriging | linear | quadratic
KernelKind parse_kernel_kind(const std::string& text);  // matern52 | gaussian
TrendKind parse_trend_kind(const std::string& text);    // constant | linear | quadratic
std::string to_string(ModelKind kind);
std::string to_string(KernelKind kind);
std::string to_string(TrendKind kind);

std::unique_ptr<Surrogate> make_surrogate(const SurrogateOptions& options);

}  // namespace pantopt::surrogate
