// JSON and text forms of a CampaignResult, for `pantopt run`.
//
// JSON: the fields of `optimize --json` (optimum_report.hpp) at the reported angle, plus verified,
// stop_reason, stop_code (doe::StopReason as text: "verified", "budget-spent", ...), evaluations
// (finished evaluations spent, failed included), failed (list of {angle_deg, direction, speed_kmh,
// message}), failed_count, angles_evaluated, iterations
// ([{angle_deg, sd_deg, evaluations}]), evaluated_uplift_N / evaluated_contact_N {downstream,
// upstream} (null when not verified), predicted_root_deg, verification_error_deg, campaign, store.
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>

#include "pantopt/doe/campaign/campaign_spec.hpp"
#include "pantopt/doe/campaign_runner.hpp"

namespace pantopt::app {

nlohmann::json to_json(const doe::CampaignResult& result, const doe::CampaignSpec& spec,
                       double speed_kmh);
void print_campaign_result(std::ostream& out, const doe::CampaignResult& result,
                           const doe::CampaignSpec& spec, double speed_kmh);

}  // namespace pantopt::app
