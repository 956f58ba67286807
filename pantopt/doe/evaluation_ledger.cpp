#include "pantopt/doe/evaluation_ledger.hpp"

#include <cstdio>
#include <filesystem>
#include <map>

#include "pantopt/core/error.hpp"
#include "pantopt/core/utf8_text.hpp"

namespace pantopt::doe {
namespace {

// A readable identifier that is the same for the same point in every run, e.g.
// "a4.750000_downstream_v350": a rerun of a killed evaluation reuses its run directory.
std::string point_id(const DesignPoint& point) {
  char angle[32];
  if (point.angle_deg)
    std::snprintf(angle, sizeof angle, "a%.6f", *point.angle_deg == 0.0 ? 0.0 : *point.angle_deg);
  else
    std::snprintf(angle, sizeof angle, "nobaffle");
  char speed[32];
  std::snprintf(speed, sizeof speed, "v%g", point.speed_kmh);
  return std::string(angle) + "_" + to_string(point.direction) + "_" + speed;
}

}  // namespace

EvaluationLedger::EvaluationLedger(ResultsStore& store, std::int64_t campaign_id,
                                   const Evaluator& evaluator, Executor& executor,
                                   std::string work_dir, CampaignObserver* observer,
                                   LedgerSettings settings)
    : store_(store),
      campaign_id_(campaign_id),
      evaluator_(evaluator),
      executor_(executor),
      work_dir_(std::move(work_dir)),
      fingerprint_(evaluator.fingerprint()),
      observer_(observer ? observer : &no_observer()),
      settings_(settings) {
  check_max_abs_uplift(settings_.max_abs_uplift_N);
}

std::vector<Evaluation> EvaluationLedger::evaluate(const std::vector<DesignPoint>& points) {
  std::vector<Evaluation> results(points.size());
  std::vector<EvaluationJob> jobs;
  std::vector<std::size_t> job_slot;      // job index -> index in points
  std::vector<Evaluation> pending_rows;   // job index -> its pending row
  std::vector<std::string> attached_ids;  // job index -> id of a previous process's job, or empty
  std::map<std::string, std::size_t> first_slot_of_key;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (first_slot_of_key.count(points[i].key())) continue;  // asked twice in one batch
    const auto stored = store_.find_evaluation(campaign_id_, fingerprint_, points[i]);
    const bool retry = stored && stored->evaluation.status == EvaluationStatus::failed &&
                       settings_.retry_failed && !retried_.count(points[i].key());
    if (stored && stored->evaluation.status != EvaluationStatus::pending && !retry) {
      results[i] = with_plausible_uplift(stored->evaluation, settings_.max_abs_uplift_N);
      continue;
    }
    if (retry) retried_.insert(points[i].key());
    first_slot_of_key[points[i].key()] = i;
    const std::string id = point_id(points[i]);
    const std::string run_dir = (std::filesystem::path(work_dir_) / id).string();
    const EvaluationJob job{points[i], {run_dir, id}};
    // Pending with a job id: a previous process submitted it; follow that job if the executor can.
    if (stored && !retry && !stored->evaluation.job_id.empty() &&
        executor_.reattach(stored->evaluation.job_id, job)) {
      pending_rows.push_back(stored->evaluation);
      attached_ids.push_back(stored->evaluation.job_id);
    } else {
      Evaluation pending;
      pending.point = points[i];
      pending.status = EvaluationStatus::pending;
      pending.source = fingerprint_;
      pending.started_at = utc_now_iso8601();
      pending.run_dir = run_dir;
      pending.attempt = stored ? stored->evaluation.attempt + 1 : 1;
      store_.record_evaluation(campaign_id_, fingerprint_, pending);
      pending_rows.push_back(pending);
      attached_ids.emplace_back();
    }
    jobs.push_back(job);
    job_slot.push_back(i);
  }
  const int total = static_cast<int>(jobs.size());
  int done = 0;
  const auto started = [&](std::size_t job, const std::string& job_id) {
    pending_rows[job].job_id = job_id;  // so that a later process can re-attach to it
    store_.record_evaluation(campaign_id_, fingerprint_, pending_rows[job]);
    observer_->on_evaluation_started(jobs[job].point, job_id);
  };
  const auto finished = [&](std::size_t job, const Evaluation& evaluation) {
    Evaluation row = with_plausible_uplift(evaluation, settings_.max_abs_uplift_N);
    row.point = jobs[job].point;  // stored under the requested point's key
    if (row.run_dir.empty()) row.run_dir = jobs[job].context.run_dir;
    if (row.source.empty()) row.source = fingerprint_;
    row.message = valid_utf8(row.message);  // as the store keeps it, for the observer too
    row.job_id = pending_rows[job].job_id;
    store_.record_evaluation(campaign_id_, fingerprint_, row);
    results[job_slot[job]] = row;
    ++evaluations_run_;
    observer_->on_evaluation_finished(++done, total, row);
  };
  run_jobs(executor_, evaluator_, jobs, attached_ids, started, finished);
  for (std::size_t i = 0; i < points.size(); ++i)
    if (results[i].status == EvaluationStatus::pending)
      results[i] = results[first_slot_of_key.at(points[i].key())];
  return results;
}

std::vector<Evaluation> EvaluationLedger::rows_at(double speed_kmh, bool want_pending) const {
  EvaluationFilter filter;
  filter.campaign_id = campaign_id_;
  filter.fingerprint = fingerprint_;
  filter.speed_kmh = speed_kmh;
  std::vector<Evaluation> result;
  // Rows stored before the plausibility rule (or under a looser limit) are held to it too.
  for (auto& stored : store_.evaluations(filter))
    if ((stored.evaluation.status == EvaluationStatus::pending) == want_pending)
      result.push_back(
          with_plausible_uplift(std::move(stored.evaluation), settings_.max_abs_uplift_N));
  return result;
}

std::vector<Evaluation> EvaluationLedger::finished(double speed_kmh) const {
  return rows_at(speed_kmh, false);
}

std::vector<DesignPoint> EvaluationLedger::pending(double speed_kmh) const {
  std::vector<DesignPoint> points;
  for (const auto& e : rows_at(speed_kmh, true)) points.push_back(e.point);
  if (settings_.retry_failed)
    for (const auto& e : rows_at(speed_kmh, false))
      if (e.status == EvaluationStatus::failed && !retried_.count(e.point.key()))
        points.push_back(e.point);
  return points;
}

}  // namespace pantopt::doe
