#include "pantopt/pantograph/kinematics.hpp"

#include <ceres/jet.h>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "pantopt/core/error.hpp"
#include "pantopt/pantograph/kinematics_impl.hpp"

namespace pantopt::pantograph {
namespace {

using Jet = ceres::Jet<double, 1>;
using kinematics_detail::degrees_text;
using kinematics_detail::FrameState;
using kinematics_detail::local_to_global;
using kinematics_detail::solve_frame;
using kinematics_detail::Vec;

// Samples of the stated range checked at construction (plus both ends).
constexpr int kRangeSamples = 256;

double distance(const Vec<double>& a, const Vec<double>& b) {
  return std::hypot(a.x - b.x, a.z - b.z);
}

}  // namespace

Kinematics::Kinematics(PantographGeometry geometry) : geometry_(std::move(geometry)) {
  const double lo = geometry_.raising_angle_min_rad;
  const double hi = geometry_.raising_angle_max_rad;
  for (int i = 0; i <= kRangeSamples; ++i) {
    const double a = lo + (hi - lo) * i / kRangeSamples;
    try {
      const PointMotion c = contact(a);
      if (!(c.rate.dz_m_per_rad > 0.0)) {
        throw Error("the contact does not rise with the raising angle at " + degrees_text(a) +
                    " deg (dz/da = " + std::to_string(c.rate.dz_m_per_rad) + " m/rad)");
      }
    } catch (const Error& e) {
      throw Error(geometry_.source + ": geometry '" + geometry_.name + "' over its range " +
                  degrees_text(lo) + " to " + degrees_text(hi) + " deg: " + e.what());
    }
  }
}

Pose Kinematics::pose(Body body, double raising_angle_rad) const {
  const FrameState<double> s = solve_frame(geometry_, raising_angle_rad);
  const Vec<double>& o = s.origin_of(body);
  return Pose{o.x, o.z, -s.theta_of(body)};
}

PoseRate Kinematics::pose_rate(Body body, double raising_angle_rad) const {
  return motion(body, Point2{}, raising_angle_rad).rate;
}

PointMotion Kinematics::motion(Body body, const Point2& local, double raising_angle_rad) const {
  const FrameState<Jet> s = solve_frame(geometry_, Jet(raising_angle_rad, 0));
  const Jet& theta = s.theta_of(body);
  const Vec<Jet> p = local_to_global(s.origin_of(body), theta, local);
  PointMotion m;
  m.pose = Pose{p.x.a, p.z.a, -theta.a};
  m.rate = PoseRate{p.x.v[0], p.z.v[0], -theta.v[0]};
  return m;
}

PointMotion Kinematics::contact(double raising_angle_rad) const {
  return motion(Body::panhead, Point2{}, raising_angle_rad);
}

double Kinematics::contact_height_m(double raising_angle_rad) const {
  return solve_frame(geometry_, raising_angle_rad).contact.z;
}

double Kinematics::raising_angle_for_height(double height_m) const {
  double lo = geometry_.raising_angle_min_rad;
  double hi = geometry_.raising_angle_max_rad;
  const double z_lo = contact_height_m(lo);
  const double z_hi = contact_height_m(hi);
  if (!(height_m >= z_lo && height_m <= z_hi)) {
    char buffer[320];
    std::snprintf(buffer, sizeof buffer,
                  "contact height %.4f m is out of reach of geometry '%s' (%s): its raising-angle "
                  "range %s to %s deg covers %.4f to %.4f m",
                  height_m, geometry_.name.c_str(), geometry_.source.c_str(),
                  degrees_text(lo).c_str(), degrees_text(hi).c_str(), z_lo, z_hi);
    throw Error(buffer);
  }
  // The contact rises monotonically over the range (checked at construction): keep a bracket
  // [lo, hi] around the root and take Newton steps that stay inside it, else bisect.
  double a = lo + (hi - lo) * (height_m - z_lo) / (z_hi - z_lo);
  for (int iteration = 0; iteration < 100; ++iteration) {
    const PointMotion c = contact(a);
    const double residual = c.pose.z_m - height_m;
    if (std::abs(residual) < 1e-13) return a;
    if (residual > 0.0) {
      hi = a;
    } else {
      lo = a;
    }
    const double newton = a - residual / c.rate.dz_m_per_rad;
    a = (newton > lo && newton < hi) ? newton : 0.5 * (lo + hi);
    if (hi - lo < 1e-15) return a;
  }
  return a;
}

double Kinematics::closure_residual_m(double raising_angle_rad) const {
  const FrameState<double> s = solve_frame(geometry_, raising_angle_rad);
  const PantographGeometry& g = geometry_;
  const Vec<double> B{g.lower_link_hinge.x_m, g.lower_link_hinge.z_m};
  const Vec<double> lever_from_upper_arm =
      local_to_global(s.knuckle, s.theta_of(Body::upper_arm), g.lever_pin);
  const double residuals[] = {
      distance(s.lever_pin, B) - g.lower_link_length_m,
      distance(s.lever_pin, s.knuckle) - std::hypot(g.lever_pin.x_m, g.lever_pin.z_m),
      distance(lever_from_upper_arm, s.lever_pin),
      distance(s.upper_link_pin_balance, s.upper_link_pin_lower) - g.upper_link_length_m,
      distance(s.upper_link_pin_balance, s.head_hinge) - g.balance_arm_length_m,
  };
  double worst = 0.0;
  for (double r : residuals) worst = std::max(worst, std::abs(r));
  return worst;
}

}  // namespace pantopt::pantograph
