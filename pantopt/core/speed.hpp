// Speed equality: two running speeds (km/h) are the same design speed when they differ by at most
// kSpeedToleranceKmh, so that 350 typed in a campaign file, 350.0 read back from the store and
// 349.9999999 computed from m/s name the same speed. The store's speed filter uses the same
// tolerance.
//
// Example:
//   const double stored_kmh = 97.2222222222 * 3.6;  // 350 km/h from m/s, to 1e-8
//   bool same = same_speed(stored_kmh, 350.0);      // true
#pragma once

#include <cmath>

namespace pantopt {

inline constexpr double kSpeedToleranceKmh = 1e-6;

inline bool same_speed(double a_kmh, double b_kmh) {
  return std::abs(a_kmh - b_kmh) <= kSpeedToleranceKmh;
}

}  // namespace pantopt
