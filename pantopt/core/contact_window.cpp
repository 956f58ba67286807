#include "pantopt/core/contact_window.hpp"

#include <cmath>
#include <cstdio>

#include "pantopt/core/error.hpp"
#include "pantopt/core/number_text.hpp"

namespace pantopt {
namespace {

double parse_number(const std::string& text, const std::string& whole) {
  const auto value = parse_finite_number(text);
  if (!value) throw Error("contact window '" + whole + "': '" + text + "' is not a number");
  return *value;
}

}  // namespace

ContactWindow ContactWindow::fixed(double min_N, double max_N) {
  if (!std::isfinite(min_N) || !std::isfinite(max_N) || !(min_N < max_N))
    throw Error("contact window " + format_compact(min_N) + ":" + format_compact(max_N) +
                " N: the minimum must be below the maximum");
  return ContactWindow(Kind::fixed, min_N, max_N);
}

ContactWindow ContactWindow::en50367_ac(double lower_N) {
  if (!std::isfinite(lower_N) || lower_N < 0.0)
    throw Error("contact window en50367-ac: lower limit " + format_compact(lower_N) +
                " N must be a non-negative number");
  return ContactWindow(Kind::en50367_ac, lower_N, 0.0);
}

ContactWindow ContactWindow::parse(const std::string& text) {
  const std::string rule = "en50367-ac";
  if (text.compare(0, rule.size(), rule) == 0) {
    if (text.size() == rule.size()) return en50367_ac();
    if (text[rule.size()] == ':')
      return en50367_ac(parse_number(text.substr(rule.size() + 1), text));
  }
  const auto colon = text.find(':');
  if (colon == std::string::npos)
    throw Error("contact window '" + text +
                "': expected MIN:MAX in N (e.g. 110:180) or en50367-ac[:LOWER]");
  return fixed(parse_number(text.substr(0, colon), text),
               parse_number(text.substr(colon + 1), text));
}

WindowLimits ContactWindow::limits_at(double speed_kmh) const {
  if (kind_ == Kind::fixed) return {min_N_, max_N_, false};
  const double v2 = speed_kmh * speed_kmh;
  const double upper = speed_kmh <= 200.0 ? 0.00047 * v2 + 90.0 : 0.00097 * v2 + 70.0;
  return {min_N_, upper, speed_kmh > kRulePublishedUpToKmh};
}

std::string ContactWindow::describe() const {
  if (kind_ == Kind::fixed)
    return "fixed " + format_compact(min_N_) + "-" + format_compact(max_N_) + " N";
  return "EN 50367 AC rule, lower " + format_compact(min_N_) + " N";
}

}  // namespace pantopt
