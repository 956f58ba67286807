// pantopt status --store FILE.db [--json]: the store's evaluations by campaign, with their status
// (ok / failed / pending), uplift or failure message and evaluator fingerprint; for a pending
// evaluation its job id and, when its campaign file runs on Slurm, squeue's state of that job.
// The text shortens fingerprints; --json lists every field of each row (app/evaluation_json.hpp).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "pantopt/app/commands.hpp"
#include "pantopt/app/evaluation_json.hpp"
#include "pantopt/app/json_format.hpp"
#include "pantopt/app/stored_study.hpp"
#include "pantopt/core/error.hpp"
#include "pantopt/core/results_store.hpp"
#include "pantopt/core/slurm_executor.hpp"
#include "pantopt/core/terminal_text.hpp"
#include "pantopt/doe/campaign/campaign_spec.hpp"

namespace pantopt::app {
namespace {

struct StatusOptions {
  std::string store_path;
  bool json = false;
};

// Fingerprints are hashes or evaluator names; the first characters are enough to tell them apart.
constexpr std::size_t kShortFingerprintChars = 12;

std::string short_fingerprint(const std::string& fingerprint) {
  return fingerprint.substr(0, kShortFingerprintChars);
}

struct CampaignStatus {
  CampaignRecord record;
  std::vector<StoredEvaluation> evaluations;
  std::map<EvaluationStatus, std::size_t> counts;
  bool slurm = false;  // its stored campaign file has [executor] kind = "slurm"
};

bool runs_on_slurm(const ResultsStore& store, const CampaignRecord& record) {
  if (record.spec_hash.empty() || record.spec_text.empty()) return false;  // imported
  try {
    const auto dir = std::filesystem::absolute(store.path()).parent_path().string();
    return doe::parse_campaign_spec(record.spec_text, record.name, dir).executor.kind ==
           doe::ExecutorKind::slurm;
  } catch (const Error&) {
    return false;
  }
}

// squeue's state of every pending job of a Slurm campaign, by job id ("" when squeue knows none).
std::map<std::string, std::string> queue_states(const std::vector<CampaignStatus>& campaigns) {
  std::vector<std::string> ids;
  for (const auto& campaign : campaigns)
    if (campaign.slurm)
      for (const auto& stored : campaign.evaluations)
        if (stored.evaluation.status == EvaluationStatus::pending &&
            !stored.evaluation.job_id.empty())
          ids.push_back(stored.evaluation.job_id);
  try {
    return slurm_queue_states(ids);
  } catch (const Error&) {
    return {};
  }
}

std::vector<CampaignStatus> collect(const ResultsStore& store) {
  std::vector<CampaignStatus> campaigns;
  std::map<std::int64_t, std::size_t> index_of_id;
  for (auto& record : store.campaigns()) {
    index_of_id[record.id] = campaigns.size();
    const bool slurm = runs_on_slurm(store, record);
    campaigns.push_back({std::move(record), {}, {}, slurm});
  }
  for (auto& stored : store.evaluations({})) {
    auto& campaign = campaigns.at(index_of_id.at(stored.campaign_id));
    ++campaign.counts[stored.evaluation.status];
    campaign.evaluations.push_back(std::move(stored));
  }
  return campaigns;
}

std::size_t count(const CampaignStatus& campaign, EvaluationStatus status) {
  const auto found = campaign.counts.find(status);
  return found == campaign.counts.end() ? 0 : found->second;
}

// "job 42 RUNNING" for a pending evaluation of a Slurm campaign, else empty.
std::string job_text(const StoredEvaluation& stored, bool slurm,
                     const std::map<std::string, std::string>& states) {
  const Evaluation& e = stored.evaluation;
  if (!slurm || e.status != EvaluationStatus::pending || e.job_id.empty()) return {};
  const auto state = states.find(e.job_id);
  return "job " + e.job_id + " " + (state == states.end() ? "not in squeue" : state->second);
}

nlohmann::json to_json(const StoredEvaluation& stored, bool slurm,
                       const std::map<std::string, std::string>& states) {
  const Evaluation& e = stored.evaluation;
  nlohmann::json scheduler_state;
  if (slurm && e.status == EvaluationStatus::pending && !e.job_id.empty()) {
    const auto state = states.find(e.job_id);
    scheduler_state = state == states.end() ? "not in squeue" : state->second;
  }
  // Every field of the row (app/evaluation_json.hpp), the fingerprint in full, plus the row's id,
  // its point as text and the scheduler's view of a pending job.
  nlohmann::json row = evaluation_json(stored);
  row["id"] = stored.id;
  row["point"] = e.point.describe();
  row["scheduler_state"] = scheduler_state;
  return row;
}

void print_json(const ResultsStore& store, const std::vector<CampaignStatus>& campaigns) {
  const auto states = queue_states(campaigns);
  nlohmann::json list = nlohmann::json::array();
  for (const auto& campaign : campaigns) {
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& stored : campaign.evaluations)
      rows.push_back(to_json(stored, campaign.slurm, states));
    list.push_back({{"name", campaign.record.name},
                    {"ok", count(campaign, EvaluationStatus::ok)},
                    {"failed", count(campaign, EvaluationStatus::failed)},
                    {"pending", count(campaign, EvaluationStatus::pending)},
                    {"evaluations", rows}});
  }
  std::cout << json_text(versioned(nlohmann::json{{"store", store.path()}, {"campaigns", list}}), 2)
            << "\n";
}

std::string outcome(const Evaluation& e) {
  if (e.status == EvaluationStatus::ok && e.uplift_N) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "uplift_N %.2f", *e.uplift_N);
    return buffer;
  }
  return e.message;
}

void print_text(const ResultsStore& store, const std::vector<CampaignStatus>& campaigns) {
  const auto states = queue_states(campaigns);
  if (campaigns.empty()) std::cout << store.path() << ": no campaigns\n";
  for (const auto& campaign : campaigns) {
    std::cout << "campaign '" << terminal_text(campaign.record.name)
              << "': " << campaign.evaluations.size() << " evaluations, "
              << count(campaign, EvaluationStatus::ok) << " ok, "
              << count(campaign, EvaluationStatus::failed) << " failed, "
              << count(campaign, EvaluationStatus::pending) << " pending\n";
    for (const auto& stored : campaign.evaluations) {
      const Evaluation& e = stored.evaluation;
      char head[160];
      std::snprintf(head, sizeof head, "  #%-5lld %-36s %-8s", static_cast<long long>(stored.id),
                    e.point.describe().c_str(), to_string(e.status).c_str());
      const std::string job = job_text(stored, campaign.slurm, states);
      std::cout << head << " " << terminal_text(job.empty() ? outcome(e) : job) << "  ["
                << short_fingerprint(stored.fingerprint) << "]\n";
    }
  }
}

}  // namespace

void add_status_command(CLI::App& app, int& exit_status) {
  auto options = std::make_shared<StatusOptions>();
  auto* command =
      app.add_subcommand("status", "List the stored evaluations by campaign, with their status");
  command->add_option("--store", options->store_path, "Results store (SQLite file)")->required();
  command->add_flag("--json", options->json, "Print one JSON object");
  command->callback([options, &exit_status] {
    const ResultsStore store = open_existing_store(options->store_path);
    const auto campaigns = collect(store);
    if (options->json)
      print_json(store, campaigns);
    else
      print_text(store, campaigns);
    exit_status = 0;
  });
}

}  // namespace pantopt::app
