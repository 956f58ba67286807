#include "pantopt/doe/design_check.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "pantopt/core/design_point.hpp"
#include "pantopt/core/error.hpp"
#include "pantopt/core/number_text.hpp"
#include "pantopt/doe/direction_models.hpp"
#include "pantopt/doe/speed_model.hpp"

namespace pantopt::doe {
namespace {

// A stand-in uplift, N: smooth, different in each direction, crossing inside +-17 deg, and
// scaled with the dynamic pressure like the real one (the model over speed fits U / q).
double stand_in_uplift_N(double angle_deg, Direction direction, double speed_kmh) {
  const double scale = (speed_kmh / 350.0) * (speed_kmh / 350.0);
  // Not a polynomial: a Kriging trend of the same degree would fit it without residuals.
  const double curve = 0.01 * angle_deg * angle_deg + 0.3 * std::sin(angle_deg / 3.0);
  return scale * (direction == Direction::downstream ? 13.0 + 3.5 * angle_deg + curve
                                                     : 84.0 - 3.4 * angle_deg - curve);
}

}  // namespace

std::string initial_design_problem(const std::vector<CampaignProblem>& problems) {
  if (problems.empty()) return "no speed to run";
  const CampaignProblem& shared = problems.front();
  const auto [lowest, highest] = std::minmax_element(
      problems.begin(), problems.end(),
      [](const CampaignProblem& a, const CampaignProblem& b) { return a.speed_kmh < b.speed_kmh; });
  std::vector<double> speeds_kmh = {lowest->speed_kmh};
  if (problems.size() > 1) speeds_kmh.push_back(highest->speed_kmh);
  // Its speed-squared terms are the constant and the linear one again at two speeds, and the
  // campaign cannot get past its first fit to evaluate a third.
  if (problems.size() > 1 && shared.surrogate.kind == surrogate::ModelKind::quadratic)
    return "the [surrogate] settings cannot fit it: a quadratic least-squares model over angle "
           "and speed needs evaluations at three speeds or more, and the initial design is "
           "evaluated at two (the lowest and the highest requested speed): use model = "
           "\"kriging\" or \"linear\" for a campaign over several speeds";

  // The store keeps one row per point (angles to 1e-6 deg, angle_key()): a generated design over
  // a range narrower than that has fewer points than angles.
  std::map<std::string, double> by_key;
  for (double angle_deg : shared.initial_angles_deg) {
    const auto [at, added] = by_key.emplace(angle_key(angle_deg), angle_deg);
    if (!added)
      return "its angles " + format_round_trip(at->second) + " and " +
             format_round_trip(angle_deg) +
             " are one point (the store tells angles apart to 1e-6 deg): widen [problem] "
             "angle_deg or give fewer design points";
  }

  const std::string cannot_fit = "the [surrogate] settings cannot fit it: ";
  const std::string remedy = "; add angles to [design], or choose another [surrogate] model";
  if (problems.size() == 1 && by_key.size() < minimum_angles(shared.surrogate))
    return cannot_fit + std::to_string(by_key.size()) + " distinct angle(s), and the " +
           surrogate::to_string(shared.surrogate.kind) +
           " model of each direction needs at least " +
           std::to_string(minimum_angles(shared.surrogate)) + remedy;

  std::vector<Evaluation> design;
  for (double speed_kmh : speeds_kmh)
    for (double angle_deg : shared.initial_angles_deg)
      for (Direction direction : kDirections) {
        Evaluation e;
        e.point = {angle_deg, direction, speed_kmh};
        e.status = EvaluationStatus::ok;
        e.uplift_N = stand_in_uplift_N(angle_deg, direction, speed_kmh);
        design.push_back(std::move(e));
      }
  try {
    fit_speed_models(design, speed_model_settings(shared));
  } catch (const Error& e) {
    return cannot_fit + e.what() + remedy;
  }
  return {};
}

}  // namespace pantopt::doe
