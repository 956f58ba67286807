// ComponentStaticsEvaluator: wraps any Evaluator and turns the component loads in its results into
// an uplift at the contact by the multibody statics of a pantograph geometry (statics.hpp).
//
// A CFD pipeline often reports forces per component (frame tubes, panhead, baffle) rather than the
// uplift itself. For each ok result of the inner evaluator that carries components_json
// ({name: {Fx_N, Fz_N, My_Nm}}):
//  - without uplift_N, the statics' uplift becomes uplift_N;
//  - with uplift_N (the pipeline ran its own MBS), the statics' figure is kept beside it as the
//    extra output statics_uplift_N, a check of the pipeline's multibody step;
//  - loads the statics cannot use (an unknown component, a bad number) make the evaluation failed,
//    saying why. This happens after the inner evaluator's own attempts: a CommandEvaluator's
//    retries are not spent on it (a pipeline writes the same names and types on every run).
// Failed results and results without components pass through unchanged. The geometry is read on
// the first result that needs it; evaluate() may run on several threads if the inner one may.
//
// batch_command() is the inner evaluator's, decorated: prepare() is the inner one's, finish()
// applies the statics to the inner one's result as evaluate() does (so a Slurm job's loads become
// an uplift too); null when the inner evaluator has none.
//
// fingerprint() is the inner one's, plus ";geometry=<path>" when a geometry path was given, so a
// store written before this decorator existed resumes unchanged.
//
// Example:
//   #include "pantopt/core/command_evaluator.hpp"
//   CommandSettings settings;
//   settings.argv = {"./cfd-forces.sh", "{angle_deg}", "{direction}"};
//   auto command = std::make_unique<CommandEvaluator>(settings);
//   ComponentStaticsEvaluator evaluator(std::move(command), "");  // default generic-1600 frame
//   Evaluation e = evaluator.evaluate({4.75, Direction::upstream, 350.0}, {"runs/p1", "p1"});
#pragma once

#include <memory>
#include <mutex>
#include <string>

#include "pantopt/core/evaluator.hpp"

namespace pantopt::pantograph {

class Kinematics;

class ComponentStaticsEvaluator : public Evaluator, public BatchCommand {
 public:
  // geometry_path: a pantograph geometry file (absolute); empty: default_geometry_path().
  ComponentStaticsEvaluator(std::unique_ptr<Evaluator> inner, std::string geometry_path);
  ~ComponentStaticsEvaluator() override;

  std::string fingerprint() const override;
  Evaluation evaluate(const DesignPoint& point, const EvaluationContext& context) const override;
  const BatchCommand* batch_command() const override;

  // Only when inner().batch_command() is not null (else pantopt::Error).
  PreparedCommand prepare(const DesignPoint& point, const EvaluationContext& context,
                          int attempt = 1) const override;
  Evaluation finish(const DesignPoint& point, const EvaluationContext& context,
                    const FinishedRun& run) const override;
  int attempts() const override { return inner_batch().attempts(); }

  const Evaluator& inner() const { return *inner_; }

 private:
  // Empty when the result is good; otherwise why the components could not be used.
  std::string apply_statics(Evaluation& evaluation) const;
  // An ok result with its statics applied (failed, saying why, when they cannot be).
  Evaluation with_statics(Evaluation e) const;
  const BatchCommand& inner_batch() const;

  std::unique_ptr<Evaluator> inner_;
  std::string geometry_path_;
  mutable std::mutex kinematics_mutex_;
  mutable std::shared_ptr<const Kinematics> kinematics_;  // built on first use
};

}  // namespace pantopt::pantograph
