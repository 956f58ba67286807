// Kinematics: the pose of every body of a single-arm pantograph frame as a function of its one
// degree of freedom, the raising angle a (lower arm above the horizontal, rad), and the derivatives
// of those poses with respect to a by automatic differentiation (Ceres Jets, no finite
// differences).
//
// A Pose is a body's reference point (the origin of its local frame, see geometry.hpp) in the
// global frame and its orientation phi, the rotation about +y (the axis My is taken about): with z
// up and x along the track, a positive phi turns the body's u axis from x towards -z. The loops are
// closed in closed form (circle-circle intersections on the branches the geometry file names); an
// angle where a link cannot close throws pantopt::Error naming the link and the angle. The
// constructor checks that the frame closes over the geometry's whole stated range.
//
// Example:
//   Kinematics k(load_geometry(default_geometry_path()));
//   double a = k.raising_angle_for_height(1.6);               // contact strip at 1.6 m
//   PointMotion m = k.motion(Body::upper_arm, {0.925, 0.0}, a);  // mid-span of the upper arm
//   double dz_da = m.rate.dz_m_per_rad;
#pragma once

#include "pantopt/pantograph/geometry.hpp"

namespace pantopt::pantograph {

struct Pose {
  double x_m = 0.0;
  double z_m = 0.0;
  double phi_rad = 0.0;  // about +y
};

// d(Pose)/da.
struct PoseRate {
  double dx_m_per_rad = 0.0;
  double dz_m_per_rad = 0.0;
  double dphi_per_rad = 0.0;
};

// A point fixed on a body: its position, its body's orientation, and their rates.
struct PointMotion {
  Pose pose;
  PoseRate rate;
};

class Kinematics {
 public:
  // Throws pantopt::Error if a link cannot close somewhere in the stated raising-angle range, or
  // if the contact does not rise monotonically over it.
  explicit Kinematics(PantographGeometry geometry);

  const PantographGeometry& geometry() const { return geometry_; }

  Pose pose(Body body, double raising_angle_rad) const;
  PoseRate pose_rate(Body body, double raising_angle_rad) const;
  // A point given in the body's local frame.
  PointMotion motion(Body body, const Point2& local, double raising_angle_rad) const;

  // The contact point: top of the strip, centre (the panhead's reference point).
  PointMotion contact(double raising_angle_rad) const;
  double contact_height_m(double raising_angle_rad) const;

  // Newton's method on the contact height, safeguarded by bisection, within the stated range.
  // Throws pantopt::Error when the height is outside what the range reaches.
  double raising_angle_for_height(double height_m) const;

  // Largest violation (m) of the loop-closure equations (link lengths |BC|, |KC|, |DE|, |PE|).
  double closure_residual_m(double raising_angle_rad) const;

 private:
  PantographGeometry geometry_;
};

}  // namespace pantopt::pantograph
