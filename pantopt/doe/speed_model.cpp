#include "pantopt/doe/speed_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "pantopt/core/error.hpp"
#include "pantopt/core/number_text.hpp"
#include "pantopt/core/speed.hpp"
#include "pantopt/doe/direction_models.hpp"
#include "pantopt/surrogate/kriging.hpp"
#include "pantopt/surrogate/polynomial.hpp"

namespace pantopt::doe {
namespace {

long long speed_key(double speed_kmh) { return std::llround(speed_kmh / kSpeedToleranceKmh); }

bool usable(const Evaluation& e) { return e.ok() && e.point.angle_deg && e.uplift_N; }

std::string speeds_text(const std::vector<double>& speeds_kmh) {
  std::string text;
  for (double v : speeds_kmh) text += (text.empty() ? "" : ", ") + format_compact(v);
  return text + " km/h";
}

// (angle, speed) -> C = U / q(speed), one sample per distinct point (repeats averaged), with the
// noise scales of `noise` relative to one evaluation at reference_kmh (none when all are 1).
surrogate::SampleSet coefficient_samples_2d(const std::vector<Evaluation>& evaluations, Direction d,
                                            double air_density_kg_m3, SpeedNoise noise,
                                            double reference_kmh) {
  std::map<std::pair<long long, long long>, std::pair<double, int>> by_point;
  for (const auto& e : evaluations) {
    if (!usable(e) || e.point.direction != d) continue;
    const auto key = std::make_pair(std::llround(*e.point.angle_deg / kAngleResolutionDeg),
                                    speed_key(e.point.speed_kmh));
    auto& slot = by_point[key];
    slot.first += *e.uplift_N / dynamic_pressure_Pa(e.point.speed_kmh, air_density_kg_m3);
    slot.second += 1;
  }
  surrogate::SampleSet samples(2);
  std::vector<double> scales;
  for (const auto& [key, sum_count] : by_point) {
    const double speed_kmh = static_cast<double>(key.second) * kSpeedToleranceKmh;
    samples.add({static_cast<double>(key.first) * kAngleResolutionDeg, speed_kmh},
                sum_count.first / sum_count.second);
    // Whatever rho, (q(reference) / q(v))^2 = (reference / v)^4.
    const double ratio2 = std::pow(reference_kmh / speed_kmh, 2);
    const double shape = noise == SpeedNoise::force ? ratio2 * ratio2 : 1.0;
    scales.push_back(shape / sum_count.second);
  }
  if (std::any_of(scales.begin(), scales.end(), [](double s) { return s != 1.0; }))
    samples.set_noise_scales(std::move(scales));
  return samples;
}

bool has_nugget(const surrogate::Surrogate& model) {
  for (const auto& [name, value] : model.summary().hyperparameters)
    if (name == "nugget") return value > 0.0;
  return false;
}

std::size_t distinct_speeds(const surrogate::SampleSet& samples) {
  std::vector<long long> keys;
  for (std::size_t i = 0; i < samples.size(); ++i) keys.push_back(speed_key(samples.input(i, 1)));
  std::sort(keys.begin(), keys.end());
  return static_cast<std::size_t>(std::unique(keys.begin(), keys.end()) - keys.begin());
}

}  // namespace

std::string to_string(SpeedModelKind kind) {
  return kind == SpeedModelKind::one_speed ? "one-speed" : "angle-and-speed";
}

UpliftAtSpeed::UpliftAtSpeed(std::shared_ptr<const surrogate::Surrogate> coefficient_model,
                             bool speed_is_input, double speed_kmh, double scale,
                             double noise_scale)
    : coefficient_(std::move(coefficient_model)),
      speed_is_input_(speed_is_input),
      speed_kmh_(speed_kmh),
      scale_(scale),
      noise_scale_(noise_scale > 0.0 ? noise_scale : scale) {
  if (!coefficient_) throw Error("UpliftAtSpeed needs a coefficient model");
  if (!std::isfinite(scale) || scale <= 0.0)
    throw Error(
        "UpliftAtSpeed: the scale (the dynamic pressure in Pa) must be finite and > 0, got " +
        format_compact(scale));
}

surrogate::Prediction UpliftAtSpeed::predict(const std::vector<double>& x) const {
  if (x.size() != 1)
    throw Error("UpliftAtSpeed::predict takes one input (the angle in deg), got " +
                std::to_string(x.size()));
  std::vector<double> input = x;
  if (speed_is_input_) input.push_back(speed_kmh_);
  const surrogate::Prediction c = coefficient_->predict(input);
  surrogate::Prediction u;
  u.mean = scale_ * c.mean;
  u.variance = scale_ * scale_ * c.variance;
  u.mean_gradient = {c.mean_gradient.empty() ? 0.0 : scale_ * c.mean_gradient[0]};
  u.variance_gradient = {c.variance_gradient.empty() ? 0.0
                                                     : scale_ * scale_ * c.variance_gradient[0]};
  return u;
}

surrogate::FitSummary UpliftAtSpeed::summary() const {
  surrogate::FitSummary s = coefficient_->summary();
  std::ostringstream model;
  model << "uplift at " << format_compact(speed_kmh_) << " km/h = "
        << format_compact(scale_)
        // One stored speed: the model is of the uplift there (scaled by v^2), not of U / q.
        << (speed_is_input_ ? " x coefficient " : " x the uplift at the stored speed, ") << s.model;
  s.model = model.str();
  // In uplift units at this speed: the process variance by scale^2, the noise as
  // noise_variance(); the LOO RMSE is the coefficient model's (over every stored speed) times q.
  s.loo_rmse *= scale_;
  // Least squares' sigma2 is the noise variance (of a sample of noise scale 1), Kriging's the
  // process variance.
  const bool least_squares =
      dynamic_cast<const surrogate::PolynomialLeastSquares*>(coefficient_.get()) != nullptr;
  for (auto& [name, value] : s.hyperparameters) {
    if (name == "sigma2") value *= least_squares ? noise_scale_ * noise_scale_ : scale_ * scale_;
    if (name == "noise_variance") value = noise_variance();
  }
  return s;
}

double UpliftAtSpeed::noise_variance() const {
  return noise_scale_ * noise_scale_ * coefficient_->noise_variance();
}

bool SpeedModels::extrapolates(double speed_kmh) const {
  if (speeds_kmh_.empty()) return true;
  return speed_kmh < evaluated_range_kmh_[0] - kSpeedToleranceKmh ||
         speed_kmh > evaluated_range_kmh_[1] + kSpeedToleranceKmh;
}

std::vector<std::string> SpeedModels::assumptions() const {
  std::vector<std::string> result;
  if (kind_ == SpeedModelKind::one_speed)
    result.push_back("uplift coefficient U/q independent of speed (data at one speed, " +
                     speeds_text(speeds_kmh_) + "; U scaled by v^2)");
  if (noisy_)
    result.push_back(noise_ == SpeedNoise::force
                         ? "evaluation noise constant in N at every speed (so in the uplift "
                           "coefficient its variance grows as 1/q^2 towards low speeds)"
                         : "evaluation noise proportional to the dynamic pressure q (constant in "
                           "the uplift coefficient)");
  return result;
}

std::shared_ptr<const surrogate::Surrogate> SpeedModels::at_speed(Direction d,
                                                                  double speed_kmh) const {
  if (!std::isfinite(speed_kmh) || speed_kmh <= 0.0)
    throw Error("the speed must be a finite number > 0 km/h, got " + format_compact(speed_kmh));
  const auto& model = models_[index(d)];
  if (kind_ == SpeedModelKind::one_speed) {
    // q(V) / q(V0) = (V / V0)^2 whatever rho: exactly 1 at V0.
    const double ratio = speed_kmh / speeds_kmh_.front();
    // The model is of U at V0: its noise holds in N (force) or scales with q (coefficient).
    const double noise_scale = noise_ == SpeedNoise::force ? 1.0 : ratio * ratio;
    return std::make_shared<const UpliftAtSpeed>(model, false, speed_kmh, ratio * ratio,
                                                 noise_scale);
  }
  const double q_Pa = dynamic_pressure_Pa(speed_kmh, air_density_kg_m3_);
  // The coefficient model's noise is that of an evaluation at the highest stored speed (scale 1).
  const double noise_q_Pa = noise_ == SpeedNoise::force
                                ? dynamic_pressure_Pa(speeds_kmh_.back(), air_density_kg_m3_)
                                : q_Pa;
  return std::make_shared<const UpliftAtSpeed>(model, true, speed_kmh, q_Pa, noise_q_Pa);
}

std::optional<std::vector<double>> SpeedModels::uplift_covariance(
    Direction d, const std::vector<std::array<double, 2>>& points) const {
  std::vector<std::vector<double>> inputs;
  std::vector<double> scales;  // U = scale x the model's output at each point
  for (const auto& [angle_deg, speed_kmh] : points) {
    if (!std::isfinite(speed_kmh) || speed_kmh <= 0.0)
      throw Error("the speed must be a finite number > 0 km/h, got " + format_compact(speed_kmh));
    if (kind_ == SpeedModelKind::one_speed) {
      inputs.push_back({angle_deg});
      scales.push_back(std::pow(speed_kmh / speeds_kmh_.front(), 2));
    } else {
      inputs.push_back({angle_deg, speed_kmh});
      scales.push_back(dynamic_pressure_Pa(speed_kmh, air_density_kg_m3_));
    }
  }
  const auto* kriging = dynamic_cast<const surrogate::Kriging*>(models_[index(d)].get());
  if (!kriging) return std::nullopt;
  std::vector<double> covariance = kriging->posterior_covariance(inputs);
  const std::size_t n = points.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) covariance[i * n + j] *= scales[i] * scales[j];
  return covariance;
}

