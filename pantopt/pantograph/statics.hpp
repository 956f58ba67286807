// Multibody statics: the aerodynamic uplift at the contact strip from the loads on the
// pantograph's components, with the strip held at the wire (the paper's SIMPACK step).
//
// The frame (lower arm, upper arm, lower link, upper link, balance arm) is a one-degree-of-freedom
// mechanism in the raising angle a. By virtual work, the vertical force the frame's loads make the
// panhead suspension push up with is
//   F_frame = sum_i (Fx_i dx_i/da + Fz_i dz_i/da + My_i dphi_i/da) / (dz_contact/da),
// (x_i, z_i) the component's load reference point, phi_i its body's rotation about +y, all rates
// from the Kinematics' Jets. Loads on components carried by the panhead (panhead, baffles) reach
// the contact directly: the strip is held at the wire in x, z and pitch, so their lift goes 1:1
// into the uplift and their drag and moment are taken by the wire (the paper: "the aerodynamic lift
// force of the baffle will completely be transformed into the aerodynamic uplift force"; "its
// resistance and moments have no effect"). The panhead suspension (springs of 1e5 N/m in the
// paper) is taken in its static limit as carrying vertical force only, so dz_contact/da is the
// suspension point's vertical rate. (With the paper's equal x and z spring stiffness and a fully
// fixed strip, the frame's share would be Q z'/(x'^2 + z'^2) instead of Q / z': the two differ by
// the factor 1 + (x'/z')^2, about 1e-3 at most over the generic frame's working range.) Loads on
// the base go to the roof and contribute nothing. Uplift is positive upwards: the extra force the
// strip presses on the wire with; the static uplift (airbag) is not part of it.
//
// Each result also carries the same uplift from a direct solve of all joint reactions
// (statics_equilibrium.hpp), an independent check of the virtual-work figure.
//
// Example:
//   Kinematics k(load_geometry(default_geometry_path()));
//   StaticsResult r = uplift_from_loads(k, {{"panhead", {0.0, 10.0, 0.0}}});  // r.uplift_N == 10
#pragma once

#include <string>
#include <vector>

#include "pantopt/pantograph/component_loads.hpp"
#include "pantopt/pantograph/geometry.hpp"
#include "pantopt/pantograph/kinematics.hpp"

namespace pantopt::pantograph {

struct ComponentContribution {
  std::string name;
  Body body = Body::base;
  ComponentLoad load;
  double uplift_N = 0.0;  // this component's share of the uplift
};

struct StaticsResult {
  std::string geometry_name;
  double height_m = 0.0;  // contact height the statics was evaluated at
  double raising_angle_rad = 0.0;
  double dz_contact_da_m_per_rad = 0.0;
  double uplift_N = 0.0;                             // by virtual work
  double equilibrium_uplift_N = 0.0;                 // by the direct joint-reaction solve
  std::vector<ComponentContribution> contributions;  // loaded components, in geometry order
};

// At the geometry's working height. Throws pantopt::Error for a component the geometry does not
// know, listing the ones it does.
StaticsResult uplift_from_loads(const Kinematics& kinematics, const ComponentLoads& loads);
StaticsResult uplift_from_loads(const Kinematics& kinematics, const ComponentLoads& loads,
                                double height_m);
StaticsResult uplift_at_raising_angle(const Kinematics& kinematics, const ComponentLoads& loads,
                                      double raising_angle_rad);

}  // namespace pantopt::pantograph
