// cylinder_drag: the drag coefficient of a circular cylinder in cross-flow as a smooth function of
// the Reynolds number, through the drag crisis: a logistic in log Re between the subcritical value
// (about 1.2) and the supercritical one (about 0.3-0.5),
//   Cd(Re) = Cd_super + (Cd_sub - Cd_super) / (1 + (Re / Re_crit)^steepness),
// monotone falling, Cd(Re_crit) halfway between the two. The frame tubes of a pantograph at
// 300-400 km/h sit near the crisis, so the critical Reynolds number (which depends on the tubes'
// roughness and the flow's turbulence) is a calibrated value of the built-in model.
//
// Example:
//   const CylinderDragCurve curve{1.2, 0.4, 2.5e5, 4.0};
//   const double re = reynolds_number(30.0, 0.05);          // 30 m/s normal to a 50 mm tube
//   const double cd = cylinder_drag_coefficient(re, curve);  // ~1.2 (subcritical)
#pragma once

#include <cmath>

#include "pantopt/pantograph/baffle_aero.hpp"

namespace pantopt::pantograph {

inline constexpr double kAirDynamicViscosity_Pa_s = 1.789e-5;  // ISA sea level (15 C)

struct CylinderDragCurve {
  double subcritical_cd = 1.2;
  double supercritical_cd = 0.4;
  double critical_reynolds = 2.5e5;
  double steepness = 4.0;  // exponent of Re / Re_crit: larger is a sharper crisis
};

// Re = rho V d / mu with the sea-level air of baffle_aero.hpp.
inline double reynolds_number(double speed_m_s, double diameter_m) {
  return kAirDensity_kg_m3 * speed_m_s * diameter_m / kAirDynamicViscosity_Pa_s;
}

inline double cylinder_drag_coefficient(double reynolds, const CylinderDragCurve& curve) {
  const double ratio = std::pow(reynolds / curve.critical_reynolds, curve.steepness);
  return curve.supercritical_cd + (curve.subcritical_cd - curve.supercritical_cd) / (1.0 + ratio);
}

}  // namespace pantopt::pantograph
