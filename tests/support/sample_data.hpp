// Test curves: deterministic training data for the surrogate tests (a 1-D uplift-like curve over
// the angle, a 2-D surface).
//
//   surrogate::SampleSet data = sample_1d(6);
#pragma once

#include <cmath>
#include <vector>

#include "pantopt/surrogate/sample_set.hpp"

namespace pantopt::test_support {

// A smooth 1-D uplift-like curve over the baffle angle in deg.
inline double curve_1d(double angle_deg) {
  return 80.0 + 4.0 * angle_deg + 0.05 * angle_deg * angle_deg + 15.0 * std::sin(angle_deg / 6.0);
}

inline surrogate::SampleSet sample_1d(int n) {
  surrogate::SampleSet data(1);
  for (int i = 0; i < n; ++i) {
    const double angle_deg = -17.0 + 34.0 * i / (n - 1);
    data.add({angle_deg}, curve_1d(angle_deg));
  }
  return data;
}

// Smooth function of (angle deg, speed km/h).
inline double surface_2d(double angle_deg, double speed_kmh) {
  const double q = speed_kmh / 350.0;
  return q * q * (60.0 + 3.0 * angle_deg + 8.0 * std::cos(angle_deg / 5.0)) + 0.1 * speed_kmh;
}

// A wavy surface: short fitted length-scales, so a well-conditioned correlation matrix.
inline double wavy_2d(double angle_deg, double speed_kmh) {
  return 50.0 * std::sin(angle_deg / 3.0) * std::cos(speed_kmh / 25.0) + 0.2 * speed_kmh;
}

// n points of a scrambled lattice in [-17, 17] x [200, 400] (no two coincide).
inline surrogate::SampleSet sample_2d(int n, double (*f)(double, double) = surface_2d) {
  surrogate::SampleSet data(2);
  for (int i = 0; i < n; ++i) {
    const double a = (i + 0.5) / n;
    const double b = std::fmod(0.5 + i * 0.618033988749895, 1.0);
    const double angle_deg = -17.0 + 34.0 * a;
    const double speed_kmh = 200.0 + 200.0 * b;
    data.add({angle_deg, speed_kmh}, f(angle_deg, speed_kmh));
  }
  return data;
}

}  // namespace pantopt::test_support
