#include "pantopt/core/design_point.hpp"
#include "pantopt/core/number_text.hpp"

#include <cmath>
#include <cstdio>

namespace pantopt {
namespace {

std::string fixed(double value, int decimals) {
  if (value == 0.0) value = 0.0;  // no "-0.000000"
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

}  // namespace

std::string angle_key(double angle_deg) { return fixed(angle_deg, 6); }

std::string DesignPoint::key() const {
  const std::string angle = angle_deg ? angle_key(*angle_deg) : "none";
  return "angle=" + angle + ";dir=" + to_string(direction) + ";speed=" + fixed(speed_kmh, 6);
}

std::string DesignPoint::describe() const {
  const std::string angle =
      angle_deg ? "angle " + format_compact(*angle_deg) + " deg" : "no baffle";
  return angle + ", " + to_string(direction) + ", " + format_compact(speed_kmh) + " km/h";
}

std::string speed_out_of_range(double speed_kmh) {
  if (speed_kmh >= kMinSpeedKmh && speed_kmh <= kMaxSpeedKmh) return {};
  return "must be from " + format_compact(kMinSpeedKmh) + " to " + format_compact(kMaxSpeedKmh) +
         " km/h, got " + format_round_trip(speed_kmh);
}

std::string angle_out_of_range(double angle_deg) {
  if (std::abs(angle_deg) <= kMaxAbsAngleDeg) return {};
  return "must be within +/-" + format_compact(kMaxAbsAngleDeg) + " deg, got " +
         format_round_trip(angle_deg);
}

}  // namespace pantopt
