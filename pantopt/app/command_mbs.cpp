// pantopt mbs --geometry FILE --loads FILE.json [--height M] [--json]: the aerodynamic uplift of
// one set of component loads through the multibody statics, with each component's contribution.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <optional>

#include "pantopt/app/commands.hpp"
#include "pantopt/app/json_format.hpp"
#include "pantopt/app/number_checks.hpp"
#include "pantopt/pantograph/geometry.hpp"
#include "pantopt/pantograph/statics_report.hpp"

namespace pantopt::app {
namespace {

struct MbsOptions {
  std::string geometry_path;
  std::string loads_path;
  double height_m = 0.0;
  bool json = false;
};

}  // namespace

void add_mbs_command(CLI::App& app, int& exit_status) {
  auto options = std::make_shared<MbsOptions>();
  auto* command = app.add_subcommand(
      "mbs", "Uplift at the contact from component loads (forces, moments) by multibody statics");
  command->add_option("--geometry", options->geometry_path,
                      "Pantograph geometry (TOML; default: data/pantographs/generic-1600.toml)");
  command
      ->add_option("--loads", options->loads_path,
                   "Component loads (JSON: {\"components\": {name: {Fx_N, Fz_N, My_Nm}}})")
      ->required();
  auto* height = command
                     ->add_option("--height", options->height_m,
                                  "Contact height above the base in m (default: working height)")
                     ->transform(positive_number());
  command->add_flag("--json", options->json, "Print one JSON object");
  command->callback([options, height, &exit_status] {
    const std::string geometry = options->geometry_path.empty()
                                     ? pantograph::default_geometry_path()
                                     : options->geometry_path;
    const auto result = pantograph::uplift_from_files(
        geometry, options->loads_path,
        height->count() ? std::optional<double>(options->height_m) : std::nullopt);
    if (options->json)
      std::cout << json_text(versioned(nlohmann::ordered_json::parse(
                                 pantograph::statics_report_json(result))),
                             2)
                << "\n";
    else
      std::cout << pantograph::statics_report_text(result);
    exit_status = 0;
  });
}

}  // namespace pantopt::app
