// Campaign progress printers for `pantopt run`: CampaignObservers (doe/campaign_observer.hpp)
// that write each event as it happens.
//
//  - TextProgress: plain lines ("initial design: ...",
//    "  [3/8] angle 5 deg, downstream, 350 km/h: uplift 36.6 N",
//    "iteration 2 at 350 km/h: estimate ...", "  next at 350 km/h: 4.8 deg"). It never changes
//    the stream's format flags: it formats its own numbers, with 6 significant digits until its
//    first iteration line and 3 after it.
//  - JsonLinesProgress: one JSON object per event and line, {"event": "iteration", ...}, for
//    programs that follow a campaign.
//
// Example:
//   #include <iostream>
//   #include "pantopt/doe/campaign/run_campaign.hpp"
//   TextProgress progress(std::cout);  // or JsonLinesProgress(std::cerr)
//   doe::run_campaign(doe::load_campaign_spec("paper-350.toml"), &progress,
//                     [](const doe::CampaignResult&, double) { return std::string("{}"); });
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "pantopt/doe/campaign_observer.hpp"

namespace pantopt::app {

class TextProgress : public doe::CampaignObserver {
 public:
  explicit TextProgress(std::ostream& out) : out_(out) {}
  void on_campaign_started(const std::string& name, const std::string& store_path,
                           bool resumed) override;
  void on_design(const doe::CampaignProblem& problem) override;
  void on_iteration(int iteration, double speed_kmh, const optimize::Optimum& estimate,
                    int evaluations) override;
  void on_proposal(double speed_kmh, const std::vector<double>& angles_deg) override;
  void on_evaluation_finished(int done, int total, const Evaluation& evaluation) override;

 private:
  std::string number(double value) const;  // general format, significant_digits_

  std::ostream& out_;
  int significant_digits_ = 6;
};

class JsonLinesProgress : public doe::CampaignObserver {
 public:
  explicit JsonLinesProgress(std::ostream& out) : out_(out) {}
  void on_campaign_started(const std::string& name, const std::string& store_path,
                           bool resumed) override;
  void on_design(const doe::CampaignProblem& problem) override;
  void on_iteration(int iteration, double speed_kmh, const optimize::Optimum& estimate,
                    int evaluations) override;
  void on_proposal(double speed_kmh, const std::vector<double>& angles_deg) override;
  void on_evaluation_started(const DesignPoint& point, const std::string& job_id) override;
  void on_evaluation_finished(int done, int total, const Evaluation& evaluation) override;
  void on_campaign_finished(const doe::CampaignResult& result) override;

 private:
  std::ostream& out_;
};

}  // namespace pantopt::app
