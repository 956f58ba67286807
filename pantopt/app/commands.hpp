// The pantopt subcommands. Each add_*_command registers one subcommand with its options on the
// CLI11 application; its callback runs the command and stores its exit status in `exit_status`
// (0 done, 1 error). Errors are thrown as pantopt::Error and reported by run_cli().
//
// Example:
//   #include <CLI/CLI.hpp>
//   CLI::App app{"pantopt"};
//   int exit_status = 0;
//   add_eval_command(app, exit_status);  // `pantopt eval ...` sets exit_status when it runs
#pragma once

namespace CLI {
class App;
}

namespace pantopt::app {

void add_import_command(CLI::App& app, int& exit_status);
void add_fit_command(CLI::App& app, int& exit_status);
void add_optimize_command(CLI::App& app, int& exit_status);
void add_mbs_command(CLI::App& app, int& exit_status);
void add_eval_command(CLI::App& app, int& exit_status);
void add_run_command(CLI::App& app, int& exit_status);
void add_status_command(CLI::App& app, int& exit_status);
void add_calibrate_command(CLI::App& app, int& exit_status);
void add_sweep_command(CLI::App& app, int& exit_status);
void add_export_command(CLI::App& app, int& exit_status);
void add_predict_command(CLI::App& app, int& exit_status);
void add_report_command(CLI::App& app, int& exit_status);

}  // namespace pantopt::app
