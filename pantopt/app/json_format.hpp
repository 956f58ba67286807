// JSON format version: the one number every JSON document pantopt prints carries at its top level
// as "format_version" (docs/json.md describes each document field by field). It goes up by one
// when a field is removed, renamed or changes its type or meaning; new fields leave it as it is.
//
// Example:
//   #include <iostream>
//   nlohmann::json document = {{"angle_deg", 4.75}};
//   std::cout << versioned(document).dump(2) << "\n";  // {"angle_deg": 4.75, "format_version": 1}
//   nlohmann::ordered_json first = versioned(nlohmann::ordered_json{{"uplift_N", 10.0}});
#pragma once

#include <nlohmann/json.hpp>

namespace pantopt::app {

inline constexpr int kJsonFormatVersion = 1;

// The document (an object) with "format_version": kJsonFormatVersion added.
nlohmann::json versioned(nlohmann::json document);
// The same for an ordered document: "format_version" first, then the document's keys in order.
nlohmann::ordered_json versioned(const nlohmann::ordered_json& document);

}  // namespace pantopt::app
