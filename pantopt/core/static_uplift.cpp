#include "pantopt/core/static_uplift.hpp"

#include <cmath>
#include <cstddef>

#include "pantopt/core/error.hpp"
#include "pantopt/core/number_text.hpp"
#include "pantopt/core/speed_table.hpp"

namespace pantopt {
namespace {

const std::string kExpected = "expected a number of N from 0 to " +
                              format_compact(kMaxStaticUpliftN) +
                              " (e.g. 80) or a table over speed SPEED=N,SPEED=N,... in km/h and "
                              "N (e.g. 200=70,350=80)";

// The one rule for a static uplift value; `row` (when given) names the table row.
void check_value(double uplift_N, const std::string& row = "") {
  if (std::isfinite(uplift_N) && uplift_N >= 0.0 && uplift_N <= kMaxStaticUpliftN) return;
  const std::string rule = "a finite number from 0 to " + format_compact(kMaxStaticUpliftN) + " N";
  if (row.empty()) throw Error("static uplift " + format_compact(uplift_N) + " N must be " + rule);
  throw Error(row + "the static uplift must be " + rule);
}

void check_table(const std::vector<StaticUpliftRow>& rows, const std::string& what) {
  if (rows.empty()) throw Error(what + ": it needs at least one row");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const StaticUpliftRow& r = rows[i];
    const std::string row = what + ": row " + std::to_string(i + 1) + " (" +
                            format_compact(r.speed_kmh) + " km/h, " + format_compact(r.uplift_N) +
                            " N): ";
    check_row_speed(rows, i, row);
    check_value(r.uplift_N, row);
  }
}

}  // namespace

StaticUplift StaticUplift::constant(double uplift_N) {
  check_value(uplift_N);
  return StaticUplift(uplift_N, {});
}

StaticUplift StaticUplift::table(std::vector<StaticUpliftRow> rows) {
  check_table(rows, "static uplift table");
  return StaticUplift(0.0, std::move(rows));
}

StaticUplift StaticUplift::parse(const std::string& text) {
  const std::string what = "static uplift '" + text + "'";
  const auto number = [&](const std::string& part) {
    const auto value = parse_finite_number(part);
    if (!value) throw Error(what + ": '" + part + "' is not a number; " + kExpected);
    return *value;
  };
  if (text.find('=') == std::string::npos) {
    return constant(number(text));
  }
  std::vector<StaticUpliftRow> rows;
  for (const std::string& row : split_list(text, ',')) {
    const auto equals = row.find('=');
    if (equals == std::string::npos)
      throw Error(what + ": row '" + row + "' is not SPEED=N; " + kExpected);
    rows.push_back({number(row.substr(0, equals)), number(row.substr(equals + 1))});
  }
  check_table(rows, what);
  return table(std::move(rows));
}

double StaticUplift::at(double speed_kmh) const {
  if (rows_.empty()) return uplift_N_;
  const SpeedBracket at = bracket_speed(rows_, speed_kmh);
  const StaticUpliftRow& a = rows_[at.lower];
  const StaticUpliftRow& b = rows_[at.upper];
  return a.uplift_N + at.t * (b.uplift_N - a.uplift_N);
}

bool StaticUplift::extrapolates(double speed_kmh) const {
  return !rows_.empty() && bracket_speed(rows_, speed_kmh).outside;
}

std::string StaticUplift::describe() const {
  if (rows_.empty()) return format_compact(uplift_N_) + " N";
  return describe_speed_table(
      rows_, [](const StaticUpliftRow& r) { return format_compact(r.uplift_N); }, "N");
}

}  // namespace pantopt
