// pantopt sweep --store FILE.db [--campaign NAME] --speeds MIN:MAX:STEP | V1,V2,... [--json |
// --csv]
// [--static-uplift 80 | 200=70,...] [--window 110:180 | en50367-ac | 200=110:160,...]
// [--air-density 1.225] [--angles -17:17] [--model ...]:
// `pantopt optimize` at each speed of a list, plus the band of angles that keep both directions
// inside the window at that speed.
//
// Each speed's answer is speed_answer.hpp's SpeedAnswers::at(V), the one `optimize --speed V`
// prints (the same problem, options and model choice; the uplift-coefficient model is fitted once
// for all the speeds that need it), recorded in the store like optimize's. The band:
// SpeedAnswer::band(), a grid of kBandGridIntervals intervals over the angle bounds refined by
// bisection at both edges to kBandEdgeToleranceDeg.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "pantopt/app/commands.hpp"
#include "pantopt/app/json_format.hpp"
#include "pantopt/app/number_checks.hpp"
#include "pantopt/app/optimum_report.hpp"
#include "pantopt/app/speed_answer.hpp"
#include "pantopt/app/stored_study.hpp"
#include "pantopt/core/error.hpp"
#include "pantopt/core/evaluation_csv.hpp"
#include "pantopt/core/number_text.hpp"
#include "pantopt/core/results_store.hpp"

namespace pantopt::app {
namespace {

constexpr std::size_t kMaxSpeeds = 1000;

struct SweepOptions {
  StudyOptions study;
  ProblemOptions problem;
  std::string speeds;
  bool json = false;
  bool csv = false;
};

// Every speed plausible (core's speed_out_of_range).
std::vector<double> parse_speeds(const std::string& text) {
  return parse_plausible_grid(
      text, {"speeds", "the speed", speed_out_of_range, kMaxSpeeds,
             "MIN:MAX:STEP in km/h (MIN <= MAX, STEP > 0) or a list of speeds, each from " +
                 format_compact(kMinSpeedKmh) + " to " + format_compact(kMaxSpeedKmh) +
                 " km/h, e.g. 300:400:50 or 300,320,350"});
}

struct SweepRow {
  SpeedAnswer answer;
  std::optional<AngleBand> band;
  bool band_contiguous = true;
  nlohmann::json document;

