#include "pantopt/core/pantograph/reduced_model_file.hpp"

#include <toml++/toml.h>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "pantopt/core/error.hpp"

namespace pantopt {
namespace {

std::string full_precision(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  std::string text = buffer;
  // TOML floats need a fraction or exponent.
  if (text.find_first_of(".eEn") == std::string::npos) text += ".0";
  return text;
}

double number(const toml::table& table, const std::string& key, const std::string& where) {
  const toml::node* node = table.get(key);
  if (node == nullptr) throw Error(where + ": missing key '" + key + "'");
  if (auto value = node->value_exact<double>()) return *value;
  if (auto value = node->value_exact<int64_t>()) return static_cast<double>(*value);
  throw Error(where + ": key '" + key + "' must be a number");
}

const toml::table& section(const toml::table& root, const std::string& key,
                           const std::string& path) {
  const toml::table* table = root[key].as_table();
  if (table == nullptr) throw Error(path + ": missing table [" + key + "]");
  return *table;
}

}  // namespace

std::string pantopt_data_dir() {
  const char* from_environment = std::getenv("PANTOPT_DATA_DIR");
  if (from_environment != nullptr && *from_environment != '\0') return from_environment;
  return PANTOPT_DATA_DIR;
}

std::string default_model_parameters_path() {
  return pantopt_data_dir() + "/models/reduced-350.toml";
}

std::string default_published_uplifts_path() {
  return pantopt_data_dir() + "/paper/uplift_350kmh.csv";
}

ReducedModelParameters load_reduced_model_parameters(const std::string& path) {
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    std::ostringstream message;
    message << "cannot read reduced model parameters " << path << ": " << e.description();
    if (e.source().begin.line > 0) message << " (line " << e.source().begin.line << ")";
    throw Error(message.str());
  }
  ReducedModelParameters parameters;
  const std::optional<std::string> name = root["name"].value<std::string>();
  if (!name) throw Error(path + ": missing string key 'name'");
  parameters.name = *name;
  parameters.reference_speed_kmh = number(root, "reference_speed_kmh", path);
  parameters.stall_positive_deg = number(root, "stall_positive_deg", path);
  parameters.stall_negative_deg = number(root, "stall_negative_deg", path);
  for (Direction direction : kDirections) {
    const std::string key = to_string(direction);
    const toml::table& table = section(root, key, path);
    const std::string where = path + " [" + key + "]";
    ReducedModelDirection& d = parameters.directions[index(direction)];
    d.no_baffle_uplift_N = number(table, "no_baffle_uplift_N", where);
    d.offset_deg = number(table, "offset_deg", where);
    d.effective_area_m2 = number(table, "effective_area_m2", where);
  }
  try {
    validate(parameters);
  } catch (const Error& e) {
    throw Error(path + ": " + e.what());
  }
  return parameters;
}

std::string reduced_model_parameters_toml(const ReducedModelParameters& parameters,
                                          const std::string& comment) {
  std::ostringstream out;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) out << "# " << line << "\n";
  out << "name = \"" << parameters.name << "\"\n"
      << "reference_speed_kmh = " << full_precision(parameters.reference_speed_kmh) << "\n"
      << "stall_positive_deg = " << full_precision(parameters.stall_positive_deg) << "\n"
      << "stall_negative_deg = " << full_precision(parameters.stall_negative_deg) << "\n";
  for (Direction direction : kDirections) {
    const ReducedModelDirection& d = parameters.of(direction);
    out << "\n[" << to_string(direction) << "]\n"
        << "no_baffle_uplift_N = " << full_precision(d.no_baffle_uplift_N) << "\n"
        << "offset_deg = " << full_precision(d.offset_deg) << "\n"
        << "effective_area_m2 = " << full_precision(d.effective_area_m2) << "\n";
  }
  return out.str();
}

void save_reduced_model_parameters(const ReducedModelParameters& parameters,
                                   const std::string& path, const std::string& comment) {
  std::ofstream file(path);
  if (!file) throw Error("cannot write reduced model parameters to " + path);
  file << reduced_model_parameters_toml(parameters, comment);
  if (!file.flush()) throw Error("failed writing reduced model parameters to " + path);
}

}  // namespace pantopt
