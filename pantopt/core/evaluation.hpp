// Evaluation: the outcome of evaluating one DesignPoint, as stored and as fitted.
//
// status ok carries uplift_N (aerodynamic uplift at the contact, N); failed carries a message
// saying why (exit code, timeout, unparsable output). outputs holds any further numeric results by
// name (baffle_lift_N, drag_N, ...), components the raw per-component loads a pipeline returned
// (JSON text, empty if none). Times are ISO 8601 UTC strings.
//
// Example:
//   Evaluation e;
//   e.point = {4.75, Direction::upstream, 350.0};
//   e.status = EvaluationStatus::ok;
//   e.uplift_N = 49.15;
//   e.outputs["baffle_lift_N"] = 1.89;
//   e.finished_at = utc_now_iso8601();
//   bool usable = e.ok();  // ok status with an uplift
#pragma once

#include <map>
#include <optional>
#include <string>

#include "pantopt/core/design_point.hpp"

namespace pantopt {

enum class EvaluationStatus { pending, ok, failed };

std::string to_string(EvaluationStatus status);
EvaluationStatus parse_evaluation_status(const std::string& text);

struct Evaluation {
  DesignPoint point;
  EvaluationStatus status = EvaluationStatus::pending;
  std::optional<double> uplift_N;
  std::optional<double> baffle_lift_N;
  std::map<std::string, double> outputs;
  std::string components_json;
  std::string source;   // evaluator or imported file
  std::string message;  // failure reason or note
  std::string started_at;
  std::string finished_at;
  std::string run_dir;
  std::string job_id;  // the executor's job id (core/executor.hpp); empty: none (NULL in the store)
  int attempt = 1;
  // Repeated runs of one point (imported replicates: noise) are distinct rows 0, 1, 2, ...; a
  // campaign's own rows are replicate 0.
  int replicate = 0;

  bool ok() const { return status == EvaluationStatus::ok && uplift_N.has_value(); }
};

// The largest |uplift_N| a result may have by default before it is taken as a pipeline's garbage
// (stored as failed; the campaign file's [evaluator] max_abs_uplift_N sets another).
inline constexpr double kDefaultMaxAbsUpliftN = 1e6;

// The evaluation as it is, or, when it is ok with |uplift_N| > max_abs_uplift_N (or not finite),
// failed with the reason "uplift_N = V is beyond the plausible magnitude ...". Used by the
// campaign ledger for every result and by `pantopt import` for every row.
// Throws pantopt::Error unless max_abs_uplift_N is positive and finite (the one rule for the
// campaign file's key and the ledger).
void check_max_abs_uplift(double max_abs_uplift_N);

// `setting` names where the limit comes from, for the message.
Evaluation with_plausible_uplift(Evaluation evaluation, double max_abs_uplift_N,
                                 const std::string& setting = "[evaluator] max_abs_uplift_N");

// Current UTC time as "YYYY-MM-DDTHH:MM:SS.mmmZ".
std::string utc_now_iso8601();

}  // namespace pantopt
