// Report content: what `pantopt report` shows of one stored campaign, computed from the store
// alone (read-only: nothing is recorded) with the code `fit`, `optimize` and `sweep` use.
//
// - the problem: stored_study.hpp's study_problem() of the campaign and speed_answer.hpp's
//   resolve_problem() with no option given (the campaign's own problem, or the paper's defaults
//   for an imported table);
// - per campaign speed: SpeedAnswers::at(V) (the per-speed fit when every evaluation is at V,
//   else the uplift-coefficient model), its band, doe::verify() with the campaign's tolerance
//   (over several speeds with the smallest noise floor of the speeds, as the runner does), the
//   surrogates' mean and sd on a grid of kReportGridPoints angles, the mismatch D = U_down - U_up,
//   the fits' summaries, and leave-one-out predictions of the per-speed fit (each sample
//   predicted by a fit to the others, hyperparameters estimated again);
// - convergence: the store keeps no iterations, so the estimate is replayed from the stored
//   order: the finished evaluations in the order they were submitted (row ids), refitted after
//   the initial design and after every further pair of evaluations (the runner evaluates both
//   directions of an angle together), against the evaluations spent (failed ones count);
// - over speed, when the campaign has several speeds: SpeedAnswers::at() on a grid of speeds
//   between the lowest and highest (and at each campaign speed), with the band and the window.
// A part that cannot be computed (too few successful evaluations, ...) carries its reason instead.
//
// Example:
//   ReportRequest request;
//   request.store_path = "paper-350.db";
//   ReportContent content = collect_report_content(request);  // throws pantopt::Error
//   std::size_t evaluated = content.evaluations.size();
//   bool spans_speeds = !content.sweep.empty();
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "pantopt/app/speed_answer.hpp"
#include "pantopt/app/stored_study.hpp"
#include "pantopt/core/results_store.hpp"
#include "pantopt/doe/campaign/campaign_spec.hpp"
#include "pantopt/doe/verification.hpp"
#include "pantopt/surrogate/surrogate.hpp"

namespace pantopt::app {

inline constexpr int kReportGridPoints = 341;     // angles of the curves (0.1 deg over -17..17)
inline constexpr int kReportSweepIntervals = 30;  // speeds of the sweep between min and max

struct ReportRequest {
  std::string store_path;
  std::string campaign;  // empty: the store's only campaign
};

struct CurvePoint {
  double angle_deg = 0.0;
  double mean_N = 0.0;
  double sd_N = 0.0;
};

struct LooPoint {
  double angle_deg = 0.0;
  double evaluated_N = 0.0;
  double predicted_N = 0.0;
  double sd_N = 0.0;
};

struct DirectionPart {
  std::vector<CurvePoint> curve;                 // the answer's surrogate on the grid
  std::optional<surrogate::FitSummary> fit;      // the answer's surrogate
  std::vector<LooPoint> loo;                     // per-speed fit, refitted without each sample
  std::optional<surrogate::FitSummary> loo_fit;  // the per-speed fit's own summary (closed form)
  std::string loo_error;                         // why there is no leave-one-out
};

struct SpeedPart {
  double speed_kmh = 0.0;
  std::optional<SpeedAnswer> answer;
  std::string error;  // why there is no answer
  std::optional<AngleBand> band;
  bool band_contiguous = true;
  std::optional<doe::Verification> verification;
  double tolerance_deg = 0.0;
  std::array<DirectionPart, 2> directions;  // index(Direction)
  std::vector<CurvePoint> mismatch;         // D = U_down - U_up on the grid
};

struct ConvergenceStep {
  int evaluations = 0;  // finished evaluations spent so far, failed ones included
  int failed = 0;
  double speed_kmh = 0.0;
  double angle_deg = 0.0;
  double root_sd_deg = 0.0;
  bool feasible = false;
};

struct SweepPoint {
  double speed_kmh = 0.0;
  bool campaign_speed = false;
  optimize::Optimum optimum;
  double static_uplift_N = 0.0;
  std::optional<AngleBand> band;
};

struct ReportContent {
  std::string store_path;
  CampaignRecord campaign;
  std::optional<doe::CampaignSpec> spec;  // when the stored text is a campaign file
  StudyProblem study;
  ResolvedProblem problem;
  std::vector<StoredEvaluation> evaluations;  // every row of the campaign, in row-id order
  std::vector<SpeedPart> speeds;
  std::vector<ConvergenceStep> convergence;
  std::string convergence_note;  // how the steps were derived
  std::vector<SweepPoint> sweep;
  std::string sweep_error;
  std::vector<std::string> warnings;  // e.g. extrapolation in speed
  std::string generated_at;           // UTC
};

// Throws pantopt::Error when the store does not exist, holds no such campaign, or holds several
// campaigns and none was named.
ReportContent collect_report_content(const ReportRequest& request);

}  // namespace pantopt::app
