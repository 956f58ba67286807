// Stored-results check: before a campaign resumes, make sure that what its store holds under its
// name still applies to the campaign file as it is now.
//
// Results of another evaluator (another command, another model calibration) or at a speed the file
// no longer asks for would be mixed into the fits silently; instead this throws pantopt::Error
// saying how many rows differ and how, and what to do (a new campaign name or store).
//
// Example:
//   const CampaignSpec spec = load_campaign_spec("paper-350.toml");
//   ResultsStore store(spec.store_path);
//   const std::int64_t campaign_id = store.ensure_campaign(spec.name, spec.text, spec.text_hash);
//   const std::string fingerprint = make_evaluator(spec.evaluator)->fingerprint();
//   check_stored_results_apply(store, campaign_id, spec, fingerprint);
#pragma once

#include <cstdint>
#include <string>

#include "pantopt/core/results_store.hpp"
#include "pantopt/doe/campaign/campaign_spec.hpp"

namespace pantopt::doe {

void check_stored_results_apply(const ResultsStore& store, std::int64_t campaign_id,
                                const CampaignSpec& spec, const std::string& fingerprint);

}  // namespace pantopt::doe
