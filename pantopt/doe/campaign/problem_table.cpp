#include "pantopt/doe/campaign/detail/campaign_tables.hpp"

#include <algorithm>

#include "pantopt/core/error.hpp"
#include "pantopt/core/number_text.hpp"

namespace pantopt::doe::campaign_file {

const std::vector<std::string>& problem_table_keys() {
  static const std::vector<std::string> keys = {"angle_deg",       "directions", "speed_kmh",
                                                "static_uplift_N", "window",     "window_N",
                                                "window_lower_N"};
  return keys;
}

namespace {

void read_window(const TomlTable& t, ProblemSpec& problem) {
  const bool fixed = t.has("window_N");
  const bool named = t.has("window");
  if (fixed && named)
    t.fail_at("window", "give either window_N = [min, max] or window = \"en50367-ac\", not both");
  if (!fixed && !named)
    t.fail(t.where(),
           "missing required key 'window_N' (the contact-force window [min, max] in N) or "
           "'window' (\"en50367-ac\")");
  if (t.has("window_lower_N") && fixed)
    t.fail_at("window_lower_N",
              "window_lower_N goes with window = \"en50367-ac\"; window_N "
              "already gives the lower limit");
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
    if (!(problem.speeds_kmh[i] > 0.0))
      t.fail_at("speed_kmh",
                "speed_kmh must be positive, got " + format_compact(problem.speeds_kmh[i]));
    for (std::size_t j = 0; j < i; ++j)
      if (problem.speeds_kmh[j] == problem.speeds_kmh[i])
        t.fail_at("speed_kmh",
                  "speed_kmh: " + format_compact(problem.speeds_kmh[i]) + " is given twice");
  }

  t.require("static_uplift_N", "the static contact force in N");
  problem.static_uplift_N = *t.number("static_uplift_N");
  read_window(t, problem);
}

}  // namespace pantopt::doe::campaign_file
