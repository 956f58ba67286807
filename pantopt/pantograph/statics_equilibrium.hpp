// The uplift from a direct equilibrium solve: the independent check of the virtual-work statics.
//
// Six bodies (lower arm, upper arm, lower link, upper link, balance arm, panhead), three equations
// each (forces in x and z, moment about +y); unknowns the two force components of the seven pins
// (base-lower arm, base-lower link, knuckle, lever, upper link on lower arm, head hinge, upper link
// on balance arm), the vertical suspension force between balance arm and panhead, and the wire's
// reaction on the strip (x, z, moment). The 18 x 18 system is solved densely (Eigen, in the .cpp);
// the uplift is minus the wire's vertical reaction. It uses the poses, never their derivatives.
//
// Example:
//   Kinematics kinematics(load_geometry(default_geometry_path()));
//   const ComponentLoads loads{{"panhead", {0.0, 10.0, 0.0}}};
//   double u = uplift_by_equilibrium(kinematics, loads, kinematics.raising_angle_for_height(1.6));
#pragma once

#include "pantopt/pantograph/component_loads.hpp"
#include "pantopt/pantograph/kinematics.hpp"

namespace pantopt::pantograph {

// Throws pantopt::Error for an unknown component or a singular pose of the frame.
double uplift_by_equilibrium(const Kinematics& kinematics, const ComponentLoads& loads,
                             double raising_angle_rad);

}  // namespace pantopt::pantograph
