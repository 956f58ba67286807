#include "pantopt/doe/stored_results_check.hpp"

#include <cmath>
#include <set>
#include <sstream>

#include "pantopt/core/error.hpp"
#include "pantopt/core/speed.hpp"

namespace pantopt::doe {
namespace {

bool speed_listed(double speed_kmh, const std::vector<double>& speeds_kmh) {
  for (double v : speeds_kmh)
    if (same_speed(v, speed_kmh)) return true;
  return false;
}

}  // namespace

void check_stored_results_apply(const ResultsStore& store, std::int64_t campaign_id,
                                const CampaignSpec& spec, const std::string& fingerprint) {
  EvaluationFilter filter;
  filter.campaign_id = campaign_id;
  int other_evaluator = 0, other_speed = 0;
  std::set<std::string> fingerprints;
  std::set<double> speeds;
  for (const auto& stored : store.evaluations(filter)) {
    if (stored.fingerprint != fingerprint) {
      ++other_evaluator;
      fingerprints.insert(stored.fingerprint);
    } else if (!speed_listed(stored.evaluation.point.speed_kmh, spec.problem.speeds_kmh)) {
      ++other_speed;
      speeds.insert(stored.evaluation.point.speed_kmh);
    }
  }
  if (other_evaluator == 0 && other_speed == 0) return;
  std::ostringstream message;
  message << spec.file << ": campaign '" << spec.name << "' in " << store.path()
          << " holds results that no longer apply to this campaign file:";
  if (other_evaluator > 0) {
    message << " " << other_evaluator << " evaluation(s) from another evaluator (";
    for (const auto& f : fingerprints) message << (&f == &*fingerprints.begin() ? "" : ", ") << f;
    message << "; this file's evaluator is " << fingerprint << ")";
  }
  if (other_speed > 0) {
    message << (other_evaluator > 0 ? ";" : "") << " " << other_speed
            << " evaluation(s) at speeds the file no longer lists (";
    for (double v : speeds) message << (v == *speeds.begin() ? "" : ", ") << v;
    message << " km/h)";
  }
  message << ". Give the campaign a new name or another store to keep the results apart.";
  throw Error(message.str());
}

}  // namespace pantopt::doe
