// Campaign progress printers for `pantopt run`: CampaignObservers (doe/campaign_observer.hpp)
// that write each event as it happens, every line flushed at once (a Slurm log file follows the
// campaign).
//
//  - TextProgress: plain lines, each prefixed with the UTC time (ISO 8601, ms) and the time since
//    the run started: "2026-12-16T23:59:01.123Z +12.3s   submitted: angle 5 deg, downstream,
//    350 km/h (job 3)", "... +14.5s   [3/8] angle 5 deg, downstream, 350 km/h: uplift 36.6 N
//    (2.2 s)", "iteration 2 at 350 km/h: estimate ...", "  next at 350 km/h: 4.8 deg" (written
//    when proposed, before the batch runs), "re-opened 300 km/h: verified at ... by a fit without
//    a nugget; ..." (a campaign over speeds). "submitted" is when the job was handed to the
//    executor (queued behind max_parallel running ones, or in Slurm's queue); the finished line's
//    seconds count from then. It never changes the
//    stream's format flags: it formats its own numbers, with 6 significant digits until its first
//    iteration line and 3 after it.
//  - LiveProgress: for a terminal. The same lines without the time stamp for the campaign, the
//    design, iterations, proposals and failed evaluations, and one status line redrawn in place
//    ('\r', erase to the end of line) while a batch runs, every second and at each event:
//    "batch 3/8 done, 2 running, 3 queued, 1 failed | estimate 4.812 deg, sd 0.120 deg | 0:12
//    elapsed, ETA 0:20" (running: handed to the executor and not finished, at most the executor's
//    max_parallel, the rest queued; ETA: the batch's rate so far times what is left of it). The
//    status line is erased when the batch ends.
//  - JsonLinesProgress: one JSON object per event and line, {"event": "iteration", "time":
//    "2026-...Z", "elapsed_s": 12.3, ...}, for programs that follow a campaign.
//
// Example:
//   #include <iostream>
//   #include "pantopt/doe/campaign/run_campaign.hpp"
//   TextProgress progress(std::cout);  // or LiveProgress(std::cout), JsonLinesProgress(std::cerr)
//   doe::run_campaign(doe::load_campaign_spec("paper-350.toml"), &progress,
//                     [](const doe::CampaignResult&, double) { return std::string("{}"); });
#pragma once

#include <chrono>
#include <condition_variable>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <thread>
#include <vector>

#include "pantopt/doe/campaign_observer.hpp"

namespace pantopt::app {

class TextProgress : public doe::CampaignObserver {
 public:
  explicit TextProgress(std::ostream& out);
  void on_campaign_started(const std::string& name, const std::string& store_path,
                           bool resumed) override;
  void on_run_lock_taken_over(const std::string& previous_holder) override;
  void on_design(const doe::CampaignProblem& problem) override;
  void on_iteration(int iteration, double speed_kmh, const optimize::Optimum& estimate,
                    int evaluations) override;
  void on_proposal(double speed_kmh, const std::vector<double>& angles_deg) override;
  void on_evaluation_started(const DesignPoint& point, const std::string& job_id) override;
  void on_evaluation_finished(int done, int total, const Evaluation& evaluation) override;
  void on_speed_reopened(double speed_kmh, const std::string& reason) override;

 protected:
  using Clock = std::chrono::steady_clock;
  // Writes one whole line (text without its '\n') and flushes it; `event` is false for the lines
  // of single evaluations, which LiveProgress shows in its status line instead.
  virtual void write_line(const std::string& text, bool event);
  std::string number(double value) const;  // general format, significant_digits_
  double seconds_since(Clock::time_point start) const;
  // "  [3/8] angle 5 deg, downstream, 350 km/h: uplift 36.6 N (2.2 s)"
  std::string finished_text(int done, int total, const Evaluation& evaluation);

  std::ostream& out_;
  Clock::time_point start_;

 private:
  int significant_digits_ = 6;
  std::map<std::string, Clock::time_point> started_at_;  // by point key
};

class LiveProgress : public TextProgress {
 public:
  // `max_parallel`: the executor's jobs at once (0: unknown, none shown as queued); `tick`:
  // redraw the status line every second from a thread of its own (off in tests).
  explicit LiveProgress(std::ostream& out, int max_parallel = 0, bool tick = true);
  ~LiveProgress() override;
  LiveProgress(const LiveProgress&) = delete;
  LiveProgress& operator=(const LiveProgress&) = delete;

  void on_iteration(int iteration, double speed_kmh, const optimize::Optimum& estimate,
                    int evaluations) override;
  void on_evaluation_started(const DesignPoint& point, const std::string& job_id) override;
  void on_evaluation_finished(int done, int total, const Evaluation& evaluation) override;
  void on_campaign_finished(const doe::CampaignResult& result) override;

  // The status line as it would be drawn now (empty before the first batch; the last batch's
  // counts once it is over, though it is no longer drawn).
  std::string status_line() const;

 protected:
  void write_line(const std::string& text, bool event) override;

 private:
  std::string status_line_locked() const;
  void redraw_locked();
  void clear_locked();
  void tick_loop();

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  bool drawn_ = false;  // a status line is on the terminal
  int max_parallel_ = 0;
  int submitted_ = 0, finished_ = 0, failed_ = 0;
  Clock::time_point batch_start_;
  std::optional<double> estimate_deg_, estimate_sd_deg_;
  std::thread ticker_;
};

class JsonLinesProgress : public doe::CampaignObserver {
 public:
  explicit JsonLinesProgress(std::ostream& out)
      : out_(out), start_(std::chrono::steady_clock::now()) {}
  void on_campaign_started(const std::string& name, const std::string& store_path,
                           bool resumed) override;
  void on_run_lock_taken_over(const std::string& previous_holder) override;
  void on_design(const doe::CampaignProblem& problem) override;
  void on_iteration(int iteration, double speed_kmh, const optimize::Optimum& estimate,
                    int evaluations) override;
  void on_proposal(double speed_kmh, const std::vector<double>& angles_deg) override;
  void on_evaluation_started(const DesignPoint& point, const std::string& job_id) override;
  void on_evaluation_finished(int done, int total, const Evaluation& evaluation) override;
  void on_campaign_finished(const doe::CampaignResult& result) override;
  void on_speed_reopened(double speed_kmh, const std::string& reason) override;

 private:
  // Adds "time" and "elapsed_s", writes the object as one line and flushes it.
  void write(nlohmann::json event);

  std::ostream& out_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace pantopt::app
