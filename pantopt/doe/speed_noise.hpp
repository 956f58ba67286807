// Speed noise: how the evaluations' noise varies with the train speed, which the model over angle
// and speed (speed_model.hpp) assumes when it fits a nugget. A campaign file's
// `[problem] noise_over_speed` and the --noise-over-speed option name it.
//
// Example:
//   SpeedNoise noise = parse_speed_noise("coefficient");  // "forse" would throw pantopt::Error
//   std::string name = to_string(noise);                   // "coefficient"
#pragma once

#include <string>
#include <vector>

namespace pantopt::doe {

enum class SpeedNoise {
  force,        // constant in N at every speed (an absolute uncertainty of the uplift)
  coefficient,  // constant in C = U / q: proportional to q in N (e.g. fluctuations of the flow)
};

std::string to_string(SpeedNoise noise);              // "force" | "coefficient"
const std::vector<std::string>& speed_noise_names();  // force, coefficient
// Throws pantopt::Error naming the text and the accepted names.
SpeedNoise parse_speed_noise(const std::string& text);

}  // namespace pantopt::doe