  bool extrapolated() const {
    return (answer.basis.speed_model && answer.basis.speed_model->extrapolated) ||
           answer.optimum.window.extrapolated;
  }
};

std::string joined(const std::vector<std::string>& items, const std::string& separator) {
  std::string text;
  for (const auto& item : items) text += (text.empty() ? "" : separator) + item;
  return text;
}

void print_csv(std::ostream& out, const std::vector<SweepRow>& rows) {
  out << "speed_kmh,angle_deg,root_sd_deg,uplift_downstream_N,uplift_upstream_N,"
         "contact_downstream_N,contact_upstream_N,feasible,active_limit,band_min_deg,"
         "band_max_deg,extrapolated\n";
  for (const auto& row : rows) {
    const auto& o = row.answer.optimum;
    out << format_round_trip(row.answer.speed_kmh) << "," << format_round_trip(o.angle_deg) << ","
        << (std::isfinite(o.root_sd_deg) ? format_round_trip(o.root_sd_deg) : "") << ","
        << format_round_trip(o.down.uplift_N) << "," << format_round_trip(o.up.uplift_N) << ","
        << format_round_trip(o.down.contact_N) << "," << format_round_trip(o.up.contact_N) << ","
        << (o.feasible ? "true" : "false") << "," << csv_field(joined(o.active_constraints, "; "))
        << "," << (row.band ? format_round_trip(row.band->min_deg) : "") << ","
        << (row.band ? format_round_trip(row.band->max_deg) : "") << ","
        << (row.extrapolated() ? "true" : "false") << "\n";
  }
}

void print_text(std::ostream& out, const std::vector<SweepRow>& rows) {
  for (const auto& row : rows) {
    const auto& o = row.answer.optimum;
    std::ostringstream line;
    line << format_round_trip(row.answer.speed_kmh) << " km/h: " << std::fixed
         << std::setprecision(3);
    if (o.feasible)
      line << "angle " << o.angle_deg << " deg (sd " << o.root_sd_deg << " deg)";
    else
      line << "INFEASIBLE, least-violating angle " << o.angle_deg << " deg";
    line << std::setprecision(2) << ", uplift " << o.down.uplift_N << " / " << o.up.uplift_N
         << " N, contact " << o.down.contact_N << " / " << o.up.contact_N << " N (down / up)"
         << ", static " << row.answer.problem.static_uplift_N << " N, window " << o.window.min_N
         << "-" << o.window.max_N << " N" << (has_empty_window(o) ? " (empty)" : "")
         << std::setprecision(3);
    if (row.band)
      line << ", band " << row.band->min_deg << ".." << row.band->max_deg << " deg"
           << (row.band_contiguous ? "" : " (with gaps)");
    else
      line << ", no band";
    if (!o.active_constraints.empty()) line << "; active: " << joined(o.active_constraints, ", ");
    if (!o.broken_limits.empty()) {
      std::vector<std::string> broken;
      for (const auto& b : o.broken_limits) broken.push_back(b.message);
      line << "; broken: " << joined(broken, ", ");
    }
    if (row.extrapolated()) line << " (extrapolated)";
    out << line.str() << "\n";
  }
}

// The assumptions of all the answers, each once, in the order they first appear.
std::vector<std::string> all_assumptions(const std::vector<SweepRow>& rows) {
  std::vector<std::string> result;
  for (const auto& row : rows)
    if (row.answer.basis.speed_model)
      for (const auto& a : row.answer.basis.speed_model->assumptions)
        if (std::find(result.begin(), result.end(), a) == result.end()) result.push_back(a);
  return result;
}

int run_sweep(const SweepOptions& options) {
  const auto& given = options.study;
  // Options given are checked before the store is opened.
  const std::vector<double> speeds = parse_speeds(options.speeds);
  const GivenProblem given_problem = check_given_problem(options.problem, given);

  ResultsStore store = open_existing_store(given.store_path);
  const StudyProblem study = study_problem(store, given);
  ResolvedProblem problem =
      resolve_problem(given_problem, options.problem, given, study,
                      {"--speeds", "--static-uplift", "--window", "--angles", "--air-density",
                       "--noise-over-speed", "--model", "--kernel", "--trend", "--nugget"});
  SpeedAnswers answers(load_study_evaluations(store, given), std::move(problem));
  const std::string model_name = answers.problem().model_name();

  const bool record = can_record(store, "the optima are", std::cerr);
  std::vector<SweepRow> rows;
  std::vector<std::string> extrapolated_kmh;
  std::string evaluated_speeds;
  for (double speed_kmh : speeds) {
    std::ostringstream warning;  // one warning for all the speeds below
    SweepRow row{answers.at(speed_kmh, warning), std::nullopt, true, nullptr};
    if (row.answer.basis.speed_model && row.answer.basis.speed_model->extrapolated) {
      extrapolated_kmh.push_back(format_compact(speed_kmh));
      evaluated_speeds = row.answer.basis.speed_model->evaluated_speeds;
    }
    row.band = row.answer.band(&row.band_contiguous);
    row.document = row.answer.to_json(model_name);
    add_band(row.document, row.band, row.band_contiguous);
    rows.push_back(std::move(row));
  }
  // Only once every speed is answered, and in one transaction: a sweep that fails at one speed,
  // or whose writes fail, records nothing.
  if (record)
    store.in_one_transaction([&] {
      for (const auto& row : rows)
        store.record_optimum(std::nullopt, model_name, row.answer.speed_kmh,
                             json_text(row.document));
    });
  if (!extrapolated_kmh.empty())
    std::cerr << "pantopt: warning: " << joined(extrapolated_kmh, ", ") << " km/h lie outside the "
              << evaluated_speeds << ": the uplift coefficient is extrapolated in speed there\n";

  const AnswerBasis& basis = answers.problem().basis;
  const auto assumptions = all_assumptions(rows);
  if (options.json) {
    nlohmann::json document;
    document["answers"] = nlohmann::json::array();
    for (const auto& row : rows) document["answers"].push_back(row.document);
    document["problem_source"] = basis.problem_source;
    document["problem_overrides"] = basis.problem_overrides;
    document["problem"] = basis.problem_text;
    document["model"] = model_name;
    document["assumptions"] = assumptions;
    std::cout << json_text(versioned(document), 2) << "\n";
  } else if (options.csv) {
    print_csv(std::cout, rows);
  } else {
    print_text(std::cout, rows);
    print_basis(std::cout, basis);
    for (const auto& a : assumptions) std::cout << "  assumption: " << a << "\n";
  }
  return 0;  // infeasible speeds are answers, reported as such
}

}  // namespace

void add_sweep_command(CLI::App& app, int& exit_status) {
  auto options = std::make_shared<SweepOptions>();
  auto* command = app.add_subcommand(
      "sweep", "The optimize answer at each of a list of speeds, with the band inside the window");
  add_study_options(*command, options->study);
  command->remove_option(command->get_option("--speed"));  // --speeds instead
  command
      ->add_option("--speeds", options->speeds,
                   "Speeds in km/h: MIN:MAX:STEP (MAX included when reached) or V1,V2,... (at most "
                   "1000)")
      ->check(parsed_by(parse_speeds, "speeds"))
      ->required();
  add_problem_options(*command, options->problem);
  auto* json = command->add_flag("--json", options->json, "Print one JSON object");
  command->add_flag("--csv", options->csv, "Print a CSV table, one row per speed")->excludes(json);
  command->add_flag("--ipopt-output", options->problem.verbose_ipopt, "Show Ipopt's own output");
  command->callback([options, command, &exit_status] {
    note_given_options(*command, options->study);
    exit_status = run_sweep(*options);
  });
}

}  // namespace pantopt::app
