#include "pantopt/app/cli.hpp"

#include <CLI/CLI.hpp>

namespace pantopt::app {

int run_cli(int argc, char** argv) {
  CLI::App app{"pantopt: surrogate-based design optimisation of a pantograph's aerodynamic uplift"};
  app.require_subcommand(1);
  CLI11_PARSE(app, argc, argv);
  return 0;
}

}  // namespace pantopt::app
