#include "pantopt/app/campaign_progress.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>

#include "pantopt/app/json_format.hpp"
#include "pantopt/core/number_text.hpp"
#include "pantopt/core/terminal_text.hpp"

namespace pantopt::app {
namespace {

nlohmann::json finite_or_null(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json angle_json(const DesignPoint& point) {
  return point.angle_deg ? nlohmann::json(*point.angle_deg) : nlohmann::json(nullptr);
}

// "0:12", "12:05", "1:02:03".
std::string clock_text(double seconds) {
  const long total = std::lround(std::max(seconds, 0.0));
  char text[32];
  if (total >= 3600)
    std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", total / 3600, total / 60 % 60, total % 60);
  else
    std::snprintf(text, sizeof text, "%ld:%02ld", total / 60, total % 60);
  return text;
}

std::string one_decimal(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", value);
  return text;
}

constexpr const char* kEraseLine = "\r\033[K";

}  // namespace

TextProgress::TextProgress(std::ostream& out) : out_(out), start_(Clock::now()) {}

double TextProgress::seconds_since(Clock::time_point start) const {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string TextProgress::number(double value) const {
  std::ostringstream text;
  text << std::setprecision(significant_digits_) << value;
  return text.str();
}

void TextProgress::write_line(const std::string& text, bool /*event*/) {
  out_ << utc_now_iso8601() << " +" << one_decimal(seconds_since(start_)) << "s " << text
       << std::endl;
}

void TextProgress::on_campaign_started(const std::string& name, const std::string& store_path,
                                       bool resumed) {
  write_line(std::string(resumed ? "resuming" : "starting") + " campaign '" + terminal_text(name) +
                 "' (" + store_path + ")",
             true);
}

void TextProgress::on_run_lock_taken_over(const std::string& previous_holder) {
  write_line("took over the store's run lock from " + terminal_text(previous_holder) +
                 ", which ended without releasing it (killed?)",
             true);
}

void TextProgress::on_design(const doe::CampaignProblem& problem) {
  write_line("initial design: " + std::to_string(problem.initial_angles_deg.size()) +
                 " angles x 2 directions at " + number(problem.speed_kmh) + " km/h",
             true);
}

void TextProgress::on_iteration(int iteration, double speed_kmh, const optimize::Optimum& estimate,
                                int evaluations) {
  write_line("iteration " + std::to_string(iteration) + " at " + number(speed_kmh) +
                 " km/h: estimate " + format_fixed(estimate.angle_deg, 3) + " deg, sd " +
                 format_fixed(estimate.root_sd_deg, 3) + " deg, " + std::to_string(evaluations) +
                 " evaluations" + (estimate.feasible ? "" : " (no angle satisfies the window)"),
             true);
  significant_digits_ = 3;
}

void TextProgress::on_proposal(double speed_kmh, const std::vector<double>& angles_deg) {
  std::string text = "  next at " + number(speed_kmh) + " km/h:";
  for (double a : angles_deg) text += " " + number(a) + " deg";
  write_line(text, true);
}

void TextProgress::on_speed_reopened(double speed_kmh, const std::string& reason) {
  write_line("re-opened " + number(speed_kmh) + " km/h: " + reason, true);
}

void TextProgress::on_evaluation_started(const DesignPoint& point, const std::string& job_id) {
  started_at_[point.key()] = Clock::now();
  write_line("  submitted: " + point.describe() + (job_id.empty() ? "" : " (job " + job_id + ")"),
             false);
}

std::string TextProgress::finished_text(int done, int total, const Evaluation& e) {
  std::string text =
      "  [" + std::to_string(done) + "/" + std::to_string(total) + "] " + e.point.describe() + ": ";
  text += e.ok() ? "uplift " + number(*e.uplift_N) + " N" : "FAILED: " + terminal_text(e.message);
  const auto started = started_at_.find(e.point.key());
  if (started != started_at_.end()) {
    text += " (" + one_decimal(seconds_since(started->second)) + " s)";
    started_at_.erase(started);
  }
  return text;
}

void TextProgress::on_evaluation_finished(int done, int total, const Evaluation& e) {
  write_line(finished_text(done, total, e), false);
}

LiveProgress::LiveProgress(std::ostream& out, int max_parallel, bool tick)
    : TextProgress(out), max_parallel_(max_parallel) {
  if (tick) ticker_ = std::thread([this] { tick_loop(); });
}

LiveProgress::~LiveProgress() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    clear_locked();
  }
  wake_.notify_all();
  if (ticker_.joinable()) ticker_.join();
}

void LiveProgress::tick_loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stopping_) {
    wake_.wait_for(lock, std::chrono::seconds(1));
    if (!stopping_) redraw_locked();
  }
}

std::string LiveProgress::status_line_locked() const {
  if (submitted_ == 0) return {};
  const int open = submitted_ - finished_;
  const int running = max_parallel_ > 0 ? std::min(open, max_parallel_) : open;
  std::string text = "batch " + std::to_string(finished_) + "/" + std::to_string(submitted_) +
                     " done, " + std::to_string(running) + " running, ";
  if (open > running) text += std::to_string(open - running) + " queued, ";
  text += std::to_string(failed_) + " failed";
  if (estimate_deg_)
    text += " | estimate " + format_fixed(*estimate_deg_, 3) + " deg, sd " +
            (estimate_sd_deg_ ? format_fixed(*estimate_sd_deg_, 3) : std::string("inf")) + " deg";
  const double batch_s = seconds_since(batch_start_);
  text += " | " + clock_text(seconds_since(start_)) + " elapsed, ETA ";
  text += finished_ > 0 ? clock_text(batch_s / finished_ * (submitted_ - finished_)) : "?";
  return text;
}

