// Evaluator: what turns a DesignPoint into an Evaluation: the built-in pantograph model, an
// external CFD+MBS command, or a Slurm job.
//
// evaluate() never throws for a failed evaluation (a crashed pipeline, a timeout, garbage on
// stdout): it returns an Evaluation with status failed and a message saying why, so that a campaign
// goes on without it. It throws pantopt::Error only for misuse (e.g. a run directory it cannot
// create). fingerprint() is a stable text naming what evaluates and how (kind, argv template,
// model parameters); it is stored with every result so that a resumed campaign reuses only results
// of the same evaluator.
//
// Example:
//   #include "pantopt/core/command_evaluator.hpp"
//   CommandSettings settings;
//   settings.argv = {"./pipeline.sh", "{angle_deg}", "{direction}"};
//   std::unique_ptr<Evaluator> e = std::make_unique<CommandEvaluator>(settings);
//   const std::string fingerprint = e->fingerprint();  // stored with every result
//   Evaluation r = e->evaluate({4.75, Direction::downstream, 350.0}, {"runs/p1", "p1"});
#pragma once

#include <string>

#include "pantopt/core/design_point.hpp"
#include "pantopt/core/evaluation.hpp"

namespace pantopt {

struct EvaluationContext {
  std::string
      run_dir;  // a directory of this evaluation's own (created by the caller), may be empty
  std::string point_id;  // a short identifier, unique within the campaign
};

class Evaluator {
 public:
  virtual ~Evaluator() = default;
  virtual std::string fingerprint() const = 0;
  virtual Evaluation evaluate(const DesignPoint& point, const EvaluationContext& context) const = 0;
};

}  // namespace pantopt
