#include "pantopt/app/report_content.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "pantopt/app/stored_study.hpp"
#include "pantopt/core/error.hpp"
#include "pantopt/core/speed.hpp"
#include "pantopt/core/terminal_text.hpp"
#include "pantopt/doe/direction_models.hpp"
#include "pantopt/doe/mismatch_model.hpp"
#include "pantopt/surrogate/builder.hpp"

namespace pantopt::app {
namespace {

bool finished(const StoredEvaluation& row) {
  return row.evaluation.status != EvaluationStatus::pending;
}

std::vector<Evaluation> ok_evaluations(const std::vector<StoredEvaluation>& rows,
                                       std::size_t count) {
  std::vector<Evaluation> result;
  for (std::size_t i = 0; i < rows.size() && i < count; ++i)
    if (rows[i].evaluation.ok()) result.push_back(rows[i].evaluation);
  return result;
}

CampaignRecord chosen_campaign(const ResultsStore& store, const ReportRequest& request) {
  if (!request.campaign.empty()) {
    return named_campaign(store, request.campaign);
  }
  const auto all = store.campaigns();
  if (all.empty())
    throw Error(store.path() + " holds no campaign (store one with `pantopt run` or `import`)");
  if (all.size() > 1) {
    std::string names;
    for (const auto& c : all) names += (names.empty() ? "" : ", ") + terminal_text(c.name);
    throw Error(store.path() + " holds several campaigns (" + names +
                "): name the one to report with --campaign");
  }
  return all.front();
}

std::optional<doe::CampaignSpec> stored_spec(const ResultsStore& store,
                                             const CampaignRecord& record) {
  if (record.spec_hash.empty() || record.spec_text.empty()) return std::nullopt;
  try {
    const auto dir = std::filesystem::absolute(store.path()).parent_path().string();
    return doe::parse_campaign_spec(record.spec_text, "campaign '" + record.name + "'", dir);
  } catch (const Error&) {
    return std::nullopt;  // study_problem() has already said why, or the problem is the defaults
  }
}

std::vector<double> grid(double lo, double hi, int points) {
  std::vector<double> values;
  for (int i = 0; i < points; ++i)
    values.push_back(points == 1 ? lo : lo + (hi - lo) * i / (points - 1));
  return values;
}

// Leave-one-out of the per-speed fit: each sample predicted by a fit to the others.
void leave_one_out(DirectionPart& part, const surrogate::SampleSet& samples,
                   const surrogate::SurrogateOptions& options) {
  if (samples.size() < 4) {
    part.loo_error = std::to_string(samples.size()) +
                     " successful angles at this speed: leave-one-out needs at least 4";
    return;
  }
  try {
    const auto builder = surrogate::make_builder(options);
    part.loo_fit = builder->train(samples)->summary();
    for (std::size_t i = 0; i < samples.size(); ++i) {
      surrogate::SampleSet rest(samples.dim);
      for (std::size_t j = 0; j < samples.size(); ++j)
        if (j != i) rest.add(samples.row(j), samples.outputs[j]);
      const auto model = builder->train(rest);
      const auto p = model->predict(samples.row(i));
      part.loo.push_back({samples.input(i, 0), samples.outputs[i], p.mean, std::sqrt(p.variance)});
    }
  } catch (const Error& e) {
    part.loo.clear();
    part.loo_error = e.what();
  }
}

// doe::verify() of the part's answer with the evaluation pairs at its speed; floor_deg as the
// campaign runner gives it (none: the answer's own noise floor).
void verify_part(SpeedPart& part, const std::vector<Evaluation>& ok_rows,
                 std::optional<double> floor_deg) {
  const SpeedAnswer& answer = *part.answer;
  const doe::MismatchModel mismatch(*answer.models[index(Direction::downstream)],
                                    *answer.models[index(Direction::upstream)], {});
  std::vector<Evaluation> at_speed;
  for (const auto& e : ok_rows)
    if (same_speed(e.point.speed_kmh, part.speed_kmh)) at_speed.push_back(e);
  part.verification = doe::verify(answer.optimum, doe::evaluated_pairs(at_speed), mismatch,
                                  answer.problem, part.tolerance_deg, floor_deg);
}

// Over several campaign speeds, the runner's floor: the smallest noise floor of the speeds.
void verify_over_speeds(std::vector<SpeedPart>& parts, const std::vector<Evaluation>& ok_rows) {
  std::vector<double> floors_deg;
  for (const auto& part : parts)
    if (part.verification) floors_deg.push_back(part.verification->noise_floor_deg);
  const double smallest = doe::smallest_noise_floor_deg(floors_deg);
  if (smallest == 0.0) return;
  for (auto& part : parts)
    if (part.answer) verify_part(part, ok_rows, smallest);
}

SpeedPart speed_part(double speed_kmh, SpeedAnswers& answers,
                     const std::vector<Evaluation>& ok_rows, double tolerance_deg,
                     std::vector<std::string>& warnings) {
  SpeedPart part;
  part.speed_kmh = speed_kmh;
  part.tolerance_deg = tolerance_deg;
  const auto samples = doe::angle_samples(ok_rows, speed_kmh);
  for (Direction d : kDirections)
    leave_one_out(part.directions[index(d)], samples[index(d)], answers.problem().surrogate);
  try {
    std::ostringstream warning;
    part.answer = answers.at(speed_kmh, warning);
    if (!warning.str().empty()) warnings.push_back(warning.str());
  } catch (const Error& e) {
    part.error = e.what();
    return part;
  }
  const SpeedAnswer& answer = *part.answer;
  part.band = answer.band(&part.band_contiguous);
  const auto& down = *answer.models[index(Direction::downstream)];
  const auto& up = *answer.models[index(Direction::upstream)];
  const doe::MismatchModel mismatch(down, up, {});
  verify_part(part, ok_rows, std::nullopt);
  const auto angles =
      grid(answer.problem.angle_min_deg, answer.problem.angle_max_deg, kReportGridPoints);
  for (Direction d : kDirections) {
    auto& direction = part.directions[index(d)];
    const auto& model = *answer.models[index(d)];
    direction.fit = model.summary();
    for (double a : angles) {
      const auto p = model.predict({a});
      direction.curve.push_back({a, p.mean, std::sqrt(std::max(0.0, p.variance))});
    }
  }
  for (double a : angles) {
    const auto p = mismatch.predict(a);
    part.mismatch.push_back({a, p.mean_N, p.sd_N});
  }
  return part;
}

// Finished evaluations of the initial design: its angles in both directions, at each speed of a
// one-speed campaign, at the lowest and highest speed of a campaign over speeds.
std::size_t design_evaluations(const std::optional<doe::CampaignSpec>& spec) {
  if (!spec) return 0;
  const std::size_t angles = spec->design.kind == doe::DesignKind::explicit_angles
                                 ? spec->design.angles_deg.size()
                                 : static_cast<std::size_t>(spec->design.points);
  const std::size_t speeds = spec->problem.speeds_kmh.size() > 1 ? 2 : 1;
  return angles * spec->problem.directions.size() * speeds;
}

void replay_convergence(ReportContent& content) {
  std::vector<StoredEvaluation> done;
  for (const auto& row : content.evaluations)
    if (finished(row)) done.push_back(row);
  const std::size_t design =
      std::min(done.size(), std::max<std::size_t>(design_evaluations(content.spec), 2));
  std::vector<std::size_t> counts;
  for (std::size_t n = design; n < done.size(); n += 2) counts.push_back(n);
  if (!done.empty()) counts.push_back(done.size());
  for (std::size_t n : counts) {
    if (n == 0) continue;
    const auto ok = ok_evaluations(done, n);
    int failed = 0;
    for (std::size_t i = 0; i < n; ++i)
      failed += done[i].evaluation.status == EvaluationStatus::failed ? 1 : 0;
    SpeedAnswers answers(ok, content.problem);
    for (const auto& part : content.speeds) {
      try {
        std::ostringstream ignored;
        const SpeedAnswer answer = answers.at(part.speed_kmh, ignored);
        content.convergence.push_back({static_cast<int>(n), failed, part.speed_kmh,
                                       answer.optimum.angle_deg, answer.optimum.root_sd_deg,
                                       answer.optimum.feasible});
      } catch (const Error&) {
        // too few successful evaluations yet at this prefix
      }
    }
  }
  content.convergence_note =
      "The store keeps every evaluation but not the iterations: the estimate is fitted again to "
      "the evaluations in the order they were submitted, after the initial design (" +
      std::to_string(design) + " evaluations) and after every further pair.";
}

void sweep_speeds(ReportContent& content, SpeedAnswers& answers) {
  std::vector<double> speeds;
  for (const auto& part : content.speeds) speeds.push_back(part.speed_kmh);
  for (const auto& row : content.evaluations)
    if (row.evaluation.ok()) speeds.push_back(row.evaluation.point.speed_kmh);
  if (speeds.empty()) return;
  const double lo = *std::min_element(speeds.begin(), speeds.end());
  const double hi = *std::max_element(speeds.begin(), speeds.end());
  std::vector<double> all = grid(lo, hi, kReportSweepIntervals + 1);
  for (const auto& part : content.speeds) all.push_back(part.speed_kmh);
  std::sort(all.begin(), all.end());
  all.erase(
      std::unique(all.begin(), all.end(), [](double a, double b) { return same_speed(a, b); }),
      all.end());
  try {
    for (double v : all) {
      std::ostringstream ignored;
      const SpeedAnswer answer = answers.at(v, ignored);
      SweepPoint point;
      point.speed_kmh = v;
      point.campaign_speed =
          std::any_of(content.speeds.begin(), content.speeds.end(),
                      [&](const SpeedPart& p) { return same_speed(p.speed_kmh, v); });
      point.optimum = answer.optimum;
      point.static_uplift_N = answer.problem.static_uplift_N;
      point.band = answer.band();
      content.sweep.push_back(point);
    }
  } catch (const Error& e) {
    content.sweep.clear();
    content.sweep_error = e.what();
  }
}

}  // namespace

ReportContent collect_report_content(const ReportRequest& request) {
  ReportContent content;
  content.generated_at = utc_now_iso8601();
  content.store_path = request.store_path;
  const ResultsStore store = open_existing_store(request.store_path);
  content.campaign = chosen_campaign(store, request);

  StudyOptions study;
  study.store_path = request.store_path;
  study.campaign = content.campaign.name;
  content.study = study_problem(store, study);
  content.spec = stored_spec(store, content.campaign);
  content.problem = resolve_problem(GivenProblem{}, ProblemOptions{}, study, content.study);

  EvaluationFilter filter;
  filter.campaign_id = content.campaign.id;
  content.evaluations = store.evaluations(filter);
  std::sort(content.evaluations.begin(), content.evaluations.end(),
            [](const StoredEvaluation& a, const StoredEvaluation& b) { return a.id < b.id; });

  const auto ok_rows = ok_evaluations(content.evaluations, content.evaluations.size());
  std::vector<double> speeds = content.study.problem.speeds_kmh;
  if (!content.study.campaign) {  // an imported table: the speeds it holds
    speeds.clear();
    for (const auto& e : ok_rows)
      if (std::none_of(speeds.begin(), speeds.end(),
                       [&](double v) { return same_speed(v, e.point.speed_kmh); }))
        speeds.push_back(e.point.speed_kmh);
    std::sort(speeds.begin(), speeds.end());
    if (speeds.empty()) speeds.push_back(paper_case::kSpeedKmh);
  }
  const double tolerance_deg = content.spec ? content.spec->refine.tolerance_deg : 0.05;
  SpeedAnswers answers(ok_rows, content.problem);
  for (double v : speeds)
    content.speeds.push_back(speed_part(v, answers, ok_rows, tolerance_deg, content.warnings));
  if (speeds.size() > 1) verify_over_speeds(content.speeds, ok_rows);
  replay_convergence(content);
  if (speeds.size() > 1) sweep_speeds(content, answers);
  return content;
}

}  // namespace pantopt::app
