// Stored study: the evaluations of a results store that a fit or an optimisation uses, and the
// options shared by the subcommands that fit models to them (--store, --campaign, --model,
// --kernel, --trend, --nugget, --speed).
//
// Example:
//   #include <CLI/CLI.hpp>
//   #include "pantopt/core/results_store.hpp"
//   #include "pantopt/doe/direction_models.hpp"
//   CLI::App command{"fit"};
//   StudyOptions options;
//   add_study_options(command, options);       // --store, --campaign, --speed, --model, ...
//   auto evaluations = load_study_evaluations(open_existing_store(options.store_path), options);
//   auto models = doe::fit_direction_models(evaluations, options.speed_kmh,
//                                           surrogate_options(options));
#pragma once

#include <string>
#include <vector>

#include "pantopt/core/evaluation.hpp"
#include "pantopt/core/paper_case.hpp"
#include "pantopt/surrogate/surrogate_options.hpp"

namespace CLI {
class App;
}

namespace pantopt {
class ResultsStore;
}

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
};

void add_study_options(CLI::App& command, StudyOptions& options);

// Opens an existing store; throws pantopt::Error when the file does not exist.
ResultsStore open_existing_store(const std::string& path);

// Successful evaluations of the chosen campaign(s); throws pantopt::Error when the campaign does
// not exist.
std::vector<Evaluation> load_study_evaluations(const ResultsStore& store,
                                               const StudyOptions& options);

// The options the command line asks for; throws pantopt::Error naming the option for a nugget
// setting that is not a name nor an allowed number (the rule: surrogate::validate()).
surrogate::SurrogateOptions surrogate_options(const StudyOptions& options);

}  // namespace pantopt::app
