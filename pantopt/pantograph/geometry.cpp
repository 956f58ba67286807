#include "pantopt/pantograph/geometry.hpp"

#include <toml++/toml.h>
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <optional>
#include <sstream>

#include "pantopt/core/did_you_mean.hpp"
#include "pantopt/core/error.hpp"
#include "pantopt/core/input_file.hpp"
#include "pantopt/pantograph/data_paths.hpp"

namespace pantopt::pantograph {

std::string to_string(Body body) {
  switch (body) {
    case Body::base:
      return "base";
    case Body::lower_arm:
      return "lower_arm";
    case Body::upper_arm:
      return "upper_arm";
    case Body::lower_link:
      return "lower_link";
    case Body::upper_link:
      return "upper_link";
    case Body::balance_arm:
      return "balance_arm";
    case Body::panhead:
      return "panhead";
  }
  throw Error("unknown pantograph body");
}

namespace {

std::vector<std::string> body_names() {
  std::vector<std::string> names;
  for (Body body : kBodies) names.push_back(to_string(body));
  return names;
}

constexpr double kRadPerDeg = 3.14159265358979323846 / 180.0;

// Reads one geometry file; every message starts with "FILE:LINE:" and names the dotted key.
class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const toml::node& node, const std::string& message) const {
    std::ostringstream text;
    text << path_ << ":" << node.source().begin.line << ": " << message;
    throw Error(text.str());
  }

  const toml::table& table(const toml::table& parent, const std::string& key,
                           const std::string& dotted) const {
    const toml::node* node = parent.get(key);
    if (node == nullptr) fail(parent, "missing table [" + dotted + "]");
    const toml::table* table = node->as_table();
    if (table == nullptr) fail(*node, "key '" + dotted + "' must be a table");
    return *table;
  }

  const toml::node& node(const toml::table& table, const std::string& key,
                         const std::string& where) const {
    const toml::node* node = table.get(key);
    if (node == nullptr) fail(table, "missing key '" + dotted(where, key) + "'");
    return *node;
  }

  double number(const toml::table& table, const std::string& key, const std::string& where) const {
    const toml::node& n = node(table, key, where);
    std::optional<double> value = as_number(n);
    if (!value) fail(n, "key '" + dotted(where, key) + "' must be a number");
    if (!std::isfinite(*value)) fail(n, "key '" + dotted(where, key) + "' must be finite");
    return *value;
  }

  double positive(const toml::table& table, const std::string& key,
                  const std::string& where) const {
    const double value = number(table, key, where);
    if (value <= 0.0) {
      fail(node(table, key, where),
           "key '" + dotted(where, key) + "' must be positive, got " + std::to_string(value));
    }
    return value;
  }

  // [a, b] of two numbers.
  std::pair<double, double> pair(const toml::table& table, const std::string& key,
                                 const std::string& where) const {
    const toml::node& n = node(table, key, where);
    const toml::array* array = n.as_array();
    std::optional<double> a, b;
    if (array != nullptr && array->size() == 2) {
      a = as_number(*array->get(0));
      b = as_number(*array->get(1));
    }
    if (!a || !b || !std::isfinite(*a) || !std::isfinite(*b))
      fail(n, "key '" + dotted(where, key) + "' must be an array of two numbers [x, z]");
    return {*a, *b};
  }

  std::pair<double, double> increasing_pair(const toml::table& table, const std::string& key,
                                            const std::string& where) const {
    const auto [lo, hi] = pair(table, key, where);
    if (!(lo < hi))
      fail(node(table, key, where),
           "key '" + dotted(where, key) + "' must be [min, max] with min < max");
    return {lo, hi};
  }

  Point2 point(const toml::table& table, const std::string& key, const std::string& where) const {
    const auto [x, z] = pair(table, key, where);
    return Point2{x, z};
  }

  std::string string(const toml::table& table, const std::string& key,
                     const std::string& where) const {
    const toml::node& n = node(table, key, where);
    const std::optional<std::string> value = n.value_exact<std::string>();
    if (!value) fail(n, "key '" + dotted(where, key) + "' must be a string");
    return *value;
  }

