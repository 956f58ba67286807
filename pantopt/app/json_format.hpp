// JSON format version: the one number every JSON document pantopt prints carries at its top level
// as "format_version" (docs/json.md describes each document field by field). It goes up by one
// when a field is removed, renamed or changes its type or meaning; new fields leave it as it is.
//
// Example:
//   #include <iostream>
//   nlohmann::json document = {{"angle_deg", 4.75}};
//   // {"angle_deg": 4.75, "format_version": 1}
//   std::cout << json_text(versioned(document), 2) << "\n";
//   nlohmann::ordered_json first = versioned(nlohmann::ordered_json{{"uplift_N", 10.0}});
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace pantopt::app {

inline constexpr int kJsonFormatVersion = 1;

// The document (an object) with "format_version": kJsonFormatVersion added.
nlohmann::json versioned(nlohmann::json document);
// The same for an ordered document: "format_version" first, then the document's keys in order.
nlohmann::ordered_json versioned(const nlohmann::ordered_json& document);

// The document as JSON text, `indent` as nlohmann's dump() (-1: one line). Every text pantopt
// prints or stores as JSON goes through here: a string that is not well-formed UTF-8 (a path
// given on the command line, text a store got before valid_utf8() guarded what it stores) has
// each bad byte replaced by U+FFFD instead of failing the command.
std::string json_text(const nlohmann::json& document, int indent = -1);
std::string json_text(const nlohmann::ordered_json& document, int indent = -1);

}  // namespace pantopt::app
