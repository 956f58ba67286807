// Speed tables: what the contact window's and the static uplift's tables over speed share: the
// rule for the rows' speeds (finite, >= 0, strictly ascending), linear interpolation between rows
// with the nearest row held outside, their description, and the splitting of the list texts the
// command line gives them ("200=110:160,400=110:180"), and the grids of values it gives as
// MIN:MAX:STEP or a list (sweep's --speeds, predict's --angles: parse_number_list()).
//
// Example:
//   struct Row { double speed_kmh; double value; };
//   const std::vector<Row> rows = {{200.0, 70.0}, {300.0, 80.0}};
//   SpeedBracket b = bracket_speed(rows, 250.0);  // lower 0, upper 1, t 0.5
//   double value = rows[b.lower].value + b.t * (rows[b.upper].value - rows[b.lower].value);
//   std::vector<std::string> parts = split_list("200=70,350=80", ',');  // {"200=70", "350=80"}
//   std::vector<double> grid = parse_number_list("-1:1:0.5", 1000, "angles");  // -1 .. 1, 5 values
#pragma once

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "pantopt/core/error.hpp"
#include "pantopt/core/number_text.hpp"

namespace pantopt {

// Where speed_kmh falls among rows (at least one) ascending in their member speed_kmh: the rows to
// interpolate between, value = row[lower] + t (row[upper] - row[lower]); outside the table the
// nearest row is held (lower == upper, t = 0) and `outside` is true.
struct SpeedBracket {
  std::size_t lower = 0;
  std::size_t upper = 0;
  double t = 0.0;
  bool outside = false;
};

template <class Row>
SpeedBracket bracket_speed(const std::vector<Row>& rows, double speed_kmh) {
  const std::size_t last = rows.size() - 1;
  if (std::isnan(speed_kmh)) return {0, 0, 0.0, true};
  if (speed_kmh <= rows.front().speed_kmh) return {0, 0, 0.0, speed_kmh < rows.front().speed_kmh};
  if (speed_kmh >= rows.back().speed_kmh)
    return {last, last, 0.0, speed_kmh > rows.back().speed_kmh};
  std::size_t i = 1;
  while (rows[i].speed_kmh < speed_kmh) ++i;
  const double t =
      (speed_kmh - rows[i - 1].speed_kmh) / (rows[i].speed_kmh - rows[i - 1].speed_kmh);
  return {i - 1, i, t, false};
}

// The speed rule of row i (finite, >= 0, above the row before): throws pantopt::Error
// `row_text` + the broken rule.
template <class Row>
void check_row_speed(const std::vector<Row>& rows, std::size_t i, const std::string& row_text) {
  const double v = rows[i].speed_kmh;
  if (!std::isfinite(v) || v < 0.0)
    throw Error(row_text + "the speed must be a finite number >= 0");
  if (i > 0 && !(v > rows[i - 1].speed_kmh))
    throw Error(row_text + "speeds must be strictly ascending (the row before is at " +
                format_compact(rows[i - 1].speed_kmh) + " km/h)");
}

// "table over 200-400 km/h, 3 rows (200=<value 0>, ...)", value_text(row) giving each row's
// value, `unit` appended ("table at 300 km/h, 1 row (...)" for one row).
template <class Row, class ValueText>
std::string describe_speed_table(const std::vector<Row>& rows, const ValueText& value_text,
                                 const std::string& unit) {
  std::string text = "table ";
  text += rows.size() == 1 ? "at " + format_compact(rows.front().speed_kmh)
                           : "over " + format_compact(rows.front().speed_kmh) + "-" +
                                 format_compact(rows.back().speed_kmh);
  text += " km/h, " + std::to_string(rows.size()) + (rows.size() == 1 ? " row (" : " rows (");
  for (std::size_t i = 0; i < rows.size(); ++i)
    text += (i ? ", " : "") + format_compact(rows[i].speed_kmh) + "=" + value_text(rows[i]);
  return text + " " + unit + ")";
}

// The parts of `text` between separators, empty parts kept ("a,,b" -> "a", "", "b").
std::vector<std::string> split_list(const std::string& text, char separator);

// The values of "MIN:MAX:STEP" (MIN, MIN + STEP, ..., MAX included when the steps reach it within
// 1e-9 of a step) or of a list "V1,V2,...", at most max_count of them. Throws pantopt::Error with
// the reason alone ("not three numbers", "'x' is not a number", "MAX must be >= MIN", "STEP must
// be > 0", "more than 1000 <what>"), for the caller to prefix with its option and text.
std::vector<double> parse_number_list(const std::string& text, std::size_t max_count,
                                      const std::string& what);

}  // namespace pantopt