  Branch branch(const toml::table& table, const std::string& key, const std::string& where) const {
    const std::string text = string(table, key, where);
    if (text == "left") return Branch::left;
    if (text == "right") return Branch::right;
    fail(node(table, key, where),
         "key '" + dotted(where, key) + "' is '" + text + "'; expected \"left\" or \"right\"");
  }

  Body body(const toml::table& table, const std::string& key, const std::string& where) const {
    const std::string text = string(table, key, where);
    try {
      return parse_body(text);
    } catch (const Error& e) {
      fail(node(table, key, where), "key '" + dotted(where, key) + "': " + e.what());
    }
  }

  // Rejects keys a table should not have (usually typos).
  void only(const toml::table& table, const std::string& where,
            std::initializer_list<const char*> allowed) const {
    const std::vector<std::string> names(allowed.begin(), allowed.end());
    for (const auto& [key, value] : table) {
      const std::string name(key.str());
      bool known = false;
      for (const auto& candidate : names) known = known || candidate == name;
      if (!known) fail(value, "unknown key '" + dotted(where, name) + "'" + name_hint(name, names));
    }
  }

 private:
  static std::string dotted(const std::string& where, const std::string& key) {
    return where.empty() ? key : where + "." + key;
  }
  static std::optional<double> as_number(const toml::node& node) {
    if (auto value = node.value_exact<double>()) return *value;
    if (auto value = node.value_exact<int64_t>()) return static_cast<double>(*value);
    return std::nullopt;
  }

  std::string path_;
};

}  // namespace

Body parse_body(const std::string& text) {
  for (Body body : kBodies) {
    if (to_string(body) == text) return body;
  }
  std::string known;
  for (const auto& name : body_names()) known += (known.empty() ? "" : ", ") + name;
  throw Error("unknown pantograph body '" + text + "'" + name_hint(text, body_names()) +
              "; bodies: " + known);
}

const ComponentSpec& PantographGeometry::component(const std::string& component_name) const {
  for (const auto& c : components) {
    if (c.name == component_name) return c;
  }
  std::string known;
  for (const auto& c : components) known += (known.empty() ? "" : ", ") + c.name;
  throw Error("unknown component '" + component_name + "'" +
              name_hint(component_name, component_names()) + "; geometry '" + name + "' (" +
              source + ") has: " + known);
}

double PantographGeometry::body_length_m(Body body) const {
  switch (body) {
    case Body::lower_arm:
      return lower_arm_length_m;
    case Body::upper_arm:
      return upper_arm_length_m;
    case Body::lower_link:
      return lower_link_length_m;
    case Body::upper_link:
      return upper_link_length_m;
    case Body::balance_arm:
      return balance_arm_length_m;
    case Body::base:
    case Body::panhead:
      break;
  }
  throw Error("the " + to_string(body) + " of geometry '" + name +
              "' has no hinge-to-hinge length");
}

std::vector<std::string> PantographGeometry::component_names() const {
  std::vector<std::string> names;
  for (const auto& c : components) names.push_back(c.name);
  return names;
}

