// Speed model: the aerodynamic uplift of each running direction at any train speed, from stored
// evaluations at one or more speeds, through the uplift coefficient C = U / q (m^2, N per Pa),
// q = rho v^2 / 2 the dynamic pressure (pantograph::dynamic_pressure_Pa(), the one formula).
//
//  - one stored speed V0 (SpeedModelKind::one_speed): C over the angle alone, so
//    U(angle, V) = q(V) C(angle), the v^2 scaling. It ASSUMES that C does not depend on speed
//    (no Reynolds or Mach effect); assumptions() says so and every answer built on it must too.
//    C is the surrogate fitted to the uplifts at V0 (the same samples and fit as
//    fit_direction_models()) divided by q(V0): Kriging and least squares are equivariant to a
//    scaling of the outputs, so this is the fit of C, and at V0 it is exactly the per-speed model.
//  - two or more stored speeds (SpeedModelKind::angle_and_speed): C over (angle, speed), the
//    speed a surrogate input, with the settings' trend_with_speed (default linear: the trend then
//    carries the speed dependence between the stored speeds). Each direction needs evaluations at
//    two speeds or more. Repeated (angle, speed) points are averaged into one sample.
//    Noise (settings.noise, SpeedNoise): a nugget, when the surrogate settings fit one (estimated,
//    fixed, or chosen by nugget "auto"), gives each sample a noise variance in C of known shape
//    and fitted level (SampleSet::noise_scales): with SpeedNoise::force (the default) the noise
//    of an evaluation is constant in N, so in C its variance grows as (q(v_max) / q(v))^2 at
//    lower speeds (v_max the highest stored speed); with SpeedNoise::coefficient it
//    is the same in C at every speed (force noise proportional to q). An average of k repeats
//    has 1/k of the variance. A homoscedastic nugget in C would take the low speeds' evaluations
//    as precise as the high speeds' and report a root sd there several times too small.
//    Least squares (a linear or quadratic surrogate) fit with the same scales as weights and
//    always take the residuals as noise. assumptions() names the shape whenever a direction's
//    model has a nugget, and always with least squares.
//
// A query outside [lowest, highest] stored speed is an extrapolation in speed (extrapolates());
// with one stored speed, every other speed is. Only successful evaluations with a baffle count.
// at_speed() gives an UpliftAtSpeed: a Surrogate of U over the angle at a fixed speed, which the
// equalisation solver (optimize/equalisation.hpp) takes like any per-speed model.
//
// Example:
//   #include "pantopt/core/evaluation_csv.hpp"
//   const std::vector<Evaluation> evaluations = read_evaluations_csv("uplift_350kmh.csv");
//   SpeedModelSettings settings;                     // user_defaults(), rho 1.225 kg/m^3
//   SpeedModels models = fit_speed_models(evaluations, settings);
//   std::shared_ptr<const surrogate::Surrogate> down = models.at_speed(Direction::downstream, 300);
//   double uplift_N = down->predict({4.75}).mean;    // q(300) C(4.75)
//   bool outside = models.extrapolates(300.0);       // true: the data are at 350 only
//   std::vector<std::string> notes = models.assumptions();
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pantopt/core/direction.hpp"
#include "pantopt/core/evaluation.hpp"
#include "pantopt/doe/campaign_problem.hpp"
#include "pantopt/doe/speed_noise.hpp"
#include "pantopt/pantograph/baffle_aero.hpp"
#include "pantopt/surrogate/builder.hpp"

namespace pantopt::doe {

// q = rho v^2 / 2 in Pa, v given in km/h, rho in kg/m^3 (pantograph/baffle_aero.hpp).
using pantograph::dynamic_pressure_Pa;

enum class SpeedModelKind { one_speed, angle_and_speed };
std::string to_string(SpeedModelKind kind);  // "one-speed" | "angle-and-speed"

struct SpeedModelSettings {
  surrogate::SurrogateOptions surrogate = surrogate::user_defaults();
  // The trend of the (angle, speed) model; the one-speed model keeps surrogate.trend.
  surrogate::TrendKind trend_with_speed = surrogate::TrendKind::linear;
  double air_density_kg_m3 = pantograph::kAirDensity_kg_m3;
  SpeedNoise noise = SpeedNoise::force;  // how the noise varies with speed (speed_noise.hpp)
};

// A campaign's settings: its surrogate options, air density and noise over speed.
SpeedModelSettings speed_model_settings(const CampaignProblem& problem);

// U in N over the angle at a fixed speed, from a model of C: mean, variance and the angle
// gradients of the coefficient model scaled by scale, scale^2 and scale (scale = q(V) in Pa for a
// model of C); its noise variance by noise_scale^2 (0: scale; the noise shape of SpeedNoise). With
// speed_is_input the coefficient model takes (angle_deg, speed_kmh) and is asked at the fixed
// speed; its speed gradient is dropped. A view of the shared coefficient model, not trained itself.
class UpliftAtSpeed : public surrogate::Surrogate {
 public:
  UpliftAtSpeed(std::shared_ptr<const surrogate::Surrogate> coefficient_model, bool speed_is_input,
                double speed_kmh, double scale, double noise_scale = 0.0);

