#include "pantopt/app/cli.hpp"
#include "pantopt/core/terminal_text.hpp"

#include <CLI/CLI.hpp>
#include <iostream>

#include "pantopt/app/commands.hpp"
#include "pantopt/core/error.hpp"
#include "pantopt/core/version.hpp"

namespace pantopt::app {
namespace {

// CLI11 ends its messages with "Run with --help for more information."; a user gets one line.
std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

}  // namespace

int run_cli(int argc, char** argv) {
  CLI::App app{"pantopt: surrogate-based design optimisation of a pantograph's aerodynamic uplift",
               "pantopt"};
  app.require_subcommand(1, 1);
  app.set_version_flag("--version", std::string("pantopt ") + kVersion);
  int exit_status = 0;
  add_import_command(app, exit_status);
  add_fit_command(app, exit_status);
  add_optimize_command(app, exit_status);
  add_sweep_command(app, exit_status);
  add_mbs_command(app, exit_status);
  add_eval_command(app, exit_status);
  add_run_command(app, exit_status);
  add_status_command(app, exit_status);
  add_calibrate_command(app, exit_status);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return 0;
  } catch (const CLI::CallForAllHelp&) {
    std::cout << app.help("", CLI::AppFormatMode::All);
    return 0;
  } catch (const CLI::CallForVersion&) {
    std::cout << "pantopt " << kVersion << "\n";
    return 0;
  } catch (const CLI::ParseError& e) {
    std::cerr << "pantopt: " << first_line(e.what()) << " (see pantopt --help)\n";
    return 2;
  } catch (const Error& e) {
    std::cerr << "pantopt: error: " << terminal_text(e.what(), true) << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "pantopt: internal error: " << e.what() << "\n";
    return 1;
  }
  return exit_status;
}

}  // namespace pantopt::app
