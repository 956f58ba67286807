// Evaluator: what turns a DesignPoint into an Evaluation: the built-in pantograph model, an
// external CFD+MBS command (run here, or as a Slurm job through its BatchCommand).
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
//
// An evaluator that runs an external program also offers batch_command(): the program for a point
// (prepare()) and how the outputs of a finished run become an Evaluation (finish()), so that a
// batch executor (SlurmExecutor, slurm_executor.hpp) can run the program elsewhere and still give
// the same results; evaluate() itself is prepare(), run, finish(). batch_command() is null for
// evaluators that compute in this process (the built-in model).
//   if (const BatchCommand* batch = e->batch_command()) {
//     const PreparedCommand command = batch->prepare({4.75, Direction::downstream, 350.0},
//                                                    {"runs/p1", "p1"});
//     // ... run command.argv in command.working_dir, stdout/stderr to their paths ...
//     Evaluation done = batch->finish({4.75, Direction::downstream, 350.0}, {"runs/p1", "p1"},
//                                     FinishedRun{});
//   }
#pragma once

#include <map>
#include <string>
#include <vector>

#include "pantopt/core/design_point.hpp"
#include "pantopt/core/evaluation.hpp"

namespace pantopt {

struct EvaluationContext {
  std::string
      run_dir;  // a directory of this evaluation's own (created by the caller), may be empty
  std::string point_id;  // a short identifier, unique within the campaign
};

// One run of an evaluator's program for a point, ready to start: no shell is involved, argv is the
// program and its arguments as they are.
struct PreparedCommand {
  std::vector<std::string> argv;
  std::map<std::string, std::string> env;  // added to (or overriding) the inherited environment
  std::string working_dir;                 // the run directory (exists)
  std::string stdout_path;                 // <run_dir>/stdout.txt
  std::string stderr_path;                 // <run_dir>/stderr.txt
};

// How a run ended, as finish() needs it.
struct FinishedRun {
  std::string failure;  // empty: the program exited with code 0; else why the run failed
  int attempt = 1;      // this run's attempt number, and how many there are at most
  int attempts = 1;
  std::string started_at;  // ISO 8601 UTC; empty: now
};

class BatchCommand {
 public:
  virtual ~BatchCommand() = default;
  // Creates the run directory and returns the command for the point. Attempt 1 removes the outputs
  // of an earlier run (stdout, stderr, result file); a later attempt keeps the previous one's as
  // stdout.attemptN.txt / stderr.attemptN.txt. Throws pantopt::Error for a run directory that
  // cannot be created.
  virtual PreparedCommand prepare(const DesignPoint& point, const EvaluationContext& context,
                                  int attempt = 1) const = 0;
  // The Evaluation of a finished run: with run.failure empty, its result read from the run
  // directory (ok, or failed saying why); else failed with run.failure as the reason.
  virtual Evaluation finish(const DesignPoint& point, const EvaluationContext& context,
                            const FinishedRun& run) const = 0;
  // How many runs a point gets at most before it is stored as failed (the retry policy: 1 + the
  // evaluator's retries). A batch executor starts a failed run again until they are spent.
  virtual int attempts() const { return 1; }
};

class Evaluator {
 public:
  virtual ~Evaluator() = default;
  virtual std::string fingerprint() const = 0;
  virtual Evaluation evaluate(const DesignPoint& point, const EvaluationContext& context) const = 0;
  // The program this evaluator runs per point, for batch executors; null when it computes in this
  // process. Valid as long as the evaluator.
  virtual const BatchCommand* batch_command() const { return nullptr; }
};

}  // namespace pantopt
