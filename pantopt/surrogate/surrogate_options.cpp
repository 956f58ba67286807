#include "pantopt/surrogate/surrogate_options.hpp"

#include <cmath>
#include <utility>

#include "pantopt/core/error.hpp"
#include "pantopt/core/number_text.hpp"

namespace pantopt::surrogate {
namespace {

// The name tables: one row per value; add a kernel or trend here (and to its enum).
template <class Kind>
using NameTable = std::vector<std::pair<std::string, Kind>>;

const NameTable<ModelKind>& model_table() {
  static const NameTable<ModelKind> table = {
      {"kriging", ModelKind::kriging},
      {"linear", ModelKind::linear},
      {"quadratic", ModelKind::quadratic},
  };
  return table;
}

const NameTable<KernelKind>& kernel_table() {
  static const NameTable<KernelKind> table = {
      {"matern52", KernelKind::matern52},
      {"gaussian", KernelKind::gaussian},
  };
  return table;
}

const NameTable<TrendKind>& trend_table() {
  static const NameTable<TrendKind> table = {
      {"constant", TrendKind::constant},
      {"linear", TrendKind::linear},
      {"quadratic", TrendKind::quadratic},
  };
  return table;
}

// The nugget modes users name; a fixed nugget is written as its number.
const NameTable<NuggetMode>& nugget_table() {
  static const NameTable<NuggetMode> table = {
      {"none", NuggetMode::none},
      {"estimated", NuggetMode::estimated},
      {"auto", NuggetMode::automatic},
  };
  return table;
}

const std::string kAuto = "auto";  // kernel setting: choose by likelihood

template <class Kind>
std::vector<std::string> names_of(const NameTable<Kind>& table) {
  std::vector<std::string> names;
  for (const auto& row : table) names.push_back(row.first);
  return names;
}

template <class Kind>
const Kind* find_kind(const NameTable<Kind>& table, const std::string& text) {
  for (const auto& row : table)
    if (row.first == text) return &row.second;
  return nullptr;
}

template <class Kind>
Kind parse(const NameTable<Kind>& table, const std::string& text, const std::string& what) {
  if (const Kind* kind = find_kind(table, text)) return *kind;
  throw Error("unknown " + what + " '" + text + "' (expected " + names_text(names_of(table)) + ")");
}

template <class Kind>
std::string name_of(const NameTable<Kind>& table, Kind kind) {
  for (const auto& row : table)
    if (row.second == kind) return row.first;
  return "?";
}

}  // namespace

SurrogateOptions user_defaults() {
  SurrogateOptions options;
  options.choose_kernel = true;
  options.nugget = NuggetMode::automatic;
  return options;
}

const std::vector<std::string>& model_names() {
  static const std::vector<std::string> names = names_of(model_table());
  return names;
}

const std::vector<std::string>& kernel_names() {
  static const std::vector<std::string> names = names_of(kernel_table());
  return names;
}

const std::vector<std::string>& trend_names() {
  static const std::vector<std::string> names = names_of(trend_table());
  return names;
}

const std::vector<KernelKind>& kernel_kinds() {
  static const std::vector<KernelKind> kinds = [] {
    std::vector<KernelKind> all;
    for (const auto& row : kernel_table()) all.push_back(row.second);
    return all;
  }();
  return kinds;
}

const std::vector<std::string>& kernel_setting_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> all = kernel_names();
    all.push_back(kAuto);
    return all;
  }();
  return names;
}

const std::vector<std::string>& nugget_setting_names() {
  static const std::vector<std::string> names = names_of(nugget_table());
  return names;
}

std::string names_text(const std::vector<std::string>& names) {
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i)
    text += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  return text;
}

ModelKind parse_model_kind(const std::string& text) {
  return parse(model_table(), text, "surrogate model");
}

KernelKind parse_kernel_kind(const std::string& text) {
  return parse(kernel_table(), text, "kriging kernel");
}

TrendKind parse_trend_kind(const std::string& text) {
  return parse(trend_table(), text, "kriging trend");
}

std::string to_string(ModelKind kind) { return name_of(model_table(), kind); }
std::string to_string(KernelKind kind) { return name_of(kernel_table(), kind); }
std::string to_string(TrendKind kind) { return name_of(trend_table(), kind); }

std::string to_string(NuggetMode mode) {
  return mode == NuggetMode::fixed ? "fixed" : name_of(nugget_table(), mode);
}

void set_kernel_setting(SurrogateOptions& options, const std::string& text) {
  if (text == kAuto) {
    options.choose_kernel = true;
    return;
  }
  if (!find_kind(kernel_table(), text))
    throw Error("unknown kriging kernel '" + text + "' (expected " +
                names_text(kernel_setting_names()) + ")");
  options.kernel = parse_kernel_kind(text);
  options.choose_kernel = false;
}

std::string kernel_setting(const SurrogateOptions& options) {
  return options.choose_kernel ? kAuto : to_string(options.kernel);
}

void set_nugget_setting(SurrogateOptions& options, const std::string& text) {
  if (const NuggetMode* mode = find_kind(nugget_table(), text)) {
    options.nugget = *mode;
    options.nugget_value = 0.0;
    return;
  }
  const auto value = parse_finite_number(text);
  if (!value) {
    std::vector<std::string> expected = nugget_setting_names();
    expected.push_back("a number (a fixed nugget)");
    throw Error("unknown nugget setting '" + text + "' (expected " + names_text(expected) + ")");
  }
  SurrogateOptions fixed = options;
  fixed.nugget = NuggetMode::fixed;
  fixed.nugget_value = *value;
  validate(fixed);
  options = fixed;
}

std::string nugget_setting(const SurrogateOptions& options) {
  return options.nugget == NuggetMode::fixed ? format_round_trip(options.nugget_value)
                                             : to_string(options.nugget);
}

void validate(const SurrogateOptions& options) {
  if (options.nugget == NuggetMode::fixed &&
      !(std::isfinite(options.nugget_value) && options.nugget_value >= 0.0))
    throw Error("the fixed nugget must be a finite number >= 0, got " +
                format_compact(options.nugget_value));
}

}  // namespace pantopt::surrogate
