// Stored study: the evaluations of a results store that a fit or an optimisation uses, and the
// options shared by the subcommands that fit models to them (--store, --campaign, --model).
#pragma once

#include <string>
#include <vector>

#include "pantopt/core/evaluation.hpp"
#include "pantopt/core/paper_case.hpp"
#include "pantopt/surrogate/factory.hpp"

namespace CLI {
class App;
}

namespace pantopt {
class ResultsStore;
}

namespace pantopt::app {

struct StudyOptions {
  std::string store_path;
  std::string campaign;  // empty = every campaign in the store
  std::string model = "kriging";
  std::string kernel = "auto";  // matern52 | gaussian | auto (the likelier of the two)
  std::string trend = "constant";
  std::string nugget =
      "auto";  // none | estimated | auto | a number (fixed, relative to the variance)
  double speed_kmh = paper_case::kSpeedKmh;
};

void add_study_options(CLI::App& command, StudyOptions& options);

// Opens an existing store; throws pantopt::Error when the file does not exist.
ResultsStore open_existing_store(const std::string& path);

// Successful evaluations of the chosen campaign(s); throws pantopt::Error when the campaign does
// not exist.
std::vector<Evaluation> load_study_evaluations(const ResultsStore& store,
                                               const StudyOptions& options);

surrogate::SurrogateOptions surrogate_options(const StudyOptions& options);

}  // namespace pantopt::app
