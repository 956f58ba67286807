// SurrogateOptions and their one vocabulary: the model, kernel, trend and nugget names users write
// (campaign files, the CLI), their parsers and to_string, the lists of accepted names (for
// did-you-mean hints and help texts) and the validity rule. The campaign file reader, the CLI and
// make_builder() all take names and rules from here, so a new kernel or trend is added in this
// layer only.
//
// Example:
//   SurrogateOptions options = user_defaults();     // kriging, kernel auto, constant, nugget auto
//   set_kernel_setting(options, "gaussian");         // or "auto": the likeliest of kernel_kinds()
//   set_nugget_setting(options, "1e-6");             // none | estimated | auto | a number (fixed)
//   validate(options);                               // throws pantopt::Error: nugget -1, nan, ...
//   std::string help = "Kriging kernel: " + names_text(kernel_setting_names());
#pragma once

#include <string>
#include <vector>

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
  // Fit with every kernel and keep the one of higher likelihood (kernel setting "auto"; the
  // selection's rule, with its evidence margins: KrigingSelection in kriging.hpp).
  bool choose_kernel = false;
  double nugget_value = 0.0;  // relative to the standardised output variance (fixed mode)
  int starts = 5;             // likelihood optimiser starts
  unsigned seed = 1;          // for the random starts
};

// What campaign files and the CLI start from: Kriging, kernel "auto", constant trend, nugget
// "auto". (SurrogateOptions{} is the library's plain default: Matern-5/2 without a nugget.)
SurrogateOptions user_defaults();

// The accepted names, in the order messages and help texts list them.
const std::vector<std::string>& model_names();   // kriging, linear, quadratic
const std::vector<std::string>& kernel_names();  // matern52, gaussian
const std::vector<std::string>& trend_names();   // constant, linear, quadratic
const std::vector<KernelKind>& kernel_kinds();   // every kernel, in kernel_names() order
// Settings as users write them: a kernel name or "auto"; a nugget name (or a number: fixed).
const std::vector<std::string>& kernel_setting_names();  // kernel_names(), auto
const std::vector<std::string>& nugget_setting_names();  // none, estimated, auto

// "a, b or c": names for messages and help texts.
std::string names_text(const std::vector<std::string>& names);

// Parsers throw pantopt::Error naming the text and the accepted names.
ModelKind parse_model_kind(const std::string& text);
KernelKind parse_kernel_kind(const std::string& text);
TrendKind parse_trend_kind(const std::string& text);
std::string to_string(ModelKind kind);
std::string to_string(KernelKind kind);
std::string to_string(TrendKind kind);
std::string to_string(NuggetMode mode);  // none | fixed | estimated | auto

// A kernel setting: a kernel name, or "auto" (choose_kernel). Throws pantopt::Error when unknown.
void set_kernel_setting(SurrogateOptions& options, const std::string& text);
std::string kernel_setting(const SurrogateOptions& options);  // the inverse
// A nugget setting: "none", "estimated", "auto", or a number: a fixed nugget of that value
// (checked by validate()). Throws pantopt::Error when it is neither a name nor a valid number.
void set_nugget_setting(SurrogateOptions& options, const std::string& text);
std::string nugget_setting(const SurrogateOptions& options);  // the inverse (a number when fixed)

// The validity rule, the same for campaign files, the CLI and make_builder(): a fixed nugget is
// a finite number >= 0 (0 fixes it at zero: an interpolating fit). Every combination of model,
// kernel, trend and nugget is allowed (kernel, trend and nugget are ignored by the polynomial
// models). Throws pantopt::Error saying what is wrong.
void validate(const SurrogateOptions& options);

}  // namespace pantopt::surrogate
