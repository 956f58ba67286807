// frame_aero: the aerodynamic loads on the pantograph frame's tubes by the cross-flow principle.
//
// Each frame member whose component gives tube_diameter_m (geometry.hpp) is a straight round tube
// from its body's origin hinge to its other hinge. Only the velocity component normal to the tube's
// axis loads it: with the flow V along x and the unit axis e = (ex, ez),
//   V_n = V - (V . e) e = Vx (ez^2, -ex ez),   |V_n| = |Vx| |ez|,
//   F = rho/2 Cd(Re_n) d L |V_n| V_n,           Re_n = rho |V_n| d / mu,
// with the Reynolds-dependent cylinder drag of cylinder_drag.hpp. The load is uniform along the
// tube, so its resultant acts at the tube's midpoint; it is reported at the component's load
// reference point (the statics' point) with the moment My = r_z Fx - r_x Fz of the offset r from
// that point to the midpoint (zero when the reference point is the mid-span, as in generic-1600).
// Reversing the flow reverses every tube load exactly: any difference between the running
// directions comes from the geometry through the statics.
//
// Example:
//   Kinematics k(load_geometry(default_geometry_path()));
//   std::vector<FrameTube> tubes = frame_tubes(k, k.raising_angle_for_height(1.6));
//   TubeLoad l = tube_load(tubes[0], 97.22, CylinderDragCurve{});  // l.load.Fx_N, l.reynolds
#pragma once

#include <string>
#include <vector>

#include "pantopt/pantograph/component_loads.hpp"
#include "pantopt/pantograph/cylinder_drag.hpp"
#include "pantopt/pantograph/kinematics.hpp"

namespace pantopt::pantograph {

struct FrameTube {
  std::string component;  // the geometry's component name (its loads go to the statics under it)
  Body body = Body::base;
  double length_m = 0.0;
  double diameter_m = 0.0;
  double axis_x = 1.0;  // unit vector along the tube, global frame
  double axis_z = 0.0;
  Point2 midpoint;                  // global
  Point2 midpoint_from_load_point;  // global offset from the load reference point to the midpoint
};

// The tubes of the geometry's components with a tube diameter, in geometry order, posed at the
// raising angle.
std::vector<FrameTube> frame_tubes(const Kinematics& kinematics, double raising_angle_rad);

struct TubeLoad {
  ComponentLoad load;  // at the component's load reference point
  double normal_speed_m_s = 0.0;
  double reynolds = 0.0;
  double drag_coefficient = 0.0;
};

// flow_velocity_x_m_s: the air's velocity along x relative to the pantograph (signed).
TubeLoad tube_load(const FrameTube& tube, double flow_velocity_x_m_s,
                   const CylinderDragCurve& curve);

}  // namespace pantopt::pantograph
