#include "pantopt/pantograph/component_statics_evaluator.hpp"

#include "pantopt/core/error.hpp"
#include "pantopt/pantograph/component_loads.hpp"
#include "pantopt/pantograph/data_paths.hpp"
#include "pantopt/pantograph/geometry.hpp"
#include "pantopt/pantograph/kinematics.hpp"
#include "pantopt/pantograph/statics.hpp"

namespace pantopt::pantograph {

ComponentStaticsEvaluator::ComponentStaticsEvaluator(std::unique_ptr<Evaluator> inner,
                                                     std::string geometry_path)
    : inner_(std::move(inner)), geometry_path_(std::move(geometry_path)) {
  if (!inner_) throw Error("component statics evaluator: no inner evaluator given");
}

ComponentStaticsEvaluator::~ComponentStaticsEvaluator() = default;

std::string ComponentStaticsEvaluator::fingerprint() const {
  return inner_->fingerprint() + (geometry_path_.empty() ? "" : ";geometry=" + geometry_path_);
}

Evaluation ComponentStaticsEvaluator::evaluate(const DesignPoint& point,
                                               const EvaluationContext& context) const {
  return with_statics(inner_->evaluate(point, context));
}

Evaluation ComponentStaticsEvaluator::with_statics(Evaluation e) const {
  if (e.status != EvaluationStatus::ok) return e;
  const std::string reason = apply_statics(e);
  if (!reason.empty()) {
    e.status = EvaluationStatus::failed;
    e.uplift_N.reset();
    e.message = reason;
  }
  return e;
}

const BatchCommand* ComponentStaticsEvaluator::batch_command() const {
  return inner_->batch_command() ? this : nullptr;
}

const BatchCommand& ComponentStaticsEvaluator::inner_batch() const {
  const BatchCommand* batch = inner_->batch_command();
  if (!batch)
    throw Error("component statics: the inner evaluator (" + inner_->fingerprint() +
                ") runs in this process and has no batch command");
  return *batch;
}

PreparedCommand ComponentStaticsEvaluator::prepare(const DesignPoint& point,
                                                   const EvaluationContext& context,
                                                   int attempt) const {
  return inner_batch().prepare(point, context, attempt);
}

Evaluation ComponentStaticsEvaluator::finish(const DesignPoint& point,
                                             const EvaluationContext& context,
                                             const FinishedRun& run) const {
  return with_statics(inner_batch().finish(point, context, run));
}

std::string ComponentStaticsEvaluator::apply_statics(Evaluation& evaluation) const {
  if (evaluation.components_json.empty()) {
    if (!evaluation.uplift_N) return "the result has neither \"uplift_N\" nor component loads";
    return {};
  }
  try {
    std::shared_ptr<const Kinematics> kinematics;
    {
      std::lock_guard<std::mutex> lock(kinematics_mutex_);
      if (!kinematics_) {
        const std::string path = geometry_path_.empty() ? default_geometry_path() : geometry_path_;
        kinematics_ = std::make_shared<const Kinematics>(load_geometry(path));
      }
      kinematics = kinematics_;
    }
    const double statics_N =
        uplift_from_loads(*kinematics,
                          parse_component_loads_json(evaluation.components_json, "components"))
            .uplift_N;
    if (evaluation.uplift_N)
      evaluation.outputs["statics_uplift_N"] = statics_N;
    else
      evaluation.uplift_N = statics_N;
    return {};
  } catch (const Error& e) {
    return std::string("\"components\" could not go through the multibody statics: ") + e.what();
  }
}

}  // namespace pantopt::pantograph
