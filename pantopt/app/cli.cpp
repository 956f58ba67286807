#include "pantopt/app/cli.hpp"
#include "pantopt/core/terminal_text.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "pantopt/app/commands.hpp"
#include "pantopt/core/did_you_mean.hpp"
#include "pantopt/core/error.hpp"
#include "pantopt/core/version.hpp"

namespace pantopt::app {
namespace {

// CLI11 ends its messages with "Run with --help for more information."; a user gets one line.
std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

// "; did you mean 'x'?" when `word` is close to one of `names`, else " (expected one of: ...)".
std::string suggestion(const std::string& word, const std::vector<std::string>& names) {
  if (const auto closest = closest_name(word, names)) return "; did you mean '" + *closest + "'?";
  return name_hint(word, names);
}

std::vector<std::string> long_option_names(const CLI::App& command) {
  std::vector<std::string> names;
  for (const CLI::Option* option : command.get_options())
    for (const std::string& name : option->get_lnames()) names.push_back("--" + name);
  return names;
}

// The one-line message of a parse error with a did-you-mean, for a mistyped subcommand (the
// first word that is no option) or a mistyped long option (one the subcommand given, or pantopt
// itself, does not have); empty when neither is the case.
std::string mistyped_name_message(CLI::App& app, int argc, char** argv) {
  std::vector<std::string> subcommands;
  for (const CLI::App* command : app.get_subcommands([](CLI::App*) { return true; }))
    subcommands.push_back(command->get_name());
  CLI::App* command = nullptr;
  for (int i = 1; i < argc; ++i) {
    std::string word = argv[i];
    if (word == "--") break;
    if (word.rfind("--", 0) == 0) {
      word = word.substr(0, word.find('='));
      const auto names = long_option_names(command ? *command : app);
      if (std::find(names.begin(), names.end(), word) == names.end())
        return "unknown option '" + word + "'" +
               (command ? " of pantopt " + command->get_name() : std::string()) +
               suggestion(word, names);
      continue;
    }
    if (command || word.empty() || word[0] == '-') continue;
    for (CLI::App* candidate : app.get_subcommands([](CLI::App*) { return true; }))
      if (candidate->check_name(word)) command = candidate;
    if (!command) return "unknown subcommand '" + word + "'" + suggestion(word, subcommands);
  }
  return {};
}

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
  add_export_command(app, exit_status);
  add_predict_command(app, exit_status);
  add_report_command(app, exit_status);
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
    const std::string mistyped = mistyped_name_message(app, argc, argv);
    std::cerr << "pantopt: " << (mistyped.empty() ? first_line(e.what()) : mistyped)
              << " (see pantopt --help)\n";
    return 2;
  } catch (const Error& e) {
    std::cerr << "pantopt: error: " << terminal_text(e.what(), true) << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "pantopt: internal error: " << e.what() << "\n";
    return 1;
  }
  // A full disk or a closed descriptor must not end as success with half an answer written.
  // (The write that failed may have been any earlier one: its errno is gone by now.)
  std::cout.flush();
  if (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout)) {
    std::cerr << "pantopt: error: writing to the standard output failed (a full disk, or a "
                 "closed pipe?); the output is incomplete\n";
    return 1;
  }
  return exit_status;
}

}  // namespace pantopt::app
