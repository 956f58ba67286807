#include "pantopt/core/direction.hpp"

#include <algorithm>
#include <cctype>

#include "pantopt/core/error.hpp"
#include "pantopt/core/terminal_text.hpp"

namespace pantopt {

Direction parse_direction(std::string_view text) {
  std::string key(text);
  std::transform(key.begin(), key.end(), key.begin(), [](unsigned char c) {
    return c == '_' || c == ' ' ? '-' : static_cast<char>(std::tolower(c));
  });
  if (key == "downstream" || key == "down" || key == "d" || key == "knuckle-downstream" ||
      key == "kd" || key == "knuckle-down")
    return Direction::downstream;
  if (key == "upstream" || key == "up" || key == "u" || key == "knuckle-upstream" || key == "ku" ||
      key == "knuckle-up")
    return Direction::upstream;
  throw Error("unknown direction " + quoted_value(text) +
              " (expected downstream / knuckle-downstream / down, or upstream / "
              "knuckle-upstream / up)");
}

std::string to_string(Direction direction) {
  return direction == Direction::downstream ? "downstream" : "upstream";
}

}  // namespace pantopt