std::vector<double> stored_speeds_kmh(const std::vector<Evaluation>& evaluations) {
  std::map<long long, double> speeds;
  for (const auto& e : evaluations)
    if (usable(e)) speeds.emplace(speed_key(e.point.speed_kmh), e.point.speed_kmh);
  std::vector<double> result;
  for (const auto& [key, speed] : speeds) result.push_back(speed);
  return result;
}

SpeedModelSettings speed_model_settings(const CampaignProblem& problem) {
  SpeedModelSettings settings;
  settings.surrogate = problem.surrogate;
  settings.air_density_kg_m3 = problem.air_density_kg_m3;
  settings.noise = problem.noise_over_speed;
  return settings;
}

SpeedModels fit_speed_models(const std::vector<Evaluation>& evaluations,
                             const SpeedModelSettings& settings) {
  if (!std::isfinite(settings.air_density_kg_m3) || settings.air_density_kg_m3 <= 0.0)
    throw Error("the air density must be a finite number > 0 kg/m^3, got " +
                format_compact(settings.air_density_kg_m3));
  SpeedModels result;
  result.air_density_kg_m3_ = settings.air_density_kg_m3;
  result.noise_ = settings.noise;
  result.speeds_kmh_ = stored_speeds_kmh(evaluations);
  if (result.speeds_kmh_.empty())
    throw Error(
        "no successful evaluations with a baffle in the store: nothing to fit a speed model to");
  result.evaluated_range_kmh_ = {result.speeds_kmh_.front(), result.speeds_kmh_.back()};
  for (Direction d : kDirections) {
    double lowest = std::numeric_limits<double>::infinity(), highest = -lowest;
    for (const auto& e : evaluations)
      if (usable(e) && e.point.direction == d) {
        lowest = std::min(lowest, e.point.speed_kmh);
        highest = std::max(highest, e.point.speed_kmh);
      }
    // A direction with no evaluation is refused by the fits below.
    if (lowest > highest) continue;
    result.evaluated_range_kmh_[0] = std::max(result.evaluated_range_kmh_[0], lowest);
    result.evaluated_range_kmh_[1] = std::min(result.evaluated_range_kmh_[1], highest);
  }

  if (result.speeds_kmh_.size() == 1) {
    result.kind_ = SpeedModelKind::one_speed;
    const double speed_kmh = result.speeds_kmh_.front();
    DirectionModels per_speed = fit_direction_models(evaluations, speed_kmh, settings.surrogate);
    const double q_Pa = dynamic_pressure_Pa(speed_kmh, settings.air_density_kg_m3);
    for (Direction d : kDirections) {
      result.models_[index(d)] = per_speed.models[index(d)];
      auto& samples = result.samples_[index(d)];
      samples = per_speed.samples[index(d)];
      for (double& y : samples.outputs) y /= q_Pa;
      result.noisy_ = result.noisy_ || has_nugget(*result.models_[index(d)]);
    }
    return result;
  }

  result.kind_ = SpeedModelKind::angle_and_speed;
  surrogate::SurrogateOptions options = settings.surrogate;
  options.trend = settings.trend_with_speed;
  std::unique_ptr<surrogate::SurrogateBuilder> builder;  // one for both directions
  for (Direction d : kDirections) {
    auto samples = coefficient_samples_2d(evaluations, d, settings.air_density_kg_m3,
                                          settings.noise, result.speeds_kmh_.back());
    if (distinct_speeds(samples) < 2) {
      std::ostringstream message;
      message << "the " << to_string(d) << " evaluations are at "
              << (samples.size() == 0 ? std::string("no speed")
                                      : "one speed only, while the store has evaluations at " +
                                            speeds_text(result.speeds_kmh_))
              << ": a model of the uplift coefficient over angle and speed needs each direction "
                 "at two speeds or more (evaluate it there, or select one speed's campaign with "
                 "--campaign)";
      throw Error(message.str());
    }
    if (!builder) builder = surrogate::make_builder(options);
    std::shared_ptr<const surrogate::Surrogate> model;
    try {
      model = builder->train(samples);
    } catch (const Error& e) {
      throw Error("fitting the " + to_string(d) + " uplift coefficient over angle and speed (" +
                  std::to_string(samples.size()) + " samples at " +
                  speeds_text(result.speeds_kmh_) + "): " + e.what());
    }
    // Least squares always take the residuals as noise, weighed by the noise scales.
    result.noisy_ =
        result.noisy_ || has_nugget(*model) || options.kind != surrogate::ModelKind::kriging;
    result.models_[index(d)] = std::move(model);
    result.samples_[index(d)] = std::move(samples);
  }
  return result;
}

}  // namespace pantopt::doe
