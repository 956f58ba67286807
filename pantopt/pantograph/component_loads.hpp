// ComponentLoad: the aerodynamic load on one pantograph component, as a CFD evaluation reports it,
// and the JSON form evaluations return: {"components": {name: {"Fx_N", "Fz_N", "My_Nm"}}} (or the
// inner object alone). Forces act at the component's load reference point (geometry file), My is
// about +y through that point; z up, x along the track.
//
// Example:
//   ComponentLoads loads = parse_component_loads_json(R"({"panhead": {"Fz_N": 10}})", "inline");
//   const double fz_N = loads.at("panhead").Fz_N;   // 10; absent fields are 0
#pragma once

#include <map>
#include <string>

namespace pantopt::pantograph {

struct ComponentLoad {
  double Fx_N = 0.0;
  double Fz_N = 0.0;
  double My_Nm = 0.0;
};

using ComponentLoads = std::map<std::string, ComponentLoad>;

// Throws pantopt::Error naming source_name and the component or field at fault (unknown fields,
// non-numbers, NaN, infinities and numbers beyond a double's range such as 1e400). Component names
// are checked against a geometry by the statics, not here.
ComponentLoads parse_component_loads_json(const std::string& text, const std::string& source_name);

// Reads a file and parses it as above.
ComponentLoads read_component_loads_json(const std::string& path);

}  // namespace pantopt::pantograph
