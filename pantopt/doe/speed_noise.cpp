#include "pantopt/doe/speed_noise.hpp"

#include "pantopt/core/error.hpp"

namespace pantopt::doe {

std::string to_string(SpeedNoise noise) {
  return noise == SpeedNoise::force ? "force" : "coefficient";
}

const std::vector<std::string>& speed_noise_names() {
  static const std::vector<std::string> names = {"force", "coefficient"};
  return names;
}

SpeedNoise parse_speed_noise(const std::string& text) {
  if (text == "force") return SpeedNoise::force;
  if (text == "coefficient") return SpeedNoise::coefficient;
  throw Error("unknown noise over speed \"" + text + "\" (expected force or coefficient)");
}

}  // namespace pantopt::doe
