// The published study's case (the paper in data/paper/): the defaults pantopt takes when a user
// names no problem of their own, in one place.
//
// Baffle angles -17..17 deg (the study's design -17, 0, 17), 350 km/h, 80 N static uplift, mean
// contact force window 110-180 N; the study found equal uplift in both running directions at
// 4.75 deg.
//
// Example:
//   #include "pantopt/core/contact_window.hpp"
//   WindowLimits window{paper_case::kWindowMinN, paper_case::kWindowMaxN, false};
//   double contact_N = paper_case::kStaticUpliftN + 49.0;  // inside 110-180 N
#pragma once

namespace pantopt::paper_case {

inline constexpr double kAngleMinDeg = -17.0;
inline constexpr double kAngleMaxDeg = 17.0;
inline constexpr double kDesignAnglesDeg[] = {-17.0, 0.0, 17.0};
inline constexpr double kSpeedKmh = 350.0;
inline constexpr double kStaticUpliftN = 80.0;
inline constexpr double kWindowMinN = 110.0;
inline constexpr double kWindowMaxN = 180.0;

}  // namespace pantopt::paper_case
