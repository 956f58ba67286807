// pantopt eval --angle A --direction D --speed V [--json]: one evaluation of the built-in model
// (or of another parameter set with --parameters).
#include <CLI/CLI.hpp>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "pantopt/app/commands.hpp"
#include "pantopt/app/json_format.hpp"
#include "pantopt/app/number_checks.hpp"
#include "pantopt/core/design_point.hpp"
#include "pantopt/core/direction.hpp"
#include "pantopt/core/error.hpp"
#include "pantopt/core/number_text.hpp"
#include "pantopt/core/paper_case.hpp"
#include "pantopt/core/terminal_text.hpp"
#include "pantopt/pantograph/model_evaluator.hpp"

namespace pantopt::app {
namespace {

struct EvalOptions {
  std::string angle = "";  // empty or "none": no baffle
  std::string direction;
  double speed_kmh = paper_case::kSpeedKmh;
  std::string parameters_path;
  bool json = false;
};

// No angle for "" and "none"; else a plausible angle (core's angle_out_of_range).
std::optional<double> parse_angle(const std::string& text) {
  if (text.empty() || text == "none") return std::nullopt;
  const auto value = parse_finite_number(text);
  if (!value) throw Error(quoted_value(text) + " is not a number of deg (or 'none')");
  const std::string out_of_range = angle_out_of_range(*value);
  if (!out_of_range.empty()) throw Error("the angle " + out_of_range);
  return value;
}

int run_eval(const EvalOptions& options) {
  const DesignPoint point{parse_angle(options.angle), parse_direction(options.direction),
                          options.speed_kmh};
  const auto evaluator = pantograph::make_model_evaluator(options.parameters_path);
  const Evaluation e = evaluator->evaluate(point, {});
  if (options.json) {
    nlohmann::json document = {
        {"angle_deg", point.angle_deg ? nlohmann::json(*point.angle_deg) : nlohmann::json(nullptr)},
        {"direction", to_string(point.direction)},
        {"speed_kmh", point.speed_kmh},
        {"status", to_string(e.status)},
        {"source", evaluator->fingerprint()}};
    if (e.uplift_N) document["uplift_N"] = *e.uplift_N;
    if (e.baffle_lift_N) document["baffle_lift_N"] = *e.baffle_lift_N;
    for (const auto& [name, value] : e.outputs) document[name] = value;
    if (!e.ok()) document["message"] = e.message;
    std::cout << json_text(versioned(document), 2) << "\n";
  } else if (e.ok()) {
    std::cout << point.describe() << ": uplift " << std::setprecision(6) << *e.uplift_N << " N";
    if (e.baffle_lift_N) std::cout << " (baffle lift " << *e.baffle_lift_N << " N)";
    std::cout << "\n";
  } else {
    std::cerr << "pantopt: evaluation failed: " << e.message << "\n";
  }
  return e.ok() ? 0 : 1;
}

}  // namespace

void add_eval_command(CLI::App& app, int& exit_status) {
  auto options = std::make_shared<EvalOptions>();
  auto* command =
      app.add_subcommand("eval", "Evaluate the built-in pantograph model at one design point");
  command
      ->add_option("--angle", options->angle,
                   "Baffle angle in deg, within +/-90 ('none': no baffle)")
      ->required()
      ->check(parsed_by(parse_angle, "angle"));
  command
      ->add_option("--direction", options->direction,
                   "Running direction: downstream (knuckle-downstream, down) or upstream")
      ->required()
      ->check([](const std::string& text) {
        try {
          parse_direction(text);
          return std::string();
        } catch (const Error& e) {
          return std::string(e.what());
        }
      });
  command->add_option("--speed", options->speed_kmh, "Train speed in km/h")
      ->transform(speed_number())
      ->capture_default_str();
  command->add_option("--parameters", options->parameters_path,
                      "Model parameter file (default: the committed calibrated set)");
  command->add_flag("--json", options->json, "Print one JSON object");
  command->callback([options, &exit_status] { exit_status = run_eval(*options); });
}

}  // namespace pantopt::app
