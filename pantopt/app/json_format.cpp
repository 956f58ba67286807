#include "pantopt/app/json_format.hpp"

#include <utility>

namespace pantopt::app {

nlohmann::json versioned(nlohmann::json document) {
  document["format_version"] = kJsonFormatVersion;
  return document;
}

nlohmann::ordered_json versioned(const nlohmann::ordered_json& document) {
  nlohmann::ordered_json result = {{"format_version", kJsonFormatVersion}};
  for (const auto& [key, value] : document.items()) result[key] = value;
  return result;
}

}  // namespace pantopt::app
