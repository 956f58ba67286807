// Reading an evaluation pipeline's JSON result into an Evaluation (used by CommandEvaluator).
//
// The result is a JSON object with a finite number "uplift_N" or a "components" object of loads
// (then uplift_N stays empty, for the caller's multibody statics), or both; "baffle_lift_N" goes to
// its own field, other numeric top-level members to outputs, "components" to components_json.
// NaN, Infinity and -Infinity (which Python's json module writes) are read as non-finite numbers:
// fatal for uplift_N, skipped with a note in message for the others.
//
//   Evaluation e;
//   std::string why = read_stdout_result("log line\n{\"uplift_N\": 12.5}\n", e);
//   // why.empty(), *e.uplift_N == 12.5
#pragma once

#include <string>
#include <string_view>

#include "pantopt/core/evaluation.hpp"

namespace pantopt {

// The JSON object that ends `text` over several lines (a lone '}' on the last line, a lone '{' of
// the same indentation opening it), else the last line of `text` that is a JSON object. Returns
// the failure reason, empty on success.
std::string read_stdout_result(std::string_view text, Evaluation& evaluation);

// `text` as a whole is the JSON object (a result file named `name`).
std::string read_file_result(std::string_view text, const std::string& name,
                             Evaluation& evaluation);

}  // namespace pantopt
