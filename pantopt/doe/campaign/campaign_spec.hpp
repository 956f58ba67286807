// CampaignSpec: a campaign file (TOML), read and checked: what to optimise, how to evaluate a
// point, where results go, the initial design, the refinement and the surrogate settings. The
// refinement and surrogate settings are read straight into the types the doe and surrogate layers
// run with (doe::RefinementSettings, surrogate::SurrogateOptions); the surrogate names and rules
// come from surrogate/surrogate_options.hpp.
//
// Paths in the file are relative to the file's folder and are stored here absolute. Every key has
// a default except [campaign] name, the [problem] bounds, speed, static uplift and window,
// [evaluator] kind and, for kind "command", argv. Unknown keys, wrong types and impossible values
// are pantopt::Error naming the file, the line, the table and the key, with a did-you-mean for
// misspelt names:
//   paper-350.toml:12: [refine] unknown key 'tolerence_deg' (did you mean 'tolerance_deg'?)
// The user-facing contract, key by key: docs/campaign-file.md. The reader: campaign_spec.cpp (the
// root and the tables in order) and one <table>_table.cpp per table, each with its key list
// (detail/campaign_tables.hpp).
//
// Example:
//   CampaignSpec spec = load_campaign_spec("data/campaigns/paper-350.toml");
//   WindowLimits limits = spec.problem.window.limits_at(spec.problem.speeds_kmh.front());
//   std::unique_ptr<Evaluator> evaluator = make_evaluator(spec.evaluator);
//   std::string fp = evaluator->fingerprint();        // stored with every result
//   surrogate::ModelKind kind = spec.surrogate.kind;  // typed: spec.refine.tolerance_deg, ...
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "pantopt/core/command_evaluator.hpp"
#include "pantopt/core/contact_window.hpp"
#include "pantopt/core/direction.hpp"
#include "pantopt/core/slurm_executor.hpp"
#include "pantopt/core/static_uplift.hpp"
#include "pantopt/doe/campaign_problem.hpp"
#include "pantopt/pantograph/baffle_aero.hpp"
#include "pantopt/surrogate/surrogate_options.hpp"

namespace pantopt::doe {

struct ProblemSpec {
  double angle_min_deg = 0.0;
  double angle_max_deg = 0.0;
  std::vector<Direction> directions = {Direction::downstream, Direction::upstream};
  std::vector<double> speeds_kmh;
  StaticUplift static_uplift = StaticUplift::constant(0.0);  // N, constant or over speed
  ContactWindow window = ContactWindow::paper_default();
  double air_density_kg_m3 = pantograph::kAirDensity_kg_m3;  // q = rho v^2 / 2 over speeds
  SpeedNoise noise_over_speed = SpeedNoise::force;           // the evaluations' noise over speed
};

enum class EvaluatorKind { model, command };

struct EvaluatorSpec {
  EvaluatorKind kind = EvaluatorKind::model;
  std::string model_case = "paper";  // kind model: the built-in pantograph case
  std::string model_parameters;      // kind model: parameter file (absolute); empty = default set
  CommandSettings command;           // kind command (campaign_dir filled in)
  double max_abs_uplift_N = kDefaultMaxAbsUpliftN;  // larger results are stored as failed
  double max_failure_fraction = 0.5;                // RefinementSettings::max_failure_fraction
  bool smoke_test = false;  // evaluate one design point first; stop when it fails
  // kind command: geometry for results carrying component loads (absolute; empty: the default
  // generic-1600 frame), through pantograph::ComponentStaticsEvaluator
  std::string geometry_path;
};

enum class ExecutorKind { local, slurm };

struct ExecutorSpec {  // kind "local": evaluations on this machine; "slurm": one batch job each
  ExecutorKind kind = ExecutorKind::local;
  int max_parallel = 1;  // evaluations at once (slurm: jobs in flight)
  SlurmSettings slurm;   // kind "slurm" (its max_parallel is the one above)
};

enum class DesignKind { explicit_angles, grid, lhs, sobol };

struct DesignSpec {
  DesignKind kind = DesignKind::grid;
  std::vector<double> angles_deg;  // explicit_angles
  int points = 3;                  // grid (levels, ends included), lhs, sobol
  unsigned seed = 1;               // lhs
};

struct CampaignSpec {
  std::string name;
  std::string file;          // the campaign file as named by the caller (for messages)
  std::string campaign_dir;  // absolute: the campaign file's folder
  std::string store_path;    // absolute
  std::string work_dir;      // absolute: run directories go here
  ProblemSpec problem;
  EvaluatorSpec evaluator;
  ExecutorSpec executor;
  DesignSpec design;
  RefinementSettings refine;  // batch defaults to max_parallel / 2, within 1..1024
  surrogate::SurrogateOptions surrogate = surrogate::user_defaults();
  std::string text;       // the file as read
  std::string text_hash;  // 16 hex digits (FNV-1a, 64 bit) of text
};

// Throws pantopt::Error when the file cannot be read or is not a valid campaign file.
CampaignSpec load_campaign_spec(const std::string& path);

// `file` names the text in messages; relative paths resolve against campaign_dir.
CampaignSpec parse_campaign_spec(const std::string& text, const std::string& file,
                                 const std::string& campaign_dir);

// The campaign's evaluator: a ModelEvaluator (pantograph/model_evaluator.hpp) or a
// CommandEvaluator. Throws pantopt::Error when the model's parameter file cannot be read.
std::unique_ptr<Evaluator> make_evaluator(const EvaluatorSpec& spec);

std::string to_string(EvaluatorKind kind);
std::string to_string(DesignKind kind);  // explicit | grid | lhs | sobol

}  // namespace pantopt::doe
