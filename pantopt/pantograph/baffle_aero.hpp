// baffle_aero: the aerodynamics of the reduced pantograph model: dynamic pressure, and the lift of
// the baffle as a thin wing with an effective angle of attack per running direction and a smooth
// stall. Templated on the scalar so that Ceres can differentiate the same equations it calibrates
// (T = double or ceres::Jet); no Ceres header is needed here.
//
// The flow meets the baffle from opposite sides in the two running directions: knuckle-downstream
// sees the set angle as it is (flow sign +1), knuckle-upstream sees it reversed (flow sign -1). The
// effective angle of attack adds a camber/installation offset to the angle the flow sees:
//   alpha_eff = sign * angle + offset,
// and the wing's lift is L = q * A * 2 pi * alpha_stalled (A = effective lifting area, the product
// of the planform area and a lift-slope efficiency), where alpha_stalled follows alpha_eff for
// small angles and saturates smoothly at the stall angle on its side (tanh).
//
// Example:
//   const double q_Pa = dynamic_pressure_Pa(350.0);  // 5789.45 Pa
//   // flow sign -1, 4.75 deg, offset 5 deg, 0.012 m2, stall at +40 / -4 deg
//   const double lift_N = baffle_lift_N(q_Pa, -1.0, 4.75, 5.0, 0.012, 40.0, 4.0);
#pragma once

#include <cmath>

namespace pantopt::pantograph {

inline constexpr double kAirDensity_kg_m3 = 1.225;  // ISA sea level (15 C, 101325 Pa)
// The largest air density a campaign file or --air-density may give: 8x sea level's (air at 8 bar)
// is beyond any open-air line, and a rho near the largest double makes q overflow.
inline constexpr double kMaxAirDensity_kg_m3 = 10.0;
// The smallest: 1/100 of sea level's (air 30 km up) is below any line's, and a rho near the
// smallest double makes the uplift coefficient U / q overflow.
inline constexpr double kMinAirDensity_kg_m3 = 0.01;
inline constexpr double kPi = 3.14159265358979323846;

// q = rho v^2 / 2 with v in m/s from km/h: pantopt's one formula of the dynamic pressure.
inline double dynamic_pressure_Pa(double speed_kmh, double air_density_kg_m3 = kAirDensity_kg_m3) {
  const double speed_m_s = speed_kmh / 3.6;
  return 0.5 * air_density_kg_m3 * speed_m_s * speed_m_s;
}

// Smooth stall: a * tanh(alpha / a) with a = stall_positive_deg for alpha >= 0 and
// stall_negative_deg below (a cambered, installed plate stalls at different angles on its two
// sides). Slope 1 and curvature 0 at alpha = 0 on both sides, so the curve is twice differentiable.
template <typename T>
T stalled_angle_deg(const T& alpha_deg, const T& stall_positive_deg, const T& stall_negative_deg) {
  using std::tanh;
  if (alpha_deg >= T(0.0)) return stall_positive_deg * tanh(alpha_deg / stall_positive_deg);
  return stall_negative_deg * tanh(alpha_deg / stall_negative_deg);
}

// Thin-wing lift L = q * A * CL with CL = 2 pi alpha (alpha in radians).
template <typename T>
T thin_wing_lift_N(double q_Pa, const T& effective_area_m2, const T& alpha_deg) {
  return q_Pa * effective_area_m2 * (2.0 * kPi) * (alpha_deg * (kPi / 180.0));
}

template <typename T>
T effective_angle_deg(double flow_sign, double angle_deg, const T& offset_deg) {
  return flow_sign * angle_deg + offset_deg;
}

// Lift of the installed baffle at dynamic pressure q_Pa, set angle angle_deg, for a direction with
// flow sign flow_sign, offset offset_deg and effective area effective_area_m2.
template <typename T>
T baffle_lift_N(double q_Pa, double flow_sign, double angle_deg, const T& offset_deg,
                const T& effective_area_m2, const T& stall_positive_deg,
                const T& stall_negative_deg) {
  const T alpha_deg = effective_angle_deg(flow_sign, angle_deg, offset_deg);
  return thin_wing_lift_N(q_Pa, effective_area_m2,
                          stalled_angle_deg(alpha_deg, stall_positive_deg, stall_negative_deg));
}

}  // namespace pantopt::pantograph
