// pantopt run CAMPAIGN.toml [--json] [--log-format plain|json] [--quiet] [--retry-failed]
// [--cancel-on-exit]:
// a DOE campaign from its initial design to a verified optimum, resumable: every finished
// evaluation in the store is reused (doe::run_campaign), failed ones too unless --retry-failed.
// Exit status 1 when the campaign stopped because too many evaluations failed ([evaluator]
// max_failure_fraction). SIGINT, SIGTERM and SIGHUP stop it with one line on stderr and exit status
// 128 + signal (130, 143, 129): the local executor ends its running pipelines' process groups
// (SIGTERM, kill_grace_s, SIGKILL) and leaves their rows pending; a Slurm executor leaves its jobs
// running for the next run to re-attach, or cancels them (--cancel-on-exit).
// --json: one object; for several speeds {"answers": [...], "campaign", ...} (campaign_report.hpp).
// Progress (app/campaign_progress.hpp): plain lines with time stamps, or on a terminal (and TERM
// not "dumb") one live status line; --log-format json: JSON lines; --quiet: none (only the answer
// and errors).
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <csignal>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <memory>
#include <utility>

#include "pantopt/app/campaign_progress.hpp"
#include "pantopt/app/campaign_report.hpp"
#include "pantopt/app/commands.hpp"
#include "pantopt/app/json_format.hpp"
#include "pantopt/core/executor.hpp"
#include "pantopt/doe/campaign/run_campaign.hpp"

namespace pantopt::app {
namespace {

struct RunOptions {
  std::string campaign_path;
  bool json = false;
  std::string log_format = "plain";
  bool quiet = false;
  bool retry_failed = false;
  bool cancel_on_exit = false;  // slurm: scancel this run's jobs on SIGINT/SIGTERM
};

extern "C" void stop_on_signal(int signal) { request_batch_stop(signal); }

// SIGINT, SIGTERM and SIGHUP stop the run at the executor's next poll (executor.hpp): local
// pipelines are ended, Slurm jobs left running (or cancelled with --cancel-on-exit).
void catch_stop_signals() {
  struct sigaction action {};
  action.sa_handler = stop_on_signal;
  action.sa_flags = SA_RESTART;
  sigemptyset(&action.sa_mask);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaction(sig, &action, nullptr);
}

std::string signal_label(int signal) {
  switch (signal) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    case SIGHUP:
      return "SIGHUP";
    default:
      return "a signal";
  }
}

bool is_terminal(const std::ostream& out) {
  const int fd = &out == &std::cout ? STDOUT_FILENO : STDERR_FILENO;
  const char* term = std::getenv("TERM");
  return ::isatty(fd) == 1 && !(term && std::strcmp(term, "dumb") == 0);
}

std::unique_ptr<doe::CampaignObserver> make_progress(const RunOptions& options,
                                                     const doe::CampaignSpec& spec,
                                                     std::ostream& out) {
  if (options.quiet) return nullptr;
  if (options.log_format == "json") return std::make_unique<JsonLinesProgress>(out);
  if (is_terminal(out)) return std::make_unique<LiveProgress>(out, spec.executor.max_parallel);
  return std::make_unique<TextProgress>(out);
}

int run_campaign(const RunOptions& options) {
  doe::CampaignSpec spec = doe::load_campaign_spec(options.campaign_path);
  const bool slurm = spec.executor.kind == doe::ExecutorKind::slurm;
  spec.executor.slurm.cancel_on_stop = options.cancel_on_exit;
  catch_stop_signals();
  // Plain progress shares stdout with the text result; JSON progress lines, and any progress with
  // --json, go to stderr, so that stdout holds one format.
  const bool progress_on_stderr = options.json || options.log_format == "json";
  auto progress = make_progress(options, spec, progress_on_stderr ? std::cerr : std::cout);
  nlohmann::json::array_t results;
  const auto document = [&](const doe::CampaignResult& result, double speed_kmh) {
    return json_text(to_json(result, spec, speed_kmh));
  };
  doe::CampaignRunOptions run_options;
  run_options.retry_failed = options.retry_failed;
  doe::CampaignRun run;
  try {
    run = doe::run_campaign(
        spec, progress.get(), document,
        [&](const doe::SpeedResult& done) {
          if (options.json)
            results.push_back(to_json(done.result, spec, done.speed_kmh));
          else
            print_campaign_result(std::cout, done.result, spec, done.speed_kmh);
        },
        run_options);
  } catch (const BatchInterrupted&) {
    progress.reset();  // a live status line is cleared before the message
    const int signal = batch_stop_signal() > 0 ? batch_stop_signal() : SIGINT;
    const std::string what = "pantopt run: interrupted by " + signal_label(signal) + "; ";
    if (!slurm)
      std::cerr << what
                << "ended the running pipelines (their points stay pending; the next `pantopt "
                   "run` of this file evaluates them)\n";
    else
      std::cerr << what
                << (options.cancel_on_exit
                        ? "cancelled (scancel) the Slurm jobs this run was following\n"
                        : "the Slurm jobs keep running and the next `pantopt run` of this file "
                          "re-attaches to them\n");
    return 128 + signal;
  }
  // One speed: its object; several: one object with the per-speed objects in "answers".
  if (options.json) {
    const nlohmann::json document = spec.problem.speeds_kmh.size() == 1 && results.size() == 1
                                        ? std::move(results.front())
                                        : campaign_json(spec, std::move(results));
    std::cout << json_text(versioned(document), 2) << "\n";
  }
  // An unverified answer is still an answer (exit 0); a pipeline that keeps failing is not.
  for (const auto& speed : run.speeds)
    if (speed.result.stop == doe::StopReason::too_many_failures) return 1;
  return 0;
}

}  // namespace

void add_run_command(CLI::App& app, int& exit_status) {
  auto options = std::make_shared<RunOptions>();
  auto* command = app.add_subcommand(
      "run", "Run a DOE campaign file to a verified optimum (resumes from the store)");
  command->add_option("campaign", options->campaign_path, "Campaign file (TOML)")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_flag("--json", options->json,
                    "Print one final JSON object on stdout (progress goes to stderr)");
  command
      ->add_option("--log-format", options->log_format,
                   "Progress as plain text lines (default; time-stamped off a terminal, one live "
                   "status line on it) or one JSON object per event on stderr (json)")
      ->check(CLI::IsMember({"plain", "json"}));
  command->add_flag("--quiet", options->quiet,
                    "No progress: print only the final answer (and errors)");
  command->add_flag("--retry-failed", options->retry_failed,
                    "Evaluate the campaign's failed points again (once each), e.g. after the "
                    "pipeline was fixed");
  command->add_flag("--cancel-on-exit", options->cancel_on_exit,
                    "With [executor] kind = \"slurm\": on SIGINT/SIGTERM, scancel the jobs this "
                    "run follows (default: leave them running for the next run to re-attach)");
  command->callback([options, &exit_status] { exit_status = run_campaign(*options); });
}

}  // namespace pantopt::app
