#include "pantopt/core/contact_window.hpp"

#include <cmath>
#include <cstddef>
#include <utility>

#include "pantopt/core/error.hpp"
#include "pantopt/core/number_text.hpp"
#include "pantopt/core/speed_table.hpp"

namespace pantopt {
namespace {

const char* const kExpected =
    "expected MIN:MAX in N (e.g. 110:180), en50367-ac[:LOWER] or a table over speed "
    "SPEED=MIN:MAX,SPEED=MIN:MAX,... in km/h and N (e.g. 200=110:160,400=110:180)";

double parse_number(const std::string& text, const std::string& whole) {
  const auto value = parse_finite_number(text);
  if (!value) throw Error("contact window '" + whole + "': '" + text + "' is not a number");
  return *value;
}

// The one rule for a window's limits: empty when they keep it, else which part they break.
std::string limits_problem(double min_N, double max_N) {
  if (!(std::abs(min_N) <= ContactWindow::kMaxAbsLimitN &&
        std::abs(max_N) <= ContactWindow::kMaxAbsLimitN))
    return "each limit must be a number within +/-" + format_compact(ContactWindow::kMaxAbsLimitN) +
           " N";
  if (!(min_N < max_N)) return "the minimum must be below the maximum";
  return "";
}

// The table rule, in messages named `what` ("contact window table" or the text parsed).
void check_table(const std::vector<WindowTableRow>& rows, const std::string& what) {
  if (rows.empty()) throw Error(what + ": it needs at least one row");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const WindowTableRow& r = rows[i];
    const std::string row = what + ": row " + std::to_string(i + 1) + " (" +
                            format_compact(r.speed_kmh) + " km/h, " + format_compact(r.min_N) +
                            ":" + format_compact(r.max_N) + " N): ";
    check_row_speed(rows, i, row);
    const std::string problem = limits_problem(r.min_N, r.max_N);
    if (!problem.empty()) throw Error(row + problem);
  }
}

ContactWindow parse_table(const std::string& text) {
  std::vector<WindowTableRow> rows;
  for (const std::string& row : split_list(text, ',')) {
    const auto equals = row.find('=');
    const auto colon = row.find(':', equals == std::string::npos ? 0 : equals + 1);
    if (equals == std::string::npos || colon == std::string::npos)
      throw Error("contact window '" + text + "': row '" + row + "' is not SPEED=MIN:MAX; " +
                  kExpected);
    rows.push_back({parse_number(row.substr(0, equals), text),
                    parse_number(row.substr(equals + 1, colon - equals - 1), text),
                    parse_number(row.substr(colon + 1), text)});
  }
  check_table(rows, "contact window '" + text + "'");
  return ContactWindow::table(std::move(rows));
}

}  // namespace

ContactWindow ContactWindow::fixed(double min_N, double max_N) {
  const std::string problem = limits_problem(min_N, max_N);
  if (!problem.empty())
    throw Error("contact window " + format_compact(min_N) + ":" + format_compact(max_N) +
                " N: " + problem);
  return ContactWindow(Kind::fixed, min_N, max_N);
}

ContactWindow ContactWindow::en50367_ac(double lower_N) {
  if (!(lower_N >= 0.0 && lower_N <= kMaxAbsLimitN))
    throw Error("contact window en50367-ac: lower limit " + format_compact(lower_N) +
                " N must be a number from 0 to " + format_compact(kMaxAbsLimitN));
  return ContactWindow(Kind::en50367_ac, lower_N, 0.0);
}

ContactWindow ContactWindow::table(std::vector<WindowTableRow> rows) {
  check_table(rows, "contact window table");
  return ContactWindow(Kind::table, 0.0, 0.0, std::move(rows));
}

ContactWindow ContactWindow::parse(const std::string& text) {
  const std::string rule = "en50367-ac";
  if (text.compare(0, rule.size(), rule) == 0) {
    if (text.size() == rule.size()) return en50367_ac();
    if (text[rule.size()] == ':')
      return en50367_ac(parse_number(text.substr(rule.size() + 1), text));
  }
  if (text.find('=') != std::string::npos) return parse_table(text);
  const auto colon = text.find(':');
  if (colon == std::string::npos) throw Error("contact window '" + text + "': " + kExpected);
  return fixed(parse_number(text.substr(0, colon), text),
               parse_number(text.substr(colon + 1), text));
}

WindowLimits ContactWindow::limits_at(double speed_kmh) const {
  switch (kind_) {
    case Kind::fixed:
      return {min_N_, max_N_, false};
    case Kind::en50367_ac: {
      const double v2 = speed_kmh * speed_kmh;
      const double upper = speed_kmh <= 200.0 ? 0.00047 * v2 + 90.0 : 0.00097 * v2 + 70.0;
      return {min_N_, upper, speed_kmh > kRulePublishedUpToKmh};
    }
    case Kind::table:
      break;
  }
  const SpeedBracket at = bracket_speed(rows_, speed_kmh);
  const WindowTableRow& a = rows_[at.lower];
  const WindowTableRow& b = rows_[at.upper];
  return {a.min_N + at.t * (b.min_N - a.min_N), a.max_N + at.t * (b.max_N - a.max_N), at.outside};
}

std::string ContactWindow::describe() const {
  switch (kind_) {
    case Kind::fixed:
      return "fixed " + format_compact(min_N_) + "-" + format_compact(max_N_) + " N";
    case Kind::en50367_ac:
      return "EN 50367 AC rule, lower " + format_compact(min_N_) + " N";
    case Kind::table:
      break;
  }
  return describe_speed_table(
      rows_,
      [](const WindowTableRow& r) {
        return format_compact(r.min_N) + ":" + format_compact(r.max_N);
      },
      "N");
}

std::string to_string(ContactWindow::Kind kind) {
  switch (kind) {
    case ContactWindow::Kind::fixed:
      return "fixed";
    case ContactWindow::Kind::en50367_ac:
      return "en50367-ac";
    case ContactWindow::Kind::table:
      break;
  }
  return "table";
}

}  // namespace pantopt
