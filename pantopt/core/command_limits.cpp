#include "pantopt/core/command_limits.hpp"

#include <cmath>
#include <filesystem>

#include "pantopt/core/error.hpp"
#include "pantopt/core/number_text.hpp"

namespace pantopt {

void check_command_seconds(const std::string& name, double seconds, bool zero_allowed) {
  const bool low_ok = zero_allowed ? seconds >= 0.0 : seconds > 0.0;
  if (!std::isfinite(seconds) || !low_ok || seconds > kMaxCommandSeconds)
    throw Error(name + " must be a number of seconds in " + (zero_allowed ? "[0, " : "(0, ") +
                format_compact(kMaxCommandSeconds) + "], got " + format_compact(seconds));
}

void check_result_file(const std::string& path) {
  const std::filesystem::path file(path);
  if (path.empty()) throw Error("result_file must name a file");
  if (file.is_absolute())
    throw Error("result_file must be a path inside the run directory (relative), got '" + path +
                "'");
  for (const auto& part : file)
    if (part == "..")
      throw Error("result_file must stay inside the run directory (no '..'), got '" + path + "'");
}

}  // namespace pantopt
