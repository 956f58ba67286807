#include "pantopt/pantograph/data_paths.hpp"

#include <cstdlib>

namespace pantopt::pantograph {

std::string pantopt_data_dir() {
  const char* from_environment = std::getenv("PANTOPT_DATA_DIR");
  if (from_environment != nullptr && *from_environment != '\0') return from_environment;
  return PANTOPT_DATA_DIR;
}

std::string default_model_parameters_path() {
  return pantopt_data_dir() + "/models/reduced-350.toml";
}

std::string paper_data_dir() { return pantopt_data_dir() + "/paper"; }

}  // namespace pantopt::pantograph
