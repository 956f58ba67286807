// Stored study: the evaluations of a results store that a fit or an optimisation uses, the
// options shared by the subcommands that fit models to them (--store, --campaign, --model,
// --kernel, --trend, --nugget, --speed), and the problem they answer: the campaign's own (its
// stored campaign file) or the paper's defaults, options given on the command line overriding.
//
// Which campaign's problem applies (study_problem()): the campaign named by --campaign, or,
// without --campaign, the store's only campaign; in both cases only when its stored text is a
// campaign file (written by `pantopt run`). Imported tables have none, and a store holding
// several campaigns without --campaign mixes them: the paper's defaults apply then, but for the
// speeds, which are those of the evaluations fitted (so a store of several speeds needs --speed).
//
// Example:
//   #include <CLI/CLI.hpp>
//   #include "pantopt/core/results_store.hpp"
//   #include "pantopt/doe/direction_models.hpp"
//   CLI::App command{"fit"};
//   StudyOptions options;
//   add_study_options(command, options);       // --store, --campaign, --speed, --model, ...
//   command.callback([&] { note_given_options(command, options); });
//   ResultsStore store = open_existing_store(options.store_path);
//   StudyProblem problem = study_problem(store, options);   // problem.source: "defaults", ...
//   auto evaluations = load_study_evaluations(store, options);
//   auto models = doe::fit_direction_models(evaluations, study_speed_kmh(problem, options),
//                                           surrogate_options(options, problem));
#pragma once

#include <optional>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "pantopt/core/evaluation.hpp"
#include "pantopt/core/paper_case.hpp"
#include "pantopt/doe/campaign/campaign_spec.hpp"
#include "pantopt/surrogate/surrogate_options.hpp"

namespace CLI {
class App;
}

namespace pantopt {
class ResultsStore;
struct CampaignRecord;
}  // namespace pantopt

namespace pantopt::app {

// The surrogate settings as the command line gives them; names, defaults and rules are the
// surrogate layer's (surrogate/surrogate_options.hpp).
struct StudyOptions {
  std::string store_path;
  std::string campaign;  // empty = every campaign in the store
  std::string model = surrogate::to_string(surrogate::user_defaults().kind);
  std::string kernel = surrogate::kernel_setting(surrogate::user_defaults());  // or "auto"
  std::string trend = surrogate::to_string(surrogate::user_defaults().trend);
  std::string nugget = surrogate::nugget_setting(surrogate::user_defaults());  // or a number
  double speed_kmh = paper_case::kSpeedKmh;
  // The options given on the command line ("--speed", "--trend", ...): note_given_options().
  std::set<std::string> given;

  bool was_given(const std::string& option) const { return given.count(option) > 0; }
};

void add_study_options(CLI::App& command, StudyOptions& options);

// Records in options.given which of the command's options the command line gave (CLI11 count()),
// so that only those override a campaign's problem. Call it from the command's callback.
void note_given_options(const CLI::App& command, StudyOptions& options);

// The problem a fit or an optimisation answers, before command-line overrides.
struct StudyProblem {
  std::string source = "defaults";  // or "campaign NAME"
  // The store whose evaluations' distinct speeds problem.speeds_kmh are (no campaign file); empty
  // when they are the campaign's, or the paper's 350 km/h (nothing evaluated).
  std::string speeds_evaluated_in;
  std::optional<std::string> campaign;
  // Angle bounds, speeds, static uplift, window, air density: the campaign's, or the paper's case
  // (one speed).
  doe::ProblemSpec problem;
  surrogate::SurrogateOptions surrogate = surrogate::user_defaults();
};

// The campaign's problem (see the top of this file), or the paper's defaults. Throws
// pantopt::Error when the campaign named does not exist or its stored campaign file no longer
// reads as one.
StudyProblem study_problem(const ResultsStore& store, const StudyOptions& options);

// --speed when given; else the campaign's speed when it has one, or the evaluations' one speed
// (no campaign file); else the paper's 350 km/h (nothing evaluated).
// Throws pantopt::Error when the campaign has several speeds and --speed was not given.
double study_speed_kmh(const StudyProblem& problem, const StudyOptions& options);

// Opens an existing store (ResultsStore::open_existing); throws pantopt::Error when the file does
// not exist or is empty, and leaves it as it was. When the file or its folder may not be written
// by this user, or when it has hard links (other names of the file: writing through more than one
// name could corrupt the store, see ResultsStore), opens it read-only
// (ResultsStore::open_read_only): the commands then read and do not record (can_record()).
ResultsStore open_existing_store(const std::string& path);
// The store's campaign of that name; throws pantopt::Error naming the store and the campaigns it
// holds (the nearest name when it looks like a typo) when there is none.
CampaignRecord named_campaign(const ResultsStore& store, const std::string& name);
// False (with a note on `notes`) when `store` is read-only, so that `what` (the fit, the optimum)
// is not recorded; true when it can be.
bool can_record(const ResultsStore& store, const std::string& what, std::ostream& notes);

// Successful evaluations of the chosen campaign(s); throws pantopt::Error when the campaign does
// not exist.
std::vector<Evaluation> load_study_evaluations(const ResultsStore& store,
                                               const StudyOptions& options);

// The problem's surrogate settings with each of --model, --kernel, --trend, --nugget that was
// given replacing its part; without a campaign, the options as they are (given or defaults).
// A --nugget that is not a name nor an allowed number (the rule: surrogate::validate()) is a
// usage error when it is parsed (add_study_options' check, exit status 2), never seen here.
surrogate::SurrogateOptions surrogate_options(const StudyOptions& options,
                                              const StudyProblem& problem);

}  // namespace pantopt::app
