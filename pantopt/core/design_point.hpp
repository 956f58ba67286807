// DesignPoint: one configuration to evaluate: baffle angle, running direction, train speed.
//
// angle_deg is empty for the pantograph without a baffle (the paper's reference rows). key() is a
// canonical text form (angle to 1e-6 deg, speed to 1e-6 km/h) used to recognise the same point when
// a campaign is resumed or a table imported twice.
//
// Example:
//   DesignPoint p{4.75, Direction::downstream, 350.0};
//   std::string key = p.key();         // the same for the same point in every run
//   std::string text = p.describe();   // "angle 4.75 deg, downstream, 350 km/h"
//   DesignPoint reference{std::nullopt, Direction::upstream, 350.0};  // no baffle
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

}  // namespace pantopt
