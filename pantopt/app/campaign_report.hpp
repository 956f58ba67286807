// JSON and text forms of a CampaignResult, for `pantopt run`.
//
// JSON: the fields of `optimize --json` (optimum_report.hpp) at the reported angle, plus verified,
// stop_reason, stop_code (doe::StopReason as text: "verified", "budget-spent", ...), evaluations
// (finished evaluations spent, failed included), failed (list of {angle_deg, direction, speed_kmh,
// message, run_dir}), failed_count, angles_evaluated, iterations
// ([{angle_deg, sd_deg, evaluations}]), evaluated_uplift_N / evaluated_contact_N {downstream,
// upstream} (null when not verified), predicted_root_deg, verification_error_deg (null when not
// verified), campaign, store.
//
// `pantopt run --json` prints that object for a campaign of one speed; for several speeds one
// object (campaign_json()) with the keys `pantopt sweep --json` shares where they apply:
// answers (the per-speed objects, in the campaign's speed order), campaign, store, speeds_kmh,
// model, problem_source ("campaign NAME") and evaluations (the campaign's: the sum of the
// answers', each counting those at its speed).
// docs/json.md describes every field; command_run.cpp adds format_version (json_format.hpp).
//
// Example:
//   #include <iostream>
//   #include "pantopt/doe/campaign/run_campaign.hpp"
//   const doe::CampaignSpec spec = doe::load_campaign_spec("paper-350.toml");
//   doe::run_campaign(spec, nullptr, [&](const doe::CampaignResult& result, double speed_kmh) {
//     print_campaign_result(std::cout, result, spec, speed_kmh);
//     return to_json(result, spec, speed_kmh).dump();
//   });
//   nlohmann::json several = campaign_json(spec, {});   // {"answers": [], "campaign": ...}
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>

#include "pantopt/doe/campaign/campaign_spec.hpp"
#include "pantopt/doe/campaign_runner.hpp"

namespace pantopt::app {

nlohmann::json to_json(const doe::CampaignResult& result, const doe::CampaignSpec& spec,
                       double speed_kmh);
// The multi-speed document of `pantopt run --json`: `answers` as given (to_json() per speed).
nlohmann::json campaign_json(const doe::CampaignSpec& spec, nlohmann::json::array_t answers);
void print_campaign_result(std::ostream& out, const doe::CampaignResult& result,
                           const doe::CampaignSpec& spec, double speed_kmh);

}  // namespace pantopt::app
