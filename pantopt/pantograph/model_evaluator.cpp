#include "pantopt/pantograph/model_evaluator.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>
#include <utility>

#include "pantopt/core/error.hpp"
#include "pantopt/core/input_file.hpp"
#include "pantopt/core/text_hash.hpp"
#include "pantopt/pantograph/aero_model_file.hpp"
#include "pantopt/pantograph/data_paths.hpp"

namespace pantopt::pantograph {
namespace {

std::string components_json(const ComponentLoads& loads) {
  nlohmann::json components = nlohmann::json::object();
  for (const auto& [name, load] : loads) {
    components[name] = {{"Fx_N", load.Fx_N}, {"Fz_N", load.Fz_N}, {"My_Nm", load.My_Nm}};
  }
  return components.dump();  // {name: {Fx_N, Fz_N, My_Nm}}, as a pipeline's "components"
}

}  // namespace

ModelEvaluator::ModelEvaluator(AeroModelParameters parameters, std::string source)
    : model_(std::move(parameters)), source_(std::move(source)) {
  const std::string hashed = model_.parameters().canonical_text() + ";geometry_text=" +
                             read_input_file(model_.geometry_path(), "pantograph geometry");
  fingerprint_ = "model:" + model_.parameters().name + ":" + fnv1a64_hex(hashed);
}

std::string ModelEvaluator::fingerprint() const { return fingerprint_; }

Evaluation ModelEvaluator::evaluate(const DesignPoint& point,
                                    const EvaluationContext& context) const {
  Evaluation evaluation;
  evaluation.point = point;
  evaluation.source = "model:" + source_;
  evaluation.run_dir = context.run_dir;
  evaluation.started_at = utc_now_iso8601();
  try {
    const AeroModelOutput out = model_.evaluate(point);
    evaluation.status = EvaluationStatus::ok;
    evaluation.uplift_N = out.uplift_N;
    evaluation.baffle_lift_N = out.baffle_lift_N;
    evaluation.outputs = {{"q_Pa", out.q_Pa},
                          {"no_baffle_uplift_N", out.no_baffle_uplift_N},
                          {"frame_uplift_N", out.frame_uplift_N},
                          {"drag_N", out.drag_N},
                          {"strip_lift_N", out.strip_lift_N},
                          {"panhead_lift_N", out.panhead_lift_N},
                          {"strip_drag_N", out.strip_drag_N},
                          {"panhead_drag_N", out.panhead_drag_N}};
    if (out.alpha_eff_deg) evaluation.outputs["alpha_eff_deg"] = *out.alpha_eff_deg;
    // Overflow far outside the calibrated range: a failed point, never a number to store.
    if (!std::isfinite(out.uplift_N)) throw Error("the model's uplift_N is not finite");
    if (!std::isfinite(out.baffle_lift_N)) throw Error("the model's baffle_lift_N is not finite");
    for (const auto& [name, value] : evaluation.outputs)
      if (!std::isfinite(value)) throw Error("the model's output " + name + " is not finite");
    evaluation.components_json = components_json(out.loads);
  } catch (const Error& e) {
    evaluation.uplift_N.reset();  // a failed point carries no numbers
    evaluation.baffle_lift_N.reset();
    evaluation.outputs.clear();
    evaluation.status = EvaluationStatus::failed;
    evaluation.message = std::string(e.what()) + " (" + point.describe() + ")";
  }
  evaluation.finished_at = utc_now_iso8601();
  return evaluation;
}

std::unique_ptr<Evaluator> make_model_evaluator(const std::string& parameters_path) {
  const std::string path =
      parameters_path.empty() ? default_model_parameters_path() : parameters_path;
  return std::make_unique<ModelEvaluator>(load_aero_model_parameters(path), path);
}

}  // namespace pantopt::pantograph