std::string LiveProgress::status_line() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return status_line_locked();
}

void LiveProgress::redraw_locked() {
  if (submitted_ <= finished_) return;  // no batch running
  const std::string line = status_line_locked();
  out_ << kEraseLine << line << std::flush;
  drawn_ = true;
}

void LiveProgress::clear_locked() {
  if (!drawn_) return;
  out_ << kEraseLine << std::flush;
  drawn_ = false;
}

void LiveProgress::write_line(const std::string& text, bool event) {
  // Lines of single evaluations are in the status line; other events become lines of their own.
  const std::lock_guard<std::mutex> lock(mutex_);
  if (event) {
    clear_locked();
    out_ << text << std::endl;
  }
  redraw_locked();
}

void LiveProgress::on_iteration(int iteration, double speed_kmh, const optimize::Optimum& estimate,
                                int evaluations) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    estimate_deg_ = estimate.angle_deg;
    estimate_sd_deg_ = std::isfinite(estimate.root_sd_deg)
                           ? std::optional<double>(estimate.root_sd_deg)
                           : std::nullopt;
  }
  TextProgress::on_iteration(iteration, speed_kmh, estimate, evaluations);
}

void LiveProgress::on_evaluation_started(const DesignPoint& point, const std::string& job_id) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (submitted_ == finished_) {  // the first job of a new batch
      submitted_ = finished_ = failed_ = 0;
      batch_start_ = Clock::now();
    }
    ++submitted_;
  }
  TextProgress::on_evaluation_started(point, job_id);
}

void LiveProgress::on_evaluation_finished(int done, int total, const Evaluation& e) {
  const std::string text = finished_text(done, total, e);
  const std::lock_guard<std::mutex> lock(mutex_);
  ++finished_;
  // A re-attached job of an earlier run was never started here: count it in the batch.
  if (finished_ > submitted_) submitted_ = finished_;
  if (!e.ok()) {
    ++failed_;
    clear_locked();
    out_ << text << std::endl;
  }
  if (finished_ == submitted_) {  // the batch is over: no status line under what follows
    clear_locked();
  } else {
    redraw_locked();
  }
}

void LiveProgress::on_campaign_finished(const doe::CampaignResult& /*result*/) {
  const std::lock_guard<std::mutex> lock(mutex_);
  clear_locked();
}

void JsonLinesProgress::write(nlohmann::json event) {
  event["time"] = utc_now_iso8601();
  event["elapsed_s"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  out_ << json_text(versioned(event)) << std::endl;
}

void JsonLinesProgress::on_campaign_started(const std::string& name, const std::string& store_path,
                                            bool resumed) {
  write({{"event", "campaign_started"},
         {"campaign", name},
         {"store", store_path},
         {"resumed", resumed}});
}

void JsonLinesProgress::on_run_lock_taken_over(const std::string& previous_holder) {
  write({{"event", "run_lock_taken_over"}, {"previous_holder", previous_holder}});
}

void JsonLinesProgress::on_design(const doe::CampaignProblem& problem) {
  write({{"event", "design"},
         {"angles_deg", problem.initial_angles_deg},
         {"speed_kmh", problem.speed_kmh}});
}

void JsonLinesProgress::on_iteration(int iteration, double speed_kmh,
                                     const optimize::Optimum& estimate, int evaluations) {
  write({{"event", "iteration"},
         {"iteration", iteration},
         {"speed_kmh", speed_kmh},
         {"angle_deg", estimate.angle_deg},
         {"sd_deg", finite_or_null(estimate.root_sd_deg)},
         {"evaluations", evaluations},
         {"feasible", estimate.feasible},
         {"solve_status", optimize::to_string(estimate.solve_status)}});
}

void JsonLinesProgress::on_proposal(double speed_kmh, const std::vector<double>& angles_deg) {
  write({{"event", "proposal"}, {"speed_kmh", speed_kmh}, {"angles_deg", angles_deg}});
}

void JsonLinesProgress::on_speed_reopened(double speed_kmh, const std::string& reason) {
  write({{"event", "speed_reopened"}, {"speed_kmh", speed_kmh}, {"reason", reason}});
}

void JsonLinesProgress::on_evaluation_started(const DesignPoint& point, const std::string& job_id) {
  write({{"event", "evaluation_started"},
         {"angle_deg", angle_json(point)},
         {"direction", to_string(point.direction)},
         {"speed_kmh", point.speed_kmh},
         {"job_id", job_id}});
}

void JsonLinesProgress::on_evaluation_finished(int done, int total, const Evaluation& e) {
  write({{"event", "evaluation_finished"},
         {"done", done},
         {"total", total},
         {"angle_deg", angle_json(e.point)},
         {"direction", to_string(e.point.direction)},
         {"speed_kmh", e.point.speed_kmh},
         {"status", to_string(e.status)},
         {"uplift_N", e.uplift_N ? nlohmann::json(*e.uplift_N) : nlohmann::json(nullptr)},
         {"message", e.message}});
}

void JsonLinesProgress::on_campaign_finished(const doe::CampaignResult& result) {
  write({{"event", "campaign_finished"},
         {"speed_kmh", result.speed_kmh},
         {"verified", result.verified},
         {"stop_code", doe::to_string(result.stop)},
         {"stop_reason", result.stop_reason},
         // No fit yet (stopped in the design): no angle, as in run --json.
         {"angle_deg", result.iterations.empty() ? nlohmann::json(nullptr)
                                                 : nlohmann::json(result.optimum.angle_deg)},
         {"evaluations", result.evaluations}});
}

}  // namespace pantopt::app
