#include "pantopt/pantograph/frame_aero.hpp"

#include <cmath>

namespace pantopt::pantograph {

std::vector<FrameTube> frame_tubes(const Kinematics& kinematics, double raising_angle_rad) {
  const PantographGeometry& geometry = kinematics.geometry();
  std::vector<FrameTube> tubes;
  for (const ComponentSpec& component : geometry.components) {
    if (component.tube_diameter_m <= 0.0) continue;
    FrameTube tube;
    tube.component = component.name;
    tube.body = component.body;
    tube.length_m = geometry.body_length_m(component.body);
    tube.diameter_m = component.tube_diameter_m;
    const Pose pose = kinematics.pose(component.body, raising_angle_rad);
    // phi turns u from x towards -z (kinematics.hpp).
    tube.axis_x = std::cos(pose.phi_rad);
    tube.axis_z = -std::sin(pose.phi_rad);
    tube.midpoint = {pose.x_m + 0.5 * tube.length_m * tube.axis_x,
                     pose.z_m + 0.5 * tube.length_m * tube.axis_z};
    const Pose reference =
        kinematics.motion(component.body, component.load_point, raising_angle_rad).pose;
    tube.midpoint_from_load_point = {tube.midpoint.x_m - reference.x_m,
                                     tube.midpoint.z_m - reference.z_m};
    tubes.push_back(tube);
  }
  return tubes;
}

TubeLoad tube_load(const FrameTube& tube, double flow_velocity_x_m_s,
                   const CylinderDragCurve& curve) {
  TubeLoad result;
  const double vx = flow_velocity_x_m_s;
  const double normal_x = vx * tube.axis_z * tube.axis_z;
  const double normal_z = -vx * tube.axis_x * tube.axis_z;
  result.normal_speed_m_s = std::abs(vx) * std::abs(tube.axis_z);
  result.reynolds = reynolds_number(result.normal_speed_m_s, tube.diameter_m);
  result.drag_coefficient = cylinder_drag_coefficient(result.reynolds, curve);
  const double scale = 0.5 * kAirDensity_kg_m3 * result.drag_coefficient * tube.diameter_m *
                       tube.length_m * result.normal_speed_m_s;
  result.load.Fx_N = scale * normal_x;
  result.load.Fz_N = scale * normal_z;
  const Point2& r = tube.midpoint_from_load_point;
  result.load.My_Nm = r.z_m * result.load.Fx_N - r.x_m * result.load.Fz_N;
  return result;
}

}  // namespace pantopt::pantograph
