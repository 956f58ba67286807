#include "pantopt/pantograph/statics_report.hpp"

#include <cstdio>
#include <nlohmann/json.hpp>

#include "pantopt/core/error.hpp"

namespace pantopt::pantograph {
namespace {

constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;

}  // namespace

StaticsResult uplift_from_files(const std::string& geometry_path, const std::string& loads_path,
                                std::optional<double> height_m) {
  const Kinematics kinematics(load_geometry(geometry_path));
  const ComponentLoads loads = read_component_loads_json(loads_path);
  try {
    return height_m ? uplift_from_loads(kinematics, loads, *height_m)
                    : uplift_from_loads(kinematics, loads);
  } catch (const Error& e) {
    throw Error(loads_path + ": " + e.what());
  }
}

std::string statics_report_text(const StaticsResult& result) {
  std::string text;
  char line[256];
  std::snprintf(line, sizeof line,
                "geometry %s at contact height %.4f m (raising angle %.4f deg, dz_contact/da "
                "%.6f m/rad)\n",
                result.geometry_name.c_str(), result.height_m,
                result.raising_angle_rad * kDegPerRad, result.dz_contact_da_m_per_rad);
  text += line;
  std::snprintf(line, sizeof line, "%-14s %-12s %12s %12s %12s %12s\n", "component", "body", "Fx_N",
                "Fz_N", "My_Nm", "uplift_N");
  text += line;
  for (const auto& c : result.contributions) {
    std::snprintf(line, sizeof line, "%-14s %-12s %12.6f %12.6f %12.6f %12.6f\n", c.name.c_str(),
                  to_string(c.body).c_str(), c.load.Fx_N, c.load.Fz_N, c.load.My_Nm, c.uplift_N);
    text += line;
  }
  std::snprintf(line, sizeof line, "uplift_N %.6f (direct equilibrium %.6f)\n", result.uplift_N,
                result.equilibrium_uplift_N);
  text += line;
  return text;
}

std::string statics_report_json(const StaticsResult& result) {
  nlohmann::ordered_json out;
  out["geometry"] = result.geometry_name;
  out["height_m"] = result.height_m;
  out["raising_angle_deg"] = result.raising_angle_rad * kDegPerRad;
  out["dz_contact_da_m_per_rad"] = result.dz_contact_da_m_per_rad;
  out["uplift_N"] = result.uplift_N;
  out["equilibrium_uplift_N"] = result.equilibrium_uplift_N;
  nlohmann::ordered_json components = nlohmann::ordered_json::object();
  for (const auto& c : result.contributions) {
    components[c.name] = {{"body", to_string(c.body)},
                          {"Fx_N", c.load.Fx_N},
                          {"Fz_N", c.load.Fz_N},
                          {"My_Nm", c.load.My_Nm},
                          {"uplift_N", c.uplift_N}};
  }
  out["components"] = components;
  return out.dump(2) + "\n";
}

}  // namespace pantopt::pantograph
