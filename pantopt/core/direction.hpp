// Direction: the running direction of the pantograph relative to the flow.
//
// downstream = knuckle-downstream (the knuckle trails), upstream = knuckle-upstream (the knuckle
// leads). parse_direction() accepts the spellings found in studies and pipelines
// ("knuckle-downstream", "downstream", "down", "d", "kd", ... case-insensitive) and to_string()
// always prints the canonical names "downstream" / "upstream".
//
// Example:
//   Direction d = parse_direction("knuckle-upstream");  // Direction::upstream
//   std::string name = to_string(d);                    // "upstream"
//   for (Direction each : kDirections) name = to_string(each);
#pragma once

#include <array>
#include <string>
#include <string_view>

namespace pantopt {

enum class Direction { downstream = 0, upstream = 1 };

inline constexpr std::array<Direction, 2> kDirections = {Direction::downstream,
                                                         Direction::upstream};

// Throws pantopt::Error naming the text when it is not a known spelling.
Direction parse_direction(std::string_view text);

std::string to_string(Direction direction);

inline constexpr int index(Direction direction) { return static_cast<int>(direction); }

}  // namespace pantopt
