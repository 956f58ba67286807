// Shared helpers of the physics tests: the generic geometry, temporary files, angle units.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "pantopt/pantograph/geometry.hpp"

namespace pantopt::test_support {

inline std::string generic_geometry_path() {
  return std::string(PANTOPT_DATA_DIR) + "/pantographs/generic-1600.toml";
}

inline std::string read_text(const std::string& path) {
  std::ifstream file(path);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

// Writes text to a fresh file under the system temp folder and returns its path.
inline std::string write_temp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("pantopt-physics-" + name);
  std::ofstream(path) << text;
  return path.string();
}

// 1-based line of the first occurrence of `needle` in `text`.
inline int line_of(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  int line = 1;
  for (std::size_t i = 0; i < at && i < text.size(); ++i) line += text[i] == '\n';
  return line;
}

constexpr double kRadPerDeg = 3.14159265358979323846 / 180.0;

}  // namespace pantopt::test_support