PantographGeometry load_geometry(const std::string& path) {
  const std::string text = read_input_file(path, "pantograph geometry");
  toml::table root;
  try {
    root = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    std::ostringstream message;
    message << path << ":" << e.source().begin.line
            << ": cannot read pantograph geometry: " << e.description();
    throw Error(message.str());
  }
  const Reader r(path);
  r.only(root, "",
         {"name", "range", "working", "base", "lower_arm", "upper_arm", "lower_link", "upper_link",
          "balance_arm", "panhead", "components"});
  PantographGeometry g;
  g.source = path;
  g.name = r.string(root, "name", "");

  const toml::table& range = r.table(root, "range", "range");
  r.only(range, "range", {"raising_angle_deg"});
  const auto [angle_min_deg, angle_max_deg] =
      r.increasing_pair(range, "raising_angle_deg", "range");
  g.raising_angle_min_rad = angle_min_deg * kRadPerDeg;
  g.raising_angle_max_rad = angle_max_deg * kRadPerDeg;

  const toml::table& working = r.table(root, "working", "working");
  r.only(working, "working", {"height_m", "range_m", "head_x_drift_bound_m"});
  g.working_height_m = r.positive(working, "height_m", "working");
  std::tie(g.working_range_min_m, g.working_range_max_m) =
      r.increasing_pair(working, "range_m", "working");
  g.head_x_drift_bound_m = r.positive(working, "head_x_drift_bound_m", "working");

  const toml::table& base = r.table(root, "base", "base");
  r.only(base, "base", {"lower_arm_hinge_m", "lower_link_hinge_m"});
  g.lower_arm_hinge = r.point(base, "lower_arm_hinge_m", "base");
  g.lower_link_hinge = r.point(base, "lower_link_hinge_m", "base");

  const toml::table& lower_arm = r.table(root, "lower_arm", "lower_arm");
  r.only(lower_arm, "lower_arm", {"length_m", "upper_link_pin_m"});
  g.lower_arm_length_m = r.positive(lower_arm, "length_m", "lower_arm");
  g.upper_link_pin = r.point(lower_arm, "upper_link_pin_m", "lower_arm");

  const toml::table& upper_arm = r.table(root, "upper_arm", "upper_arm");
  r.only(upper_arm, "upper_arm", {"length_m", "lever_pin_m"});
  g.upper_arm_length_m = r.positive(upper_arm, "length_m", "upper_arm");
  g.lever_pin = r.point(upper_arm, "lever_pin_m", "upper_arm");

  const toml::table& lower_link = r.table(root, "lower_link", "lower_link");
  r.only(lower_link, "lower_link", {"length_m", "branch"});
  g.lower_link_length_m = r.positive(lower_link, "length_m", "lower_link");
  g.lower_link_branch = r.branch(lower_link, "branch", "lower_link");

  const toml::table& upper_link = r.table(root, "upper_link", "upper_link");
  r.only(upper_link, "upper_link", {"length_m", "branch"});
  g.upper_link_length_m = r.positive(upper_link, "length_m", "upper_link");
  g.upper_link_branch = r.branch(upper_link, "branch", "upper_link");

  const toml::table& balance_arm = r.table(root, "balance_arm", "balance_arm");
  r.only(balance_arm, "balance_arm", {"length_m", "head_support_m"});
  g.balance_arm_length_m = r.positive(balance_arm, "length_m", "balance_arm");
  g.head_support = r.point(balance_arm, "head_support_m", "balance_arm");

  const toml::table& panhead = r.table(root, "panhead", "panhead");
  r.only(panhead, "panhead", {"support_below_contact_m"});
  g.support_below_contact_m = r.positive(panhead, "support_below_contact_m", "panhead");

  const toml::table& components = r.table(root, "components", "components");
  // toml++ keeps keys sorted; components are listed in file order.
  std::vector<std::pair<const toml::key*, const toml::node*>> in_file_order;
  for (const auto& [key, value] : components) in_file_order.emplace_back(&key, &value);
  std::sort(in_file_order.begin(), in_file_order.end(), [](const auto& a, const auto& b) {
    return a.second->source().begin < b.second->source().begin;
  });
  for (const auto& [key_pointer, value_pointer] : in_file_order) {
    const toml::key& key = *key_pointer;
    const toml::node& value = *value_pointer;
    const std::string name(key.str());
    const std::string where = "components." + name;
    const toml::table* table = value.as_table();
    if (table == nullptr) r.fail(value, "key '" + where + "' must be a table");
    r.only(*table, where, {"body", "load_point_m", "tube_diameter_m"});
    ComponentSpec spec{name, r.body(*table, "body", where), r.point(*table, "load_point_m", where)};
    if (table->get("tube_diameter_m") != nullptr) {
      spec.tube_diameter_m = r.positive(*table, "tube_diameter_m", where);
      if (spec.body == Body::base || spec.body == Body::panhead) {
        r.fail(*table->get("tube_diameter_m"),
               "key '" + where + ".tube_diameter_m': only frame members can be tubes, not the " +
                   to_string(spec.body));
      }
    }
    g.components.push_back(spec);
  }
  if (g.components.empty()) r.fail(components, "table [components] names no component");
  return g;
}

std::string default_geometry_path() {
  return pantopt_data_dir() + "/pantographs/generic-1600.toml";
}

}  // namespace pantopt::pantograph
