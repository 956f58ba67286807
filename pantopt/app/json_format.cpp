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

std::string json_text(const nlohmann::json& document, int indent) {
  return document.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string json_text(const nlohmann::ordered_json& document, int indent) {
  return document.dump(indent, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

}  // namespace pantopt::app
