// MismatchModel: the mismatch D = U_down - U_up of both directions' surrogates at one set of extra
// inputs (e.g. the speed), as a function of the baffle angle: its mean, sd and slope.
//
// It refers to the two surrogates (they must outlive it) and appends the extra inputs after the
// angle in every surrogate input vector.
//
// Example:
//   #include "pantopt/core/evaluation_csv.hpp"
//   #include "pantopt/doe/direction_models.hpp"
//   const DirectionModels models =
//       fit_direction_models(read_evaluations_csv("uplift_350kmh.csv"), 350.0, {});
//   MismatchModel d(models.model(Direction::downstream), models.model(Direction::upstream), {});
//   MismatchPrediction p = d.predict(4.75);   // p.mean_N, p.sd_N, p.slope_N_per_deg
#pragma once

#include <vector>

#include "pantopt/surrogate/surrogate.hpp"

namespace pantopt::doe {

struct MismatchPrediction {
  double mean_N = 0.0;           // m_down - m_up
  double sd_N = 0.0;             // sqrt(s2_down + s2_up)
  double slope_N_per_deg = 0.0;  // d(m_down - m_up)/d angle
};

class MismatchModel {
 public:
  MismatchModel(const surrogate::Surrogate& down, const surrogate::Surrogate& up,
                std::vector<double> extra_inputs);

  MismatchPrediction predict(double angle_deg) const;
  // predict() at every angle by one predict_batch() call per surrogate (for grid scans).
  std::vector<MismatchPrediction> predict_all(const std::vector<double>& angles_deg) const;
  // A surrogate's input vector: the angle, then the extra inputs.
  std::vector<double> input(double angle_deg) const;
  // sqrt of the sum of both surrogates' noise variances (0 without a nugget).
  double noise_sd_N() const;

  const surrogate::Surrogate& down() const { return down_; }
  const surrogate::Surrogate& up() const { return up_; }
  const std::vector<double>& extra_inputs() const { return extra_inputs_; }

 private:
  const surrogate::Surrogate& down_;
  const surrogate::Surrogate& up_;
  std::vector<double> extra_inputs_;
};

}  // namespace pantopt::doe
