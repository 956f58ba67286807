// ContactWindow: the admissible mean contact force (static + aerodynamic uplift) at a speed.
//
// Two kinds:
//  - fixed(min_N, max_N): the same limits at every speed (the paper: 110-180 N at 350 km/h);
//  - en50367_ac(lower_N): EN 50367 / TSI ENE rule for AC lines, upper limit
//    0.00047 v^2 + 90 N up to 200 km/h and 0.00097 v^2 + 70 N above (v in km/h), lower limit a
//    fixed parameter. The rule is published up to 320 km/h: above that, limits_at() flags the
//    result as extrapolated.
//
// Example:
//   ContactWindow w = ContactWindow::parse("110:180");      // or "en50367-ac"
//   WindowLimits l = w.limits_at(350.0);                    // l.min_N, l.max_N, l.extrapolated
#pragma once

#include <string>

#include "pantopt/core/paper_case.hpp"

namespace pantopt {

struct WindowLimits {
  double min_N = 0.0;
  double max_N = 0.0;
  bool extrapolated = false;
};

class ContactWindow {
 public:
  enum class Kind { fixed, en50367_ac };

  static constexpr double kDefaultLowerN = paper_case::kWindowMinN;
  static constexpr double kRulePublishedUpToKmh = 320.0;

  static ContactWindow fixed(double min_N, double max_N);
  static ContactWindow en50367_ac(double lower_N = kDefaultLowerN);
  // The paper's window: fixed 110-180 N.
  static ContactWindow paper_default() {
    return fixed(paper_case::kWindowMinN, paper_case::kWindowMaxN);
  }

  // "MIN:MAX" (N), "en50367-ac" or "en50367-ac:LOWER". Throws pantopt::Error naming the text.
  static ContactWindow parse(const std::string& text);

  WindowLimits limits_at(double speed_kmh) const;
  Kind kind() const { return kind_; }
  std::string describe() const;  // "fixed 110-180 N" / "EN 50367 AC rule, lower 110 N"

 private:
  ContactWindow(Kind kind, double min_N, double max_N)
      : kind_(kind), min_N_(min_N), max_N_(max_N) {}
  Kind kind_;
  double min_N_;
  double max_N_;  // unused by the rule
};

}  // namespace pantopt
