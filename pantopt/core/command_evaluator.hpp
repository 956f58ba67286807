// CommandEvaluator: evaluates a design point by running an external program (a CFD + multibody
// pipeline, a script), never through a shell.
//
// argv is a template: each argument may hold placeholders, replaced per point:
//   {angle_deg} {direction} {speed_kmh} {run_dir} {point_id} {campaign_dir}
// ({{ and }} give literal braces). Numbers are written with the fewest digits that read back to the
// same double; {angle_deg} is "none" for a point without a baffle; {direction} is
// direction_names[index(direction)]. env values take the same placeholders. An unknown placeholder
// is a pantopt::Error at construction.
//
// The program runs in the run directory (created if missing) with stdout and stderr kept there as
// stdout.txt and stderr.txt (an earlier attempt's as stdout.attempt1.txt, ...) and the expanded
// command line in command.txt, all created without following symlinks (a symlink at such a name is
// replaced). While it runs, its process group is recorded in pantopt-process.txt
// (kProcessFileName), so that a rerun after pantopt was killed ends the old group before starting
// the point again (run_process.hpp); leftovers of a finished program's group are ended too.
// request_batch_stop() (executor.hpp) ends a running program's group and fails the attempt as
// "interrupted" without retrying. Its result is the JSON object that ends stdout over several
// lines, else the last line of stdout that is a JSON object (json_result.hpp), or
// the JSON object in result_file (relative to the run directory) when that is set; both are read
// without following a symlink or blocking (run_process.hpp: a FIFO, directory or symlink there, a
// removed stdout.txt or a result file over kMaxResultBytes fails the attempt naming it; of stdout,
// the last kMaxResultBytes are read). The object must
// hold a finite number "uplift_N" or a "components" object (below); "baffle_lift_N" fills
// Evaluation::baffle_lift_N, other numeric top-level members go to Evaluation::outputs (except
// those named like a table column, is_table_column() in evaluation_csv.hpp, which are ignored)
// and a "components" object is kept as JSON text. NaN/Infinity (as Python's json writes them)
// and numbers beyond a double's range (1e400) are recognised and reported as not finite.
//
// A result with a "components" object of loads ({name: {Fx_N, Fz_N, My_Nm}}) and no "uplift_N" has
// status ok and uplift_N empty (so Evaluation::ok() is false until the uplift is filled in): wrap
// the evaluator in pantograph::ComponentStaticsEvaluator
// (pantopt/pantograph/component_statics_evaluator.hpp) to turn the loads into an uplift.
//
// A non-zero exit, a signal, the timeout (the process group gets SIGTERM, then SIGKILL when the
// program has ended or after kill_grace_s), missing or invalid JSON: the attempt fails; it is
// retried up to `retries` times and the Evaluation is then failed with the last reason. evaluate()
// may run on several threads.
//
// It is its own BatchCommand (evaluator.hpp): prepare() is the command line above for a point (with
// command.txt written and stale outputs removed), finish() reads a finished run's outputs exactly
// as evaluate() does, so a SlurmExecutor (slurm_executor.hpp) runs the same program as a batch job
// and stores the same results, retrying a failed job up to `retries` times too (attempts()).
// timeout_s and kill_grace_s belong to evaluate() only (a batch job has the scheduler's limit).
//
// Example:
//   CommandSettings s;
//   s.argv = {"/usr/bin/python3", "{campaign_dir}/truth.py", "--angle", "{angle_deg}"};
//   s.campaign_dir = "/home/me/study";
//   CommandEvaluator evaluator(s);
//   const DesignPoint point{4.75, Direction::upstream, 350.0};
//   Evaluation e = evaluator.evaluate(point, {"/home/me/study/runs/p0001", "p0001"});
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "pantopt/core/evaluator.hpp"

namespace pantopt {

struct CommandSettings {
  std::vector<std::string> argv;
  std::array<std::string, 2> direction_names = {"downstream", "upstream"};  // by index(Direction)
  double timeout_s = 3600.0;
  double kill_grace_s = 10.0;
  int retries = 0;
  std::map<std::string, std::string> env;
  std::string result_file;   // relative to the run directory; empty: last JSON line of stdout
  std::string campaign_dir;  // what {campaign_dir} stands for
};

// "command:" + the argv template, the direction names and the result file: what decides the
// results (timeouts, retries, env and the campaign folder do not).
std::string command_fingerprint(const CommandSettings& settings);

// The file in a run directory that records the running program's process group.
extern const char* const kProcessFileName;

// Every placeholder CommandEvaluator knows, without braces.
const std::vector<std::string>& command_placeholders();

class CommandEvaluator : public Evaluator, public BatchCommand {
 public:
  // Throws pantopt::Error for an empty argv, an unknown placeholder, an empty direction name, a
  // non-positive timeout or negative retries.
  explicit CommandEvaluator(CommandSettings settings);

  std::string fingerprint() const override;
  // Throws pantopt::Error when context.run_dir is empty or cannot be created.
  Evaluation evaluate(const DesignPoint& point, const EvaluationContext& context) const override;
  const BatchCommand* batch_command() const override { return this; }

  // Throws pantopt::Error when context.run_dir is empty or cannot be created.
  PreparedCommand prepare(const DesignPoint& point, const EvaluationContext& context,
                          int attempt = 1) const override;
  Evaluation finish(const DesignPoint& point, const EvaluationContext& context,
                    const FinishedRun& run) const override;
  int attempts() const override { return settings_.retries + 1; }

  // Pre-flight: "" when the program can be started, else why not: argv[0] looked up as
  // run_process() does (PATH, or an executable file), and for an interpreter (python*, sh, bash,
  // perl, Rscript, ...) its script argv[1] must exist. Arguments with per-point placeholders
  // ({run_dir}, {angle_deg}, ...) and relative paths (to the run directory) are not checked.
  std::string program_problem() const;
  // Pre-flight: "" when argv and env tell the program the point: its angle and direction, and
  // with several_speeds its speed ({angle_deg}, {direction}, {speed_kmh}; {point_id} or {run_dir}
  // name the whole point and stand for any of them); else which are missing and why that
  // matters (without {direction}, both directions would run one command and give one uplift).
  std::string point_input_problem(bool several_speeds) const;

  // The command line evaluate() runs for that point.
  std::vector<std::string> expand_argv(const DesignPoint& point,
                                       const EvaluationContext& context) const;
  const CommandSettings& settings() const { return settings_; }

 private:
  CommandSettings settings_;
};

}  // namespace pantopt
