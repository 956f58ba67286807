// Command limits: the rules for a command evaluator's times and result file, in one place for
// CommandEvaluator (command_evaluator.hpp) and the campaign file's [evaluator] table.
//
//  - timeout_s and kill_grace_s: finite, at most kMaxCommandSeconds (about 115 days: a deadline
//    that far ahead still fits the steady clock's arithmetic, 1e10 s would overflow it and time
//    every attempt out at once); timeout_s positive, kill_grace_s zero or more;
//  - result_file: a path inside the run directory: relative, not empty, without a ".." component
//    (an absolute path or "../x" would let pantopt delete or read files outside it);
//  - what pantopt reads of a result: the last kMaxResultBytes of stdout, a result file of at most
//    kMaxResultBytes (a larger one fails the evaluation: reading 100 MB took 923 MB of memory).
//
// Example:
//   check_command_seconds("timeout_s", 600.0, /*zero_allowed=*/false);  // fine
//   check_result_file("out/result.json");                               // fine
//   check_result_file("../../victim.txt");  // throws pantopt::Error naming the path
#pragma once

#include <cstddef>
#include <string>

namespace pantopt {

inline constexpr double kMaxCommandSeconds = 1e7;
inline constexpr std::size_t kMaxResultBytes = 4 << 20;  // 4 MiB

// Throws pantopt::Error "<name> must be ..." naming the value.
void check_command_seconds(const std::string& name, double seconds, bool zero_allowed);
// Throws pantopt::Error "result_file must ..." naming the path.
void check_result_file(const std::string& path);

}  // namespace pantopt
