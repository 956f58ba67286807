#include "pantopt/core/evaluation.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>

#include "pantopt/core/error.hpp"
#include "pantopt/core/number_text.hpp"
#include "pantopt/core/terminal_text.hpp"

namespace pantopt {

std::string to_string(EvaluationStatus status) {
  switch (status) {
    case EvaluationStatus::pending:
      return "pending";
    case EvaluationStatus::ok:
      return "ok";
    case EvaluationStatus::failed:
      return "failed";
  }
  return "unknown";
}

EvaluationStatus parse_evaluation_status(const std::string& text) {
  if (text == "pending") return EvaluationStatus::pending;
  if (text == "ok") return EvaluationStatus::ok;
  if (text == "failed") return EvaluationStatus::failed;
  throw Error("unknown evaluation status " + quoted_value(text) +
              " (expected pending, ok or failed)");
}

void check_max_abs_uplift(double max_abs_uplift_N) {
  if (!(max_abs_uplift_N > 0.0) || !std::isfinite(max_abs_uplift_N))
    throw Error("max_abs_uplift_N must be a positive number of newtons, got " +
                format_compact(max_abs_uplift_N));
}

Evaluation with_plausible_uplift(Evaluation evaluation, double max_abs_uplift_N,
                                 const std::string& setting) {
  if (evaluation.ok() && !(std::abs(*evaluation.uplift_N) <= max_abs_uplift_N)) {
    evaluation.status = EvaluationStatus::failed;
    evaluation.message =
        "uplift_N = " + format_compact(*evaluation.uplift_N) +
        " is beyond the plausible magnitude |uplift_N| <= " + format_compact(max_abs_uplift_N) +
        " N (" + setting + ")";
  }
  return evaluation;
}

std::string utc_now_iso8601() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
  const auto millis =
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char buffer[80];
  std::snprintf(buffer, sizeof buffer, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", utc.tm_year + 1900,
                utc.tm_mon + 1, utc.tm_mday, utc.tm_hour, utc.tm_min, utc.tm_sec,
                static_cast<int>(millis));
  return buffer;
}

}  // namespace pantopt
