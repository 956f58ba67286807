#include "pantopt/pantograph/data_paths.hpp"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace pantopt::pantograph {
namespace {

// <folder of the running executable>/<PANTOPT_DATA_DIR_FROM_BINDIR> ("../share/pantopt" for the
// default install layout) when it is a folder, else empty.
std::string installed_data_dir() {
  std::error_code error;
  const std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error || executable.empty()) return {};
  const std::filesystem::path data =
      (executable.parent_path() / PANTOPT_DATA_DIR_FROM_BINDIR).lexically_normal();
  if (!std::filesystem::is_directory(data, error)) return {};
  return data.string();
}

}  // namespace

std::string pantopt_data_dir() {
  const char* from_environment = std::getenv("PANTOPT_DATA_DIR");
  if (from_environment != nullptr && *from_environment != '\0') return from_environment;
  std::string installed = installed_data_dir();
  if (!installed.empty()) return installed;
  return PANTOPT_DATA_DIR;
}

std::string default_model_parameters_path() {
  return pantopt_data_dir() + "/models/reduced-350.toml";
}

std::string paper_data_dir() { return pantopt_data_dir() + "/paper"; }

}  // namespace pantopt::pantograph
