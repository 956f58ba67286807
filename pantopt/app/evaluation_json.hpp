// A stored evaluation as JSON, field for field: what `pantopt status --json` lists per row and what
// `pantopt export --format json` writes (and `pantopt import` reads back).
//
// Fields: campaign, fingerprint (in full), angle_deg (null = no baffle), direction, speed_kmh,
// status (ok / failed / pending), uplift_N and baffle_lift_N (null = none), outputs (object of
// name -> number), components (the pipeline's component loads as JSON, null = none), source,
// message (the failure reason, or a note), started_at / finished_at (ISO 8601 UTC, "" = not
// recorded), run_dir, job_id (null = none), attempt.
//
// Example:
//   StoredEvaluation row;
//   row.campaign = "paper";
//   row.fingerprint = "model:component-aero";
//   row.evaluation.point = {4.75, Direction::upstream, 350.0};
//   nlohmann::json document = evaluation_json(row);
//   StoredEvaluation back = evaluation_from_json(document, "export.json: evaluation 1");
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "pantopt/core/results_store.hpp"

namespace pantopt::app {

nlohmann::json evaluation_json(const StoredEvaluation& row);

// The row an evaluation_json() object stands for (id 0). Throws pantopt::Error starting with
// `where` for a missing or mistyped field or a value that is not one (status, direction).
StoredEvaluation evaluation_from_json(const nlohmann::json& document, const std::string& where);

}  // namespace pantopt::app
