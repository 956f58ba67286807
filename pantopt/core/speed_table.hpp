// Speed tables: what the contact window's and the static uplift's tables over speed share (rows
// ascending in speed_kmh, linear interpolation between rows, the nearest row held outside), and
// the splitting of the list texts the command line gives them ("200=110:160,400=110:180").
//
// Example:
//   struct Row { double speed_kmh; double value; };
//   const std::vector<Row> rows = {{200.0, 70.0}, {300.0, 80.0}};
//   SpeedBracket b = bracket_speed(rows, 250.0);  // lower 0, upper 1, t 0.5
//   double value = rows[b.lower].value + b.t * (rows[b.upper].value - rows[b.lower].value);
//   std::vector<std::string> parts = split_list("200=70,350=80", ',');  // {"200=70", "350=80"}
#pragma once

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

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

// The parts of `text` between separators, empty parts kept ("a,,b" -> "a", "", "b").
std::vector<std::string> split_list(const std::string& text, char separator);

}  // namespace pantopt
