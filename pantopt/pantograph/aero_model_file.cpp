#include "pantopt/pantograph/aero_model_file.hpp"

#include <toml++/toml.h>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "pantopt/core/error.hpp"
#include "pantopt/core/input_file.hpp"
#include "pantopt/core/number_text.hpp"

namespace pantopt::pantograph {
namespace {

std::string full_precision(double value) {
  std::string text = format_full_precision(value);
  // TOML floats need a fraction or exponent.
  if (text.find_first_of(".eEn") == std::string::npos) text += ".0";
  return text;
}

class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  const toml::table& table(const toml::table& parent, const std::string& key,
                           const std::string& dotted) const {
    const toml::table* table = parent[key].as_table();
    if (table == nullptr) throw Error(path_ + ": missing table [" + dotted + "]");
    return *table;
  }

  double number(const toml::table& table, const std::string& key, const std::string& where) const {
    const std::string dotted = where.empty() ? key : where + "." + key;
    const toml::node* node = table.get(key);
    if (node == nullptr) throw Error(path_ + ": missing key '" + dotted + "'");
    if (auto value = node->value_exact<double>()) return *value;
    if (auto value = node->value_exact<int64_t>()) return static_cast<double>(*value);
    throw Error(path_ + ":" + std::to_string(node->source().begin.line) + ": key '" + dotted +
                "' must be a number");
  }

  std::string string(const toml::table& table, const std::string& key) const {
    const std::optional<std::string> value = table[key].value<std::string>();
    if (!value) throw Error(path_ + ": missing string key '" + key + "'");
    return *value;
  }

  ForceAreas areas(const toml::table& table, const std::string& where, bool lift) const {
    ForceAreas areas;
    if (lift) areas.lift_area_m2 = number(table, "lift_area_m2", where);
    areas.drag_area_m2 = number(table, "drag_area_m2", where);
    return areas;
  }

 private:
  std::string path_;
};

}  // namespace

AeroModelParameters load_aero_model_parameters(const std::string& path) {
  const std::string text = read_input_file(path, "model parameters file");
  toml::table root;
  try {
    root = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    std::ostringstream message;
    message << "cannot read model parameters " << path << ": " << e.description();
    if (e.source().begin.line > 0) message << " (line " << e.source().begin.line << ")";
    throw Error(message.str());
  }
  const Reader r(path);
  AeroModelParameters p;
  p.name = r.string(root, "name");
  p.geometry = r.string(root, "geometry");
  const toml::table& frame = r.table(root, "frame", "frame");
  p.frame_cd.subcritical_cd = r.number(frame, "subcritical_cd", "frame");
  p.frame_cd.supercritical_cd = r.number(frame, "supercritical_cd", "frame");
  p.frame_cd.steepness = r.number(frame, "steepness", "frame");
  p.frame_cd.critical_reynolds = r.number(frame, "critical_reynolds", "frame");
  p.strips = r.areas(r.table(root, "strips", "strips"), "strips", true);
  const toml::table& panhead = r.table(root, "panhead", "panhead");
  const toml::table& baffle = r.table(root, "baffle", "baffle");
  for (Direction direction : kDirections) {
    const std::string key = to_string(direction);
    p.panhead[index(direction)] =
        r.areas(r.table(panhead, key, "panhead." + key), "panhead." + key, true);
    const toml::table& wing = r.table(baffle, key, "baffle." + key);
    p.baffle[index(direction)] = {r.number(wing, "offset_deg", "baffle." + key),
                                  r.number(wing, "effective_area_m2", "baffle." + key)};
  }
  p.base_drag_area_m2 = r.areas(r.table(root, "base", "base"), "base", false).drag_area_m2;
  p.stall_positive_deg = r.number(baffle, "stall_positive_deg", "baffle");
  p.stall_negative_deg = r.number(baffle, "stall_negative_deg", "baffle");
  try {
    validate(p);
  } catch (const Error& e) {
    throw Error(path + ": " + e.what());
  }
  return p;
}

std::string aero_model_parameters_toml(const AeroModelParameters& p, const std::string& comment) {
  std::ostringstream out;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) out << "# " << line << "\n";
  auto areas = [&](const std::string& section, const ForceAreas& a) {
    out << "\n[" << section << "]\n"
        << "lift_area_m2 = " << full_precision(a.lift_area_m2) << "\n"
        << "drag_area_m2 = " << full_precision(a.drag_area_m2) << "\n";
  };
  out << "name = \"" << p.name << "\"\n"
      << "geometry = \"" << p.geometry << "\"\n"
      << "\n[frame]  # tubes: cross-flow principle, cylinder Cd(Re) through the drag crisis\n"
      << "subcritical_cd = " << full_precision(p.frame_cd.subcritical_cd) << "  # fixed\n"
      << "supercritical_cd = " << full_precision(p.frame_cd.supercritical_cd) << "  # fixed\n"
      << "steepness = " << full_precision(p.frame_cd.steepness) << "  # fixed\n"
      << "critical_reynolds = " << full_precision(p.frame_cd.critical_reynolds) << "\n";
  areas("strips", p.strips);
  for (Direction direction : kDirections) {
    areas("panhead." + to_string(direction), p.panhead[index(direction)]);
  }
  out << "\n[base]\n"
      << "drag_area_m2 = " << full_precision(p.base_drag_area_m2) << "\n"
      << "\n[baffle]\n"
      << "stall_positive_deg = " << full_precision(p.stall_positive_deg) << "\n"
      << "stall_negative_deg = " << full_precision(p.stall_negative_deg) << "\n";
  for (Direction direction : kDirections) {
    const BaffleWing& wing = p.baffle[index(direction)];
    out << "\n[baffle." << to_string(direction) << "]\n"
        << "offset_deg = " << full_precision(wing.offset_deg) << "\n"
        << "effective_area_m2 = " << full_precision(wing.effective_area_m2) << "\n";
  }
  return out.str();
}

void save_aero_model_parameters(const AeroModelParameters& parameters, const std::string& path,
                                const std::string& comment) {
  std::ofstream file(path);
  if (!file) throw Error("cannot write model parameters to " + path);
  file << aero_model_parameters_toml(parameters, comment);
  if (!file.flush()) throw Error("failed writing model parameters to " + path);
}

}  // namespace pantopt::pantograph
