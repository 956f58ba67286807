#include "pantopt/pantograph/statics.hpp"

#include "pantopt/pantograph/statics_equilibrium.hpp"

namespace pantopt::pantograph {

StaticsResult uplift_from_loads(const Kinematics& kinematics, const ComponentLoads& loads) {
  return uplift_from_loads(kinematics, loads, kinematics.geometry().working_height_m);
}

StaticsResult uplift_from_loads(const Kinematics& kinematics, const ComponentLoads& loads,
                                double height_m) {
  StaticsResult result =
      uplift_at_raising_angle(kinematics, loads, kinematics.raising_angle_for_height(height_m));
  result.height_m = height_m;
  return result;
}

StaticsResult uplift_at_raising_angle(const Kinematics& kinematics, const ComponentLoads& loads,
                                      double raising_angle_rad) {
  const PantographGeometry& geometry = kinematics.geometry();
  for (const auto& entry : loads) geometry.component(entry.first);  // unknown names throw

  StaticsResult result;
  result.geometry_name = geometry.name;
  result.raising_angle_rad = raising_angle_rad;
  const PointMotion contact = kinematics.contact(raising_angle_rad);
  result.height_m = contact.pose.z_m;
  result.dz_contact_da_m_per_rad = contact.rate.dz_m_per_rad;

  for (const ComponentSpec& component : geometry.components) {
    const auto found = loads.find(component.name);
    if (found == loads.end()) continue;
    const ComponentLoad& load = found->second;
    double share = 0.0;
    if (component.body == Body::panhead) {
      share = load.Fz_N;
    } else if (component.body != Body::base) {
      const PointMotion m =
          kinematics.motion(component.body, component.load_point, raising_angle_rad);
      share = (load.Fx_N * m.rate.dx_m_per_rad + load.Fz_N * m.rate.dz_m_per_rad +
               load.My_Nm * m.rate.dphi_per_rad) /
              contact.rate.dz_m_per_rad;
    }
    result.contributions.push_back(
        ComponentContribution{component.name, component.body, load, share});
    result.uplift_N += share;
  }
  result.equilibrium_uplift_N = uplift_by_equilibrium(kinematics, loads, raising_angle_rad);
  return result;
}

}  // namespace pantopt::pantograph