  surrogate::Prediction predict(const std::vector<double>& x) const override;
  // The coefficient model's summary in uplift units at this speed (sigma2 by scale^2; least
  // squares', a noise variance, by noise_scale^2;
  // noise_variance as noise_variance(), the LOO RMSE by scale: the coefficient model's over every
  // stored speed), its model text prefixed; the log-likelihood and length-scales stay its own
  // (the speed's in km/h).
  surrogate::FitSummary summary() const override;
  double noise_variance() const override;  // the coefficient model's times noise_scale^2

  double speed_kmh() const { return speed_kmh_; }
  double scale() const { return scale_; }

 private:
  std::shared_ptr<const surrogate::Surrogate> coefficient_;
  bool speed_is_input_;
  double speed_kmh_;
  double scale_;
  double noise_scale_;
};

class SpeedModels {
 public:
  SpeedModelKind kind() const { return kind_; }
  const std::vector<double>& stored_speeds_kmh() const { return speeds_kmh_; }  // ascending
  double air_density_kg_m3() const { return air_density_kg_m3_; }
  // The speeds evaluated in both directions: from the higher of the two directions' lowest speeds
  // to the lower of their highest ones (a direction that failed at the top speed has its own,
  // narrower range). Within stored_speeds_kmh()' range, and equal to it when both directions
  // were evaluated at its ends.
  const std::array<double, 2>& evaluated_range_kmh() const { return evaluated_range_kmh_; }
  // True when speed_kmh lies outside evaluated_range_kmh() (1e-6 km/h tolerance): a direction's
  // uplift is then extrapolated in speed.
  bool extrapolates(double speed_kmh) const;
  // What answers from these models rely on: the v^2 scaling for one stored speed; over angle and
  // speed, the noise's shape when a direction's model has a nugget; none otherwise.
  std::vector<std::string> assumptions() const;
  // The samples (angle_deg or angle_deg, speed_kmh -> C in m^2) a direction's model was fitted on.
  const surrogate::SampleSet& coefficient_samples(Direction d) const { return samples_[index(d)]; }
  // The uplift of direction d over the angle at speed_kmh (> 0).
  std::shared_ptr<const surrogate::Surrogate> at_speed(Direction d, double speed_kmh) const;
  // The joint posterior covariance of direction d's uplift (the latent function, noise left out)
  // at the points {angle_deg, speed_kmh}, in N^2: n x n, row-major. Empty when the model gives
  // no joint covariance (least squares); throws pantopt::Error for a speed not finite and > 0.
  std::optional<std::vector<double>> uplift_covariance(
      Direction d, const std::vector<std::array<double, 2>>& points) const;

 private:
  friend SpeedModels fit_speed_models(const std::vector<Evaluation>& evaluations,
                                      const SpeedModelSettings& settings);
  SpeedModelKind kind_ = SpeedModelKind::one_speed;
  std::vector<double> speeds_kmh_;
  std::array<double, 2> evaluated_range_kmh_{0.0, 0.0};
  double air_density_kg_m3_ = pantograph::kAirDensity_kg_m3;
  // one_speed: the uplift model at speeds_kmh_[0] (C = U / q(V0)); angle_and_speed: C itself.
  std::array<std::shared_ptr<const surrogate::Surrogate>, 2> models_;
  std::array<surrogate::SampleSet, 2> samples_{surrogate::SampleSet(1), surrogate::SampleSet(1)};
  SpeedNoise noise_ = SpeedNoise::force;
  bool noisy_ = false;  // a direction's (angle, speed) model has a nugget
};

// Throws pantopt::Error when there are no successful evaluations with a baffle, when a direction
// has too few samples, or (several speeds) when a direction has evaluations at one speed only.
SpeedModels fit_speed_models(const std::vector<Evaluation>& evaluations,
                             const SpeedModelSettings& settings);

// The speeds (km/h, ascending, distinct to 1e-6 km/h) of the successful evaluations with a baffle.
std::vector<double> stored_speeds_kmh(const std::vector<Evaluation>& evaluations);

}  // namespace pantopt::doe
