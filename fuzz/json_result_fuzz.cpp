// libFuzzer target: a pipeline's output through read_stdout_result() (last JSON line of stdout)
// and read_file_result() (a result file). Both return a reason instead of throwing; a result they
// accept has a finite uplift_N or component loads. Anything else is a finding.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "pantopt/core/process/json_result.hpp"

namespace {

void check(const std::string& why, const pantopt::Evaluation& e) {
  if (!why.empty()) return;
  const bool uplift = e.uplift_N.has_value() && std::isfinite(*e.uplift_N);
  if (!uplift && e.components_json.empty()) std::abort();
  if (e.baffle_lift_N && !std::isfinite(*e.baffle_lift_N)) std::abort();
  for (const auto& [name, value] : e.outputs)
    if (!std::isfinite(value)) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  pantopt::Evaluation from_stdout;
  check(pantopt::read_stdout_result(text, from_stdout), from_stdout);
  pantopt::Evaluation from_file;
  check(pantopt::read_file_result(text, "result.json", from_file), from_file);
  return 0;
}
