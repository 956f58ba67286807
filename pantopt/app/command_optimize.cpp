// pantopt optimize --store FILE.db [--speed 350] [--static-uplift 80] [--window 110:180 |
// --window en50367-ac] [--model kriging] [--angles -17:17] [--json]: the baffle angle that
// equalises the uplift in both directions, from surrogates of the stored evaluations.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "pantopt/app/commands.hpp"
#include "pantopt/app/number_checks.hpp"
#include "pantopt/app/optimum_report.hpp"
#include "pantopt/app/stored_study.hpp"
#include "pantopt/core/contact_window.hpp"
#include "pantopt/core/error.hpp"
#include "pantopt/core/number_text.hpp"
#include "pantopt/core/results_store.hpp"
#include "pantopt/doe/direction_models.hpp"

namespace pantopt::app {
namespace {

struct OptimizeOptions {
  StudyOptions study;
  double static_uplift_N = paper_case::kStaticUpliftN;
  std::string window =
      format_compact(paper_case::kWindowMinN) + ":" + format_compact(paper_case::kWindowMaxN);
  std::string angles =
      format_compact(paper_case::kAngleMinDeg) + ":" + format_compact(paper_case::kAngleMaxDeg);
  bool json = false;
  bool verbose_ipopt = false;
};

std::pair<double, double> parse_angle_range(const std::string& text) {
  const auto colon = text.find(':', 1);  // skip a leading minus sign
  if (colon != std::string::npos) {
    const auto lo = parse_finite_number(text.substr(0, colon));
    const auto hi = parse_finite_number(text.substr(colon + 1));
    if (lo && hi && *lo < *hi) return {*lo, *hi};
  }
  throw Error("--angles '" + text + "': expected MIN:MAX in deg with MIN < MAX, e.g. -17:17");
}

int run_optimize(const OptimizeOptions& options) {
  const auto window = ContactWindow::parse(options.window);
  const auto [angle_min, angle_max] = parse_angle_range(options.angles);
  ResultsStore store = open_existing_store(options.study.store_path);
  const auto evaluations = load_study_evaluations(store, options.study);
  const auto models = doe::fit_direction_models(evaluations, options.study.speed_kmh,
                                                surrogate_options(options.study));
  optimize::EqualisationProblem problem;
  problem.angle_min_deg = angle_min;
  problem.angle_max_deg = angle_max;
  problem.static_uplift_N = options.static_uplift_N;
  problem.window = window.limits_at(options.study.speed_kmh);
  problem.print_ipopt = options.verbose_ipopt;
  const auto optimum = optimize::EqualisationSolver(problem, models.model(Direction::downstream),
                                                    models.model(Direction::upstream))
                           .run();
  const auto document =
      to_json(optimum, options.study.model, options.study.speed_kmh, options.static_uplift_N);
  store.record_optimum(std::nullopt, options.study.model, options.study.speed_kmh, document.dump());
  if (options.json)
    std::cout << document.dump(2) << "\n";
  else
    print_optimum(std::cout, optimum, options.study.speed_kmh);
  return 0;  // an infeasible problem is an answer, reported as such, not an error
}

}  // namespace

void add_optimize_command(CLI::App& app, int& exit_status) {
  auto options = std::make_shared<OptimizeOptions>();
  auto* command = app.add_subcommand(
      "optimize", "Baffle angle that equalises the uplift in both directions within the window");
  add_study_options(*command, options->study);
  command->add_option("--static-uplift", options->static_uplift_N, "Static uplift in N")
      ->check(non_negative_number())
      ->capture_default_str();
  command
      ->add_option("--window", options->window,
                   "Contact-force window: MIN:MAX in N, or en50367-ac[:LOWER]")
      ->capture_default_str();
  command->add_option("--angles", options->angles, "Baffle angle bounds MIN:MAX in deg")
      ->capture_default_str();
  command->add_flag("--json", options->json, "Print one JSON object");
  command->add_flag("--ipopt-output", options->verbose_ipopt, "Show Ipopt's own output");
  command->callback([options, &exit_status] { exit_status = run_optimize(*options); });
}

}  // namespace pantopt::app
