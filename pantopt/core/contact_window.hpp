// ContactWindow: the admissible mean contact force (static + aerodynamic uplift) at a speed.
//
// Three kinds:
//  - fixed(min_N, max_N): the same limits at every speed (the paper: 110-180 N at 350 km/h);
//  - en50367_ac(lower_N): EN 50367 / TSI ENE rule for AC lines, upper limit
//    0.00047 v^2 + 90 N up to 200 km/h and 0.00097 v^2 + 70 N above (v in km/h), lower limit a
//    fixed parameter. The rule is published up to 320 km/h: above that, limits_at() flags the
//    result as extrapolated;
//  - table(rows): the user's limits over speed, rows (speed_kmh, min_N, max_N) with strictly
//    ascending speeds and min < max in each row, linearly interpolated between rows; outside the
//    table's speeds the nearest row's limits are held and limits_at() flags them as extrapolated.
//
// Example:
//   ContactWindow w = ContactWindow::parse("110:180");      // or "en50367-ac"
//   WindowLimits l = w.limits_at(350.0);                    // l.min_N, l.max_N, l.extrapolated
//   ContactWindow t = ContactWindow::parse("200=110:160,400=110:180");
//   double upper_N = t.limits_at(300.0).max_N;              // 170 N, halfway
//   std::string kind = to_string(t.kind());                 // "table"
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "pantopt/core/paper_case.hpp"

namespace pantopt {

struct WindowLimits {
  double min_N = 0.0;
  double max_N = 0.0;
  bool extrapolated = false;
};

// One row of a window table over speed.
struct WindowTableRow {
  double speed_kmh = 0.0;
  double min_N = 0.0;
  double max_N = 0.0;
};

class ContactWindow {
 public:
  enum class Kind { fixed, en50367_ac, table };

  static constexpr double kDefaultLowerN = paper_case::kWindowMinN;
  static constexpr double kRulePublishedUpToKmh = 320.0;
  // Every limit (fixed, a table's, the rule's lower one) lies within +/- this, N: a hundred times
  // any pantograph's contact force, and far from the largest double, which left the solver no
  // finite room.
  static constexpr double kMaxAbsLimitN = 10000.0;

  static ContactWindow fixed(double min_N, double max_N);
  static ContactWindow en50367_ac(double lower_N = kDefaultLowerN);
  // At least one row; speeds finite, >= 0 and strictly ascending; limits within
  // +/-kMaxAbsLimitN, min < max.
  // Throws pantopt::Error naming the row (1-based) otherwise.
  static ContactWindow table(std::vector<WindowTableRow> rows);
  // The paper's window: fixed 110-180 N.
  static ContactWindow paper_default() {
    return fixed(paper_case::kWindowMinN, paper_case::kWindowMaxN);
  }

  // "MIN:MAX" (N), "en50367-ac", "en50367-ac:LOWER" or a table
  // "SPEED=MIN:MAX,SPEED=MIN:MAX,..." (km/h = N:N, e.g. "200=110:160,400=110:180"). Throws
  // pantopt::Error naming the text and saying what is expected.
  static ContactWindow parse(const std::string& text);

  WindowLimits limits_at(double speed_kmh) const;
  Kind kind() const { return kind_; }
  const std::vector<WindowTableRow>& rows() const { return rows_; }  // kind table only
  // "fixed 110-180 N" / "EN 50367 AC rule, lower 110 N" /
  // "table over 200-400 km/h, 3 rows (200=110:160, 300=110:175, 400=110:180 N)"
  std::string describe() const;

 private:
  ContactWindow(Kind kind, double min_N, double max_N, std::vector<WindowTableRow> rows = {})
      : kind_(kind), min_N_(min_N), max_N_(max_N), rows_(std::move(rows)) {}
  Kind kind_;
  double min_N_;                      // fixed, en50367_ac
  double max_N_;                      // fixed
  std::vector<WindowTableRow> rows_;  // table
};

// "fixed" | "en50367-ac" | "table"
std::string to_string(ContactWindow::Kind kind);

}  // namespace pantopt
