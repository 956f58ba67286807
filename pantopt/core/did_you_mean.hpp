// Did-you-mean hints for misspelt names (keys of a campaign file, enumerated values).
//
// edit_distance() is the optimal-string-alignment (Damerau-Levenshtein) distance: insertions,
// deletions, substitutions and swaps of two neighbours each cost one, compared case-insensitively.
// closest_name() returns the nearest candidate when it is close enough to be a likely typo (at most
// 2 edits, or a third of the word's length for long words), else the shortest candidate that
// starts with the word or with which the word starts ("speed" for "speed_kmh"); name_hint() turns
// that into the text appended to an error message.
//
// Example:
//   std::string hint = name_hint("tolerence_deg", {"criterion", "tolerance_deg"});
//   // hint == " (did you mean 'tolerance_deg'?)"
//   hint = name_hint("zzz", {"a", "b"});  // " (expected one of: a, b)"
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace pantopt {

std::size_t edit_distance(std::string_view a, std::string_view b);

std::optional<std::string> closest_name(std::string_view word,
                                        const std::vector<std::string>& candidates);

std::string name_hint(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace pantopt
