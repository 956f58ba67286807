#include "pantopt/doe/direction_models.hpp"

#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "pantopt/core/error.hpp"
#include "pantopt/core/speed.hpp"

namespace pantopt::doe {
namespace {

// Where the store's successful evaluations are, for the "too few evaluations" message.
std::string successful_speeds(const std::vector<Evaluation>& evaluations) {
  std::set<double> speeds;
  for (const auto& e : evaluations)
    if (e.ok()) speeds.insert(e.point.speed_kmh);
  if (speeds.empty()) return "the store holds no successful evaluation";
  std::ostringstream text;
  for (double v : speeds) text << (text.tellp() > 0 ? ", " : "") << v;
  return "successful evaluations in the store are at " + text.str() + " km/h";
}

}  // namespace

std::size_t minimum_angles(const surrogate::SurrogateOptions& options) {
  return options.kind == surrogate::ModelKind::quadratic ? 3 : 2;
}

std::array<surrogate::SampleSet, 2> angle_samples(const std::vector<Evaluation>& evaluations,
                                                  double speed_kmh) {
  // (direction, angle rounded to kAngleResolutionDeg) -> sum and count of uplifts
  std::array<std::map<long long, std::pair<double, int>>, 2> by_angle;
  for (const auto& e : evaluations) {
    if (!e.ok() || !e.point.angle_deg) continue;
    if (!same_speed(e.point.speed_kmh, speed_kmh)) continue;
    const auto key = std::llround(*e.point.angle_deg / kAngleResolutionDeg);
    auto& slot = by_angle[index(e.point.direction)][key];
    slot.first += *e.uplift_N;
    slot.second += 1;
  }
  std::array<surrogate::SampleSet, 2> samples{surrogate::SampleSet(1), surrogate::SampleSet(1)};
  for (int d = 0; d < 2; ++d)
    for (const auto& [key, sum_count] : by_angle[d])
      samples[d].add({static_cast<double>(key) * kAngleResolutionDeg},
                     sum_count.first / sum_count.second);
  return samples;
}

DirectionModels fit_direction_models(const std::vector<Evaluation>& evaluations, double speed_kmh,
                                     const surrogate::SurrogateOptions& options) {
  DirectionModels result;
  result.samples = angle_samples(evaluations, speed_kmh);
  for (Direction d : kDirections) {
    const auto& samples = result.samples[index(d)];
    if (samples.size() < minimum_angles(options)) {
      std::ostringstream message;
      message << "too few evaluations to fit the " << to_string(d) << " model at " << speed_kmh
              << " km/h: " << samples.size() << " distinct baffle angle(s), need at least "
              << minimum_angles(options) << " (" << successful_speeds(evaluations) << ")";
      throw Error(message.str());
    }
    if (!result.builder) result.builder = surrogate::make_builder(options);
    try {
      result.models[index(d)] = result.builder->train(samples);
    } catch (const Error& e) {
      throw Error("fitting the " + to_string(d) + " model: " + e.what());
    }
  }
  return result;
}

}  // namespace pantopt::doe
