// PRIVATE header (pantograph .cpp files and tests only): the loop-closure kinematics of the
// frame, templated on the scalar so that ceres::Jet<double, 1> carries d/da through it.
//
// With the raising angle a (lower arm above the horizontal):
//   K = O + L1 (cos a, sin a)                                       knuckle
//   C = circle(B, |BC|) ^ circle(K, |KC|)    (branch from the file)  lower link closes loop O-K-C-B
//   upper arm angle = angle(K -> C) - angle of C in the upper-arm frame;  P = K + |KP| u_upper
//   E = circle(D, |DE|) ^ circle(P, |PE|)    (branch from the file)  upper link closes D-K-P-E
//   balance arm angle = angle(P -> E);  S = P + R(balance) s;  contact = S + (0, support height)
// Angles here (theta) are counter-clockwise seen with x right and z up, i.e. about -y; the public
// Pose reports phi = -theta, the rotation about +y.
//
//   FrameState<ceres::Jet<double, 1>> s = solve_frame(geometry, ceres::Jet<double, 1>(a, 0));
//   double dz_contact_da = s.contact.z.v[0];
#pragma once

#include <array>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <string>

#include "pantopt/core/error.hpp"
#include "pantopt/pantograph/geometry.hpp"

namespace pantopt::pantograph::kinematics_detail {

inline double scalar(double value) { return value; }
template <typename Jet>
double scalar(const Jet& jet) {
  return jet.a;
}

template <typename T>
struct Vec {
  T x;
  T z;
};

template <typename T>
Vec<T> operator+(const Vec<T>& a, const Vec<T>& b) {
  return {a.x + b.x, a.z + b.z};
}
template <typename T>
Vec<T> operator-(const Vec<T>& a, const Vec<T>& b) {
  return {a.x - b.x, a.z - b.z};
}

template <typename T>
T norm(const Vec<T>& v) {
  using std::sqrt;
  return sqrt(v.x * v.x + v.z * v.z);
}

// origin + R(theta) (u, v)
template <typename T>
Vec<T> local_to_global(const Vec<T>& origin, const T& theta, const Point2& local) {
  using std::cos;
  using std::sin;
  const T c = cos(theta);
  const T s = sin(theta);
  return {origin.x + c * local.x_m - s * local.z_m, origin.z + s * local.x_m + c * local.z_m};
}

template <typename T>
Vec<T> constant(const Point2& p) {
  return {T(p.x_m), T(p.z_m)};
}

template <typename T>
T wrapped(const T& angle) {
  using std::atan2;
  using std::cos;
  using std::sin;
  return atan2(sin(angle), cos(angle));
}

inline std::string degrees_text(double angle_rad) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", angle_rad * 180.0 / 3.14159265358979323846);
  return buffer;
}

// The point at distance r1 from c1 and r2 from c2 on the given side of the directed line c1 -> c2.
// Throws pantopt::Error naming the link when the two circles do not meet.
template <typename T>
Vec<T> circle_intersection(const Vec<T>& c1, const T& r1, const Vec<T>& c2, const T& r2,
                           Branch branch, const char* link, double raising_angle_rad) {
  using std::sqrt;
  const Vec<T> d = c2 - c1;
  const T distance = norm(d);
  const double dist = scalar(distance);
  const double a = scalar(r1);
  const double b = scalar(r2);
  if (!(dist < a + b) || !(dist > std::abs(a - b))) {
    char buffer[320];
    std::snprintf(buffer, sizeof buffer,
                  "the %s cannot close at raising angle %s deg: its pins are %.4f m and %.4f m "
                  "from two hinges %.4f m apart (needs |%.4f - %.4f| < distance < %.4f + %.4f)",
                  link, degrees_text(raising_angle_rad).c_str(), a, b, dist, a, b, a, b);
    throw Error(buffer);
  }
  const T along = (distance * distance + r1 * r1 - r2 * r2) / (T(2.0) * distance);
  const T across = sqrt(r1 * r1 - along * along);
  const Vec<T> u{d.x / distance, d.z / distance};
  const Vec<T> left{-u.z, u.x};
  const T side = branch == Branch::left ? across : -across;
  return {c1.x + u.x * along + left.x * side, c1.z + u.z * along + left.z * side};
}

template <typename T>
struct FrameState {
  std::array<Vec<T>, std::size(kBodies)> origin;  // indexed by Body
  std::array<T, std::size(kBodies)> theta;        // counter-clockwise, about -y
  Vec<T> knuckle, lever_pin, head_hinge, upper_link_pin_lower, upper_link_pin_balance, head_support,
      contact;

  const Vec<T>& origin_of(Body body) const { return origin[static_cast<std::size_t>(body)]; }
  const T& theta_of(Body body) const { return theta[static_cast<std::size_t>(body)]; }
  void set(Body body, const Vec<T>& o, const T& t) {
    origin[static_cast<std::size_t>(body)] = o;
    theta[static_cast<std::size_t>(body)] = t;
  }
};

template <typename T>
FrameState<T> solve_frame(const PantographGeometry& g, const T& a) {
  using std::atan2;
  const double a_rad = scalar(a);
  FrameState<T> s;
  const Vec<T> O = constant<T>(g.lower_arm_hinge);
  const Vec<T> B = constant<T>(g.lower_link_hinge);
  s.set(Body::base, Vec<T>{T(0.0), T(0.0)}, T(0.0));
  s.set(Body::lower_arm, O, a);
  s.knuckle = local_to_global(O, a, Point2{g.lower_arm_length_m, 0.0});

  const T lever_radius = T(std::hypot(g.lever_pin.x_m, g.lever_pin.z_m));
  s.lever_pin = circle_intersection(B, T(g.lower_link_length_m), s.knuckle, lever_radius,
                                    g.lower_link_branch, "lower link", a_rad);
  const Vec<T> kc = s.lever_pin - s.knuckle;
  const T upper = wrapped(atan2(kc.z, kc.x) - T(std::atan2(g.lever_pin.z_m, g.lever_pin.x_m)));
  s.set(Body::upper_arm, s.knuckle, upper);
  const Vec<T> bc = s.lever_pin - B;
  s.set(Body::lower_link, B, atan2(bc.z, bc.x));
  s.head_hinge = local_to_global(s.knuckle, upper, Point2{g.upper_arm_length_m, 0.0});

  s.upper_link_pin_lower = local_to_global(O, a, g.upper_link_pin);
  s.upper_link_pin_balance =
      circle_intersection(s.upper_link_pin_lower, T(g.upper_link_length_m), s.head_hinge,
                          T(g.balance_arm_length_m), g.upper_link_branch, "upper link", a_rad);
  const Vec<T> de = s.upper_link_pin_balance - s.upper_link_pin_lower;
  s.set(Body::upper_link, s.upper_link_pin_lower, atan2(de.z, de.x));
  const Vec<T> pe = s.upper_link_pin_balance - s.head_hinge;
  const T balance = atan2(pe.z, pe.x);
  s.set(Body::balance_arm, s.head_hinge, balance);

  s.head_support = local_to_global(s.head_hinge, balance, g.head_support);
  s.contact = Vec<T>{s.head_support.x, s.head_support.z + T(g.support_below_contact_m)};
  s.set(Body::panhead, s.contact, T(0.0));
  return s;
}

}  // namespace pantopt::pantograph::kinematics_detail
