// Direction models: one surrogate of the uplift per running direction, fitted to stored
// evaluations at one speed, over the baffle angle.
//
// Only successful evaluations with a baffle fitted count (the no-baffle reference rows have no
// angle). Repeated evaluations at the same angle are averaged into one sample, so that a table
// imported from two studies, or a verification run at a point already evaluated, does not make
// the Kriging correlation matrix singular.
//
// Example:
//   #include "pantopt/core/evaluation_csv.hpp"
//   const std::vector<Evaluation> evaluations = read_evaluations_csv("uplift_350kmh.csv");
//   const surrogate::SurrogateOptions options;  // Kriging
//   DirectionModels models = fit_direction_models(evaluations, 350.0, options);
//   double m = models.model(Direction::upstream).predict({4.75}).mean;
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "pantopt/core/direction.hpp"
#include "pantopt/core/evaluation.hpp"
#include "pantopt/surrogate/builder.hpp"

namespace pantopt::doe {

// Evaluations whose angles agree to this are repeats of one sample, averaged (here and in the
// speed model, speed_model.hpp).
inline constexpr double kAngleResolutionDeg = 1e-9;

// Samples of uplift_N over angle_deg, one set per direction (indexed by index(Direction)).
std::array<surrogate::SampleSet, 2> angle_samples(const std::vector<Evaluation>& evaluations,
                                                  double speed_kmh);

struct DirectionModels {
  std::array<std::shared_ptr<const surrogate::Surrogate>, 2> models;
  std::array<surrogate::SampleSet, 2> samples;
  // What trained the models from the samples (propose_angles() trains believer models with it);
  // null for models made otherwise (an uplift-at-speed view, a test's formula).
  std::shared_ptr<const surrogate::SurrogateBuilder> builder;

  const surrogate::Surrogate& model(Direction d) const { return *models[index(d)]; }
};

// The fewest distinct angles a direction's model over the angle needs (2; 3 for a quadratic);
// a Kriging trend may need more, which its fit says.
std::size_t minimum_angles(const surrogate::SurrogateOptions& options);

// Both directions' models from one builder, make_builder(options). Throws pantopt::Error when a
// direction has fewer than minimum_angles() samples at that speed, naming the speeds that the
// evaluations do have, or when the options break the surrogate layer's rule.
DirectionModels fit_direction_models(const std::vector<Evaluation>& evaluations, double speed_kmh,
                                     const surrogate::SurrogateOptions& options);

}  // namespace pantopt::doe
