// JSON numbers a double cannot hold, read without failing the whole document. nlohmann::json
// follows the JSON grammar: it refuses NaN, Infinity and -Infinity (which Python's json module
// writes), and throws on a number the grammar allows but a double cannot hold (1e400, beyond a
// double's range). mark_non_finite() rewrites each of them, outside strings, as a string value
// with a marker (a control character no program writes in a name), which non_finite_number()
// recognises, so that the document parses and its reader can say which member is at fault.
//
// Example:
//   #include <nlohmann/json.hpp>
//   const auto document = nlohmann::json::parse(mark_non_finite(R"({"Fz_N": 1e400, "x": NaN})"));
//   std::optional<std::string> number = non_finite_number(document["Fz_N"].get<std::string>());
//   // *number == "1e400", beyond_double_range(*number); "x": "NaN", not beyond the range
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace pantopt {

// `text` with every NaN, Infinity, -Infinity and number beyond a double's range outside strings
// written as a marked string value.
std::string mark_non_finite(std::string_view text);

// The number a string value of mark_non_finite()'s text stands for ("1e400", "NaN", "Infinity",
// "-Infinity"); std::nullopt for any other string.
std::optional<std::string> non_finite_number(std::string_view value);

// Whether such a number is written in digits (1e400, -1e999): beyond a double's range, rather
// than NaN or an infinity.
bool beyond_double_range(std::string_view number);

}  // namespace pantopt
