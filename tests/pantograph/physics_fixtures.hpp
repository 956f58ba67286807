// Shared helpers of the physics tests: the generic geometry, temporary files, angle units.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "pantopt/pantograph/geometry.hpp"

#include "support/temp_dir.hpp"
#include "support/text_files.hpp"

namespace pantopt::test_support {

inline std::string generic_geometry_path() {
  return std::string(PANTOPT_DATA_DIR) + "/pantographs/generic-1600.toml";
}

// Writes text to a file in the test process's temporary folder and returns its path.
inline std::string write_temp(const std::string& name, const std::string& text) {
  return process_temp_dir().write(name, text);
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
