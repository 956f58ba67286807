#include "pantopt/app/campaign_report.hpp"
#include "pantopt/core/terminal_text.hpp"

#include <cmath>
#include <iomanip>
#include <utility>

#include "pantopt/app/optimum_report.hpp"
#include "pantopt/core/number_text.hpp"

namespace pantopt::app {
namespace {

nlohmann::json evaluated(const doe::CampaignResult& result, double offset_N) {
  if (!result.evaluated_down_uplift_N || !result.evaluated_up_uplift_N) return nullptr;
  return {{"downstream", *result.evaluated_down_uplift_N + offset_N},
          {"upstream", *result.evaluated_up_uplift_N + offset_N}};
}

}  // namespace

nlohmann::json to_json(const doe::CampaignResult& result, const doe::CampaignSpec& spec,
                       double speed_kmh) {
  const double static_N = spec.problem.static_uplift.at(speed_kmh);
  nlohmann::json document =
      to_json(result.optimum, surrogate::to_string(spec.surrogate.kind), speed_kmh, static_N);
  add_in_force(document, spec.problem.window, spec.problem.static_uplift, speed_kmh);
  nlohmann::json failed = nlohmann::json::array();
  for (const auto& e : result.failed)
    failed.push_back({{"angle_deg", e.point.angle_deg ? nlohmann::json(*e.point.angle_deg)
                                                      : nlohmann::json(nullptr)},
                      {"direction", to_string(e.point.direction)},
                      {"speed_kmh", e.point.speed_kmh},
                      {"message", e.message},
                      {"run_dir", e.run_dir}});
  nlohmann::json iterations = nlohmann::json::array();
  for (const auto& it : result.iterations)
    iterations.push_back(
        {{"angle_deg", it.angle_deg},
         {"sd_deg", std::isfinite(it.sd_deg) ? nlohmann::json(it.sd_deg) : nlohmann::json(nullptr)},
         {"evaluations", it.evaluations}});
  document["verified"] = result.verified;
  document["stop_reason"] = result.stop_reason;
  document["stop_code"] = doe::to_string(result.stop);
  document["evaluations"] = result.evaluations;
  document["failed"] = failed;
  document["failed_count"] = result.failed.size();
  document["angles_evaluated"] = result.angles_evaluated;
  document["iterations"] = iterations;
  document["evaluated_uplift_N"] = evaluated(result, 0.0);
  document["evaluated_contact_N"] = evaluated(result, static_N);
  // A campaign stopped before its first fit (too many failures) has no estimate.
  document["predicted_root_deg"] = result.iterations.empty()
                                       ? nlohmann::json()
                                       : nlohmann::json(result.iterations.back().angle_deg);
  if (result.iterations.empty())  // the default Optimum's numbers would read as an answer
    for (const char* key : {"angle_deg", "root_sd_deg", "uplift_N", "uplift_sd_N", "contact_N",
                            "mismatch_N", "mismatch_sd_N", "feasible"})
      if (document.contains(key)) document[key] = nullptr;
  document["verification_error_deg"] = result.verification_error_deg
                                           ? nlohmann::json(*result.verification_error_deg)
                                           : nlohmann::json();
  document["noise_floor_deg"] = result.noise_floor_deg;
  document["accepted_root_sd_deg"] =
      result.iterations.empty() ? nlohmann::json() : nlohmann::json(result.accepted_sd_deg);
  if (spec.problem.speeds_kmh.size() > 1) document["assumptions"] = result.assumptions;
  document["campaign"] = spec.name;
  document["store"] = spec.store_path;
  return document;
}

nlohmann::json campaign_json(const doe::CampaignSpec& spec, nlohmann::json::array_t answers) {
  nlohmann::json document;
  document["answers"] = std::move(answers);
  document["campaign"] = spec.name;
  document["store"] = spec.store_path;
  document["speeds_kmh"] = spec.problem.speeds_kmh;
  document["model"] = surrogate::to_string(spec.surrogate.kind);
  document["problem_source"] = "campaign " + spec.name;
  int evaluations = 0;  // each answer counts those at its speed
  for (const auto& answer : document["answers"]) evaluations += answer.at("evaluations").get<int>();
  document["evaluations"] = evaluations;
  return document;
}

namespace {

void print_evaluation_totals(std::ostream& out, const doe::CampaignResult& result,
                             const doe::CampaignSpec& spec) {
  out << "  " << result.evaluations << " evaluations (" << result.failed.size() << " failed) at "
      << result.angles_evaluated.size() << " angles; store " << spec.store_path << "\n";
  for (const auto& e : result.failed)
    out << "  failed: " << e.point.describe() << ": " << terminal_text(e.message) << "\n";
}

}  // namespace

void print_campaign_result(std::ostream& out, const doe::CampaignResult& result,
                           const doe::CampaignSpec& spec, double speed_kmh) {
  out << "\ncampaign '" << spec.name << "': " << result.stop_reason << "\n";
  if (result.iterations.empty()) {  // stopped before its first fit: no estimate to print
    print_evaluation_totals(out, result, spec);
    return;
  }
  print_optimum(out, result.optimum, speed_kmh);
  print_in_force(out, spec.problem.window, spec.problem.static_uplift, speed_kmh);
  if (result.evaluated_down_uplift_N && result.evaluated_up_uplift_N) {
    const double s = spec.problem.static_uplift.at(speed_kmh);
    out << std::fixed << std::setprecision(2) << "  evaluated there: downstream uplift "
        << *result.evaluated_down_uplift_N << " N (contact " << s + *result.evaluated_down_uplift_N
        << " N), upstream uplift " << *result.evaluated_up_uplift_N << " N (contact "
        << s + *result.evaluated_up_uplift_N << " N)\n"
        << std::defaultfloat;
  }
  // The surrogates' root sd is what the verification compares with the accepted one (the
  // answer's sd above also counts the distance from the root to the evaluated angle).
  const doe::IterationRecord& last = result.iterations.back();
  out << std::setprecision(3) << std::fixed << "  surrogates' root " << last.angle_deg
      << " deg (sd "
      << (std::isfinite(last.sd_deg) ? format_fixed(last.sd_deg, 3) + " deg" : "unbounded") << ", "
      << result.accepted_sd_deg << " accepted";
  if (result.noise_floor_deg > 0.0) out << "; noise floor " << result.noise_floor_deg << " deg";
  out << ")";
  if (result.verification_error_deg)
    out << "; evaluated mismatch over slope " << *result.verification_error_deg << " deg";
  out << "\n" << std::defaultfloat;
  for (const auto& a : result.assumptions) out << "  assumption: " << a << "\n";
  print_evaluation_totals(out, result, spec);
}

}  // namespace pantopt::app
