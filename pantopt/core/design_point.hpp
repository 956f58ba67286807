// DesignPoint: one configuration to evaluate: baffle angle, running direction, train speed.
//
// angle_deg is empty for the pantograph without a baffle (the paper's reference rows). key() is a
// canonical text form (angle to 1e-6 deg, speed to 1e-6 km/h) used to recognise the same point when
// a campaign is resumed or a table imported twice.
//
// Example:
//   DesignPoint p{4.75, Direction::downstream, 350.0};
//   std::string key = p.key();         // the same for the same point in every run
//   bool one_point = angle_key(4.75) == angle_key(4.7500001);  // true: to 1e-6 deg
//   std::string text = p.describe();   // "angle 4.75 deg, downstream, 350 km/h"
//   DesignPoint reference{std::nullopt, Direction::upstream, 350.0};  // no baffle
//   std::string why = speed_out_of_range(1e308);  // "must be from 1 to 1000 km/h, got 1e+308"
//
// Plausible inputs: every speed of a campaign file, an imported table, --speed or --speeds lies in
// [kMinSpeedKmh, kMaxSpeedKmh], and every baffle angle of a campaign file, an imported table or
// the --angles bounds of optimize and sweep within kMaxAbsAngleDeg (the built-in model refuses
// beyond +-30 deg itself). The uplift model
// over speed divides by the dynamic pressure q = rho v^2 / 2 and scales with v^2, which holds for
// incompressible flow: at 1000 km/h the Mach number is 0.8, and near 0 km/h q underflows. A baffle
// turned beyond 90 deg is another geometry.
#pragma once

#include <optional>
#include <string>

#include "pantopt/core/direction.hpp"

namespace pantopt {

struct DesignPoint {
  std::optional<double> angle_deg;  // empty = no baffle fitted
  Direction direction = Direction::downstream;
  double speed_kmh = 350.0;

  std::string key() const;
  std::string describe() const;  // "angle 4.75 deg, downstream, 350 km/h"
};

// The angle as key() writes it (to 1e-6 deg): two angles with one angle_key() are one point of
// a store.
std::string angle_key(double angle_deg);

inline constexpr double kMinSpeedKmh = 1.0;
inline constexpr double kMaxSpeedKmh = 1000.0;
inline constexpr double kMaxAbsAngleDeg = 90.0;

// Empty when the value is plausible (above); else why not, to follow a name:
// "must be from 1 to 1000 km/h, got 0", "must be within +/-90 deg, got 1e+308".
std::string speed_out_of_range(double speed_kmh);
std::string angle_out_of_range(double angle_deg);

}  // namespace pantopt
