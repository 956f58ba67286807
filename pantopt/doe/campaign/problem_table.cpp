#include "pantopt/doe/campaign/detail/campaign_tables.hpp"

#include <algorithm>
#include <cstddef>
#include <utility>

#include "pantopt/core/design_point.hpp"
#include "pantopt/core/error.hpp"
#include "pantopt/core/number_text.hpp"
#include "pantopt/core/speed.hpp"
#include "pantopt/doe/speed_noise.hpp"
#include "pantopt/pantograph/baffle_aero.hpp"

namespace pantopt::doe::campaign_file {

const std::vector<std::string>& problem_table_keys() {
  static const std::vector<std::string> keys = {
      "air_density_kg_m3", "angle_deg", "directions", "noise_over_speed", "speed_kmh",
      "static_uplift_N",   "window",    "window_N",   "window_lower_N",   "window_table"};
  return keys;
}

namespace {

// A table over speed: an array of rows, each an array of `width` numbers; each row's node is kept
// for the line of its errors.
struct TableRow {
  std::vector<double> values;
  const toml::node* node;
};

std::vector<TableRow> table_rows(const TomlTable& t, const std::string& key, std::size_t width,
                                 const std::string& expected) {
  const std::string shape = expected.substr(expected.find('['));  // "[speed_kmh, ...]"
  std::vector<TableRow> rows;
  for (const toml::node& element : t.array(key, expected)) {
    const std::string which = key + " row " + std::to_string(rows.size() + 1);
    const auto* row = element.as_array();
    if (!row)
      t.fail(element.source(),
             which + " must be an array " + shape + ", got " + type_name(element));
    TableRow read{{}, &element};
    for (const toml::node& value : *row) {
      if (!value.is_number())
        t.fail(value.source(),
               which + " must be numbers, got an element that is " + type_name(value));
      read.values.push_back(t.as_number(value, which));
    }
    if (read.values.size() != width)
      t.fail(element.source(), which + " must be " + std::to_string(width) + " numbers " + shape +
                                   ", got " + std::to_string(read.values.size()));
    rows.push_back(std::move(read));
  }
  if (rows.empty()) t.fail_at(key, key + " must not be an empty array");
  return rows;
}

// Builds the core type from the first 1, 2, ... rows, so that the row breaking its rule (the one
// place the rule is written) names its own line.
template <class Row, class Build>
auto checked_table(const TomlTable& t, const std::string& key, const std::vector<TableRow>& rows,
                   const std::vector<Row>& values, const Build& build) {
  std::vector<Row> head;
  for (std::size_t i = 0; i < values.size(); ++i) {
    head.push_back(values[i]);
    try {
      if (i + 1 == values.size()) return build(head);
      build(head);
    } catch (const Error& e) {
      t.fail(rows[i].node->source(), key + ": " + e.what());
    }
  }
  return build(head);  // not reached: rows is not empty
}

void read_window(const TomlTable& t, ProblemSpec& problem) {
  const bool fixed = t.has("window_N");
  const bool named = t.has("window");
  const bool table = t.has("window_table");
  if (fixed + named + table > 1)
    t.fail_at(table ? "window_table" : "window",
              "give one of window_N = [min, max], window = \"en50367-ac\" and window_table = "
              "[[speed_kmh, min_N, max_N], ...], not several");
  if (!fixed && !named && !table)
    t.fail(t.where(),
           "missing required key 'window_N' (the contact-force window [min, max] in N), "
           "'window' (\"en50367-ac\") or 'window_table' ([[speed_kmh, min_N, max_N], ...])");
  if (t.has("window_lower_N") && !named)
    t.fail_at("window_lower_N", std::string("window_lower_N goes with window = \"en50367-ac\"; ") +
                                    (fixed ? "window_N" : "window_table") +
                                    " already gives the lower limit");
  // Only ContactWindow's own errors get the key and line here; the table reads report theirs.
  const auto make = [&](const char* key, const auto& build) {
    try {
      problem.window = build();
    } catch (const Error& e) {
      t.fail_at(key, e.what());
    }
  };
  if (fixed) {
    const std::string expected = "an array of two numbers [min, max] in N";
    const std::vector<double> limits = t.numbers("window_N", expected);
    if (limits.size() != 2)
      t.fail_at("window_N", "window_N must be " + expected + ", got " +
                                std::to_string(limits.size()) + " numbers");
    make("window_N", [&] { return ContactWindow::fixed(limits[0], limits[1]); });
    return;
  }
  if (table) {
    const auto rows =
        table_rows(t, "window_table", 3, "an array of rows [speed_kmh, min_N, max_N]");
    std::vector<WindowTableRow> values;
    for (const auto& row : rows) values.push_back({row.values[0], row.values[1], row.values[2]});
    problem.window = checked_table(t, "window_table", rows, values,
                                   [](const auto& head) { return ContactWindow::table(head); });
    return;
  }
  const std::string rule = *t.string("window");
  if (t.has("window_lower_N")) {
    if (rule != "en50367-ac")
      t.fail_at("window_lower_N", "window_lower_N goes with window = \"en50367-ac\" only");
    const double lower_N = *t.number("window_lower_N");
    make("window_lower_N", [&] { return ContactWindow::en50367_ac(lower_N); });
  } else {
    make("window", [&] { return ContactWindow::parse(rule); });
  }
}

// static_uplift_N = 80 or [[speed_kmh, N], ...]; the values' rule is StaticUplift's.
void read_static_uplift(const TomlTable& t, ProblemSpec& problem) {
  const std::string key = "static_uplift_N";
  t.require(key, "the static contact force in N");
  const toml::node& node = *t.node(key);
  if (node.is_array()) {
    const auto rows = table_rows(t, key, 2, "a number or an array of rows [speed_kmh, N]");
    std::vector<StaticUpliftRow> values;
    for (const auto& row : rows) values.push_back({row.values[0], row.values[1]});
    problem.static_uplift = checked_table(
        t, key, rows, values, [](const auto& head) { return StaticUplift::table(head); });
    return;
  }
  if (!node.is_number())
    t.fail_at(key,
              key + " must be a number or an array of rows [speed_kmh, N], got " + type_name(node));
  const double uplift_N = t.as_number(node, key);
  try {
    problem.static_uplift = StaticUplift::constant(uplift_N);
  } catch (const Error& e) {
    t.fail_at(key, key + ": " + e.what());
  }
}

}  // namespace

void read_problem_table(const TomlTable& t, ProblemSpec& problem) {
  t.check_keys(problem_table_keys());
  t.require("angle_deg", "the baffle angle range [min, max] in degrees");
  const std::string bounds = "an array of two numbers [min, max]";
  const std::vector<double> angles = t.numbers("angle_deg", bounds);
  if (angles.size() != 2)
    t.fail_at("angle_deg", "angle_deg must be " + bounds + ", got " +
                               std::to_string(angles.size()) + " numbers");
  if (!(angles[0] < angles[1]))
    t.fail_at("angle_deg", "angle_deg [min, max]: min " + format_compact(angles[0]) +
                               " must be below max " + format_compact(angles[1]));
  for (const double angle : angles) {
    const std::string out_of_range = angle_out_of_range(angle);
    if (!out_of_range.empty()) t.fail_at("angle_deg", "angle_deg " + out_of_range);
  }
  problem.angle_min_deg = angles[0];
  problem.angle_max_deg = angles[1];

  if (t.has("directions")) {
    problem.directions.clear();
    const std::string expected = "an array of direction names (\"downstream\", \"upstream\")";
    for (const toml::node& element : t.array("directions", expected)) {
      const auto* s = element.as_string();
      if (!s)
        t.fail(element.source(),
               "directions must be " + expected + ", got an element that is " + type_name(element));
      Direction d{};
      try {
        d = parse_direction(s->get());
      } catch (const Error& e) {
        t.fail(element.source(), std::string("directions: ") + e.what());
      }
      if (std::find(problem.directions.begin(), problem.directions.end(), d) !=
          problem.directions.end())
        t.fail(element.source(), "directions: " + to_string(d) + " is given twice");
      problem.directions.push_back(d);
    }
    if (problem.directions.empty()) t.fail_at("directions", "directions must not be empty");
    if (problem.directions.size() != kDirections.size())
      t.fail_at("directions",
                "directions: equalising the uplift needs both running directions (\"downstream\", "
                "\"upstream\"), got only " +
                    to_string(problem.directions.front()));
  }

  t.require("speed_kmh", "the train speed in km/h, a number or an array of numbers");
  const toml::node& speed = *t.node("speed_kmh");
  if (speed.is_array())
    problem.speeds_kmh = t.numbers("speed_kmh", "a number or an array of numbers (km/h)");
  else if (speed.is_number())
    problem.speeds_kmh = {t.as_number(speed, "speed_kmh")};
  else
    t.fail_at("speed_kmh",
              "speed_kmh must be a number or an array of numbers (km/h), got " + type_name(speed));
  if (problem.speeds_kmh.empty()) t.fail_at("speed_kmh", "speed_kmh must not be an empty array");
  for (std::size_t i = 0; i < problem.speeds_kmh.size(); ++i) {
    const std::string out_of_range = speed_out_of_range(problem.speeds_kmh[i]);
    if (!out_of_range.empty()) t.fail_at("speed_kmh", "speed_kmh " + out_of_range);
    for (std::size_t j = 0; j < i; ++j)
      if (problem.speeds_kmh[j] == problem.speeds_kmh[i])
        t.fail_at("speed_kmh",
                  "speed_kmh: " + format_compact(problem.speeds_kmh[i]) + " is given twice");
      else if (same_speed(problem.speeds_kmh[j], problem.speeds_kmh[i]))
        t.fail_at("speed_kmh", "speed_kmh: " + format_round_trip(problem.speeds_kmh[j]) + " and " +
                                   format_round_trip(problem.speeds_kmh[i]) +
                                   " are one speed (the store tells speeds apart to 1e-6 km/h)");
  }

  read_static_uplift(t, problem);
  read_window(t, problem);

  if (t.has("air_density_kg_m3")) {
    const double rho = *t.number("air_density_kg_m3");
    if (!(rho >= pantograph::kMinAirDensity_kg_m3 && rho <= pantograph::kMaxAirDensity_kg_m3))
      t.fail_at("air_density_kg_m3", "air_density_kg_m3 must be from " +
                                         format_compact(pantograph::kMinAirDensity_kg_m3) + " to " +
                                         format_compact(pantograph::kMaxAirDensity_kg_m3) +
                                         " (kg/m^3), got " + format_compact(rho));
    problem.air_density_kg_m3 = rho;
  }
  if (auto noise = t.choice("noise_over_speed", speed_noise_names()))
    problem.noise_over_speed = parse_speed_noise(*noise);
}

}  // namespace pantopt::doe::campaign_file
