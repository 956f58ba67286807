// ModelEvaluator: the Evaluator of kind "model": pantopt's built-in pantograph model, component
// loads -> statics -> uplift (aero_model.hpp), in process, deterministic, tens of microseconds per
// point.
//
// evaluate() returns status ok with uplift_N and baffle_lift_N (0 without a baffle), outputs q_Pa,
// no_baffle_uplift_N, frame_uplift_N, drag_N, strip_lift_N, panhead_lift_N, strip_drag_N,
// panhead_drag_N and alpha_eff_deg (with a baffle only), and components_json, the per-component
// loads as a pipeline's "components" object ({name: {Fx_N, Fz_N, My_Nm}}, which
// parse_component_loads_json() reads). A point outside the model's range (angle beyond +-30 deg, speed not positive) is a
// failed evaluation saying why. fingerprint() names the model and hashes its parameter values and
// its geometry file's text, so results of a recalibrated model are not mixed with older ones.
//
// Example:
//   std::unique_ptr<Evaluator> model = make_model_evaluator("");  // default parameter set
//   Evaluation e = model->evaluate({4.75, Direction::downstream, 350.0}, {});
//   // *e.uplift_N ~ 49 N
#pragma once

#include <memory>
#include <string>

#include "pantopt/core/evaluator.hpp"
#include "pantopt/pantograph/aero_model.hpp"

namespace pantopt::pantograph {

class ModelEvaluator : public Evaluator {
 public:
  // source: where the parameters came from (a file path), reported in Evaluation::source.
  ModelEvaluator(AeroModelParameters parameters, std::string source);

  // "model:<name>:<16 hex digits of FNV-1a 64 of canonical_text() and the geometry's text>"
  std::string fingerprint() const override;
  Evaluation evaluate(const DesignPoint& point, const EvaluationContext& context) const override;

  const AeroModel& model() const { return model_; }

 private:
  AeroModel model_;
  std::string source_;
  std::string fingerprint_;
};

// Loads the parameter set at parameters_path (the default set, default_model_parameters_path(), if
// empty). Throws pantopt::Error if the file cannot be read or is invalid.
std::unique_ptr<Evaluator> make_model_evaluator(const std::string& parameters_path);

}  // namespace pantopt::pantograph
