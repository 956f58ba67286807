#include "pantopt/pantograph/component_loads.hpp"

#include <nlohmann/json.hpp>
#include <sstream>

#include "pantopt/core/did_you_mean.hpp"
#include "pantopt/core/error.hpp"
#include "pantopt/core/input_file.hpp"
#include "pantopt/core/json_numbers.hpp"

namespace pantopt::pantograph {
namespace {

const std::vector<std::string>& field_names() {
  static const std::vector<std::string> names{"Fx_N", "Fz_N", "My_Nm"};
  return names;
}

ComponentLoad parse_load(const nlohmann::json& object, const std::string& where) {
  if (!object.is_object())
    throw Error(where + " must be an object {\"Fx_N\", \"Fz_N\", \"My_Nm\"}");
  ComponentLoad load;
  for (const auto& [key, value] : object.items()) {
    double* field = key == "Fx_N"    ? &load.Fx_N
                    : key == "Fz_N"  ? &load.Fz_N
                    : key == "My_Nm" ? &load.My_Nm
                                     : nullptr;
    if (field == nullptr)
      throw Error(where + ": unknown field '" + key + "'" + name_hint(key, field_names()));
    if (const auto number = value.is_string()
                                ? non_finite_number(value.get_ref<const std::string&>())
                                : std::nullopt)
      throw Error(where + "." + key + " is " + *number +
                  (beyond_double_range(*number) ? ", beyond the range of a double (1.8e308)"
                                                : ", not a finite number"));
    if (!value.is_number()) throw Error(where + "." + key + " must be a number");
    *field = value.get<double>();  // finite: mark_non_finite() left only those numbers
  }
  return load;
}

}  // namespace

ComponentLoads parse_component_loads_json(const std::string& text, const std::string& source_name) {
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(mark_non_finite(text));  // 1e400 would throw out_of_range
  } catch (const nlohmann::json::parse_error& e) {
    throw Error(source_name + ": not valid JSON component loads: " + e.what());
  }
  if (!root.is_object()) throw Error(source_name + ": component loads must be a JSON object");
  const bool wrapped = root.contains("components");
  const nlohmann::json& components = wrapped ? root.at("components") : root;
  const std::string where = wrapped ? source_name + ": components" : source_name;
  if (!components.is_object())
    throw Error(where + " must be an object {name: {Fx_N, Fz_N, My_Nm}}");
  ComponentLoads loads;
  for (const auto& [name, value] : components.items())
    loads[name] = parse_load(value, where + "." + name);
  return loads;
}

ComponentLoads read_component_loads_json(const std::string& path) {
  return parse_component_loads_json(read_input_file(path, "component loads file"), path);
}

}  // namespace pantopt::pantograph
