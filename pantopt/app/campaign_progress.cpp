#include "pantopt/app/campaign_progress.hpp"

#include "pantopt/core/terminal_text.hpp"

#include <cmath>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

namespace pantopt::app {
namespace {

std::string fixed3(double value) {
  std::ostringstream text;
  text << std::fixed << std::setprecision(3) << value;
  return text.str();
}

nlohmann::json finite_or_null(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json angle_json(const DesignPoint& point) {
  return point.angle_deg ? nlohmann::json(*point.angle_deg) : nlohmann::json(nullptr);
}

void write_line(std::ostream& out, const nlohmann::json& event) {
  out << event.dump() << std::endl;
}

}  // namespace

std::string TextProgress::number(double value) const {
  std::ostringstream text;
  text << std::setprecision(significant_digits_) << value;
  return text.str();
}

void TextProgress::on_campaign_started(const std::string& name, const std::string& store_path,
                                       bool resumed) {
  out_ << (resumed ? "resuming" : "starting") << " campaign '" << terminal_text(name) << "' ("
       << store_path << ")\n";
}

void TextProgress::on_design(const doe::CampaignProblem& problem) {
  out_ << "initial design: " << problem.initial_angles_deg.size() << " angles x 2 directions at "
       << number(problem.speed_kmh) << " km/h\n";
}

void TextProgress::on_iteration(int iteration, double speed_kmh, const optimize::Optimum& estimate,
                                int evaluations) {
  out_ << "iteration " << iteration << " at " << number(speed_kmh) << " km/h: estimate "
       << fixed3(estimate.angle_deg) << " deg, sd " << fixed3(estimate.root_sd_deg) << " deg, "
       << evaluations << " evaluations"
       << (estimate.feasible ? "" : " (no angle satisfies the window)") << std::endl;
  significant_digits_ = 3;
}

void TextProgress::on_proposal(double speed_kmh, const std::vector<double>& angles_deg) {
  out_ << "  next at " << number(speed_kmh) << " km/h:";
  for (double a : angles_deg) out_ << " " << number(a) << " deg";
  out_ << "\n";
}

void TextProgress::on_evaluation_finished(int done, int total, const Evaluation& e) {
  out_ << "  [" << done << "/" << total << "] " << e.point.describe() << ": ";
  if (e.ok())
    out_ << "uplift " << number(*e.uplift_N) << " N";
  else
    out_ << "FAILED: " << terminal_text(e.message);
  out_ << std::endl;
}

void JsonLinesProgress::on_campaign_started(const std::string& name, const std::string& store_path,
                                            bool resumed) {
  write_line(out_, {{"event", "campaign_started"},
                    {"campaign", name},
                    {"store", store_path},
                    {"resumed", resumed}});
}

void JsonLinesProgress::on_design(const doe::CampaignProblem& problem) {
  write_line(out_, {{"event", "design"},
                    {"angles_deg", problem.initial_angles_deg},
                    {"speed_kmh", problem.speed_kmh}});
}

void JsonLinesProgress::on_iteration(int iteration, double speed_kmh,
                                     const optimize::Optimum& estimate, int evaluations) {
  write_line(out_, {{"event", "iteration"},
                    {"iteration", iteration},
                    {"speed_kmh", speed_kmh},
                    {"angle_deg", estimate.angle_deg},
                    {"sd_deg", finite_or_null(estimate.root_sd_deg)},
                    {"evaluations", evaluations},
                    {"feasible", estimate.feasible},
                    {"solve_status", optimize::to_string(estimate.solve_status)}});
}

void JsonLinesProgress::on_proposal(double speed_kmh, const std::vector<double>& angles_deg) {
  write_line(out_, {{"event", "proposal"}, {"speed_kmh", speed_kmh}, {"angles_deg", angles_deg}});
}

void JsonLinesProgress::on_evaluation_started(const DesignPoint& point, const std::string& job_id) {
  write_line(out_, {{"event", "evaluation_started"},
                    {"angle_deg", angle_json(point)},
                    {"direction", to_string(point.direction)},
                    {"speed_kmh", point.speed_kmh},
                    {"job_id", job_id}});
}

void JsonLinesProgress::on_evaluation_finished(int done, int total, const Evaluation& e) {
  write_line(out_,
             {{"event", "evaluation_finished"},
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
  write_line(out_, {{"event", "campaign_finished"},
                    {"speed_kmh", result.speed_kmh},
                    {"verified", result.verified},
                    {"stop_code", doe::to_string(result.stop)},
                    {"stop_reason", result.stop_reason},
                    {"angle_deg", result.optimum.angle_deg},
                    {"evaluations", result.evaluations}});
}

}  // namespace pantopt::app
