// StaticUplift: the static contact force of the pantograph (N), a constant or a table over speed
// (pneumatic control changes it in service). The contact force is static + aerodynamic uplift.
//
// One rule for its values, here only (campaign files and the command line alike): finite, from 0
// to kMaxStaticUpliftN (1000 N: a pantograph's static force is some 40-120 N, and a force near
// the largest double leaves no window that the contact could be held in). A table has at least
// one row, speeds finite, >= 0 and strictly ascending; at(V) is linearly interpolated between
// rows and the nearest row's value is held outside the table's speeds (extrapolates(V) says so).
//
// Example:
//   StaticUplift plain = StaticUplift::parse("80");         // constant 80 N
//   StaticUplift pneumatic = StaticUplift::parse("200=70,350=80");
//   double at_275_N = pneumatic.at(275.0);                  // 75 N
//   double at_400_N = pneumatic.at(400.0);                  // 80 N, held
//   std::string text = pneumatic.describe();  // "table over 200-350 km/h, 2 rows (...)"
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace pantopt {

inline constexpr double kMaxStaticUpliftN = 1000.0;

struct StaticUpliftRow {
  double speed_kmh = 0.0;
  double uplift_N = 0.0;
};

class StaticUplift {
 public:
  // Throws pantopt::Error unless uplift_N is finite and from 0 to kMaxStaticUpliftN.
  static StaticUplift constant(double uplift_N);
  // Throws pantopt::Error naming the row (1-based) that breaks the rule.
  static StaticUplift table(std::vector<StaticUpliftRow> rows);
  // "80" (N) or "SPEED=N,SPEED=N,..." (km/h = N, e.g. "200=70,350=80"). Throws pantopt::Error
  // naming the text and saying what is expected.
  static StaticUplift parse(const std::string& text);

  double at(double speed_kmh) const;
  // A table and a speed outside its speeds (the nearest row's value is held there).
  bool extrapolates(double speed_kmh) const;
  bool is_constant() const { return rows_.empty(); }
  const std::vector<StaticUpliftRow>& rows() const { return rows_; }  // empty when constant
  // "80 N" / "table over 200-350 km/h, 2 rows (200=70, 350=80 N)"
  std::string describe() const;

 private:
  StaticUplift(double uplift_N, std::vector<StaticUpliftRow> rows)
      : uplift_N_(uplift_N), rows_(std::move(rows)) {}
  double uplift_N_ = 0.0;              // constant
  std::vector<StaticUpliftRow> rows_;  // table
};

}  // namespace pantopt
