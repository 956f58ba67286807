// pantopt report --store FILE.db [--campaign NAME] --out report.html: one self-contained HTML page
// of a stored campaign (report_content.hpp: what it computes, read-only on the store;
// report_html.hpp: the page and its plots, drawn by gnuplot: report_gnuplot.hpp).
#include <CLI/CLI.hpp>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <memory>

#include "pantopt/app/commands.hpp"
#include "pantopt/app/number_checks.hpp"
#include "pantopt/app/output_file.hpp"
#include "pantopt/app/report_content.hpp"
#include "pantopt/app/report_gnuplot.hpp"
#include "pantopt/app/report_html.hpp"
#include "pantopt/core/error.hpp"

namespace pantopt::app {
namespace {

struct ReportOptions {
  ReportRequest request;
  std::string out;
};

int run_report(const ReportOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  refuse_output_over_data(options.out, options.request.store_path, "--out");
  Gnuplot gnuplot;  // first: a missing gnuplot is said before any fitting
  const ReportContent content = collect_report_content(options.request);
  const std::string html = render_report_html(content, gnuplot);
  write_replacing(options.out, html);
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  std::cout << "report of campaign '" << content.campaign.name << "' ("
            << content.evaluations.size() << " evaluations) written to " << options.out << " in "
            << std::fixed << std::setprecision(1) << elapsed.count() << " s\n";
  return 0;
}

}  // namespace

void add_report_command(CLI::App& app, int& exit_status) {
  auto options = std::make_shared<ReportOptions>();
  auto* command = app.add_subcommand(
      "report", "Write a self-contained HTML report of a stored campaign, with plots by gnuplot");
  command->add_option("--store", options->request.store_path, "Results store (SQLite file)")
      ->required();
  command
      ->add_option("--campaign", options->request.campaign,
                   "The campaign to report (default: the store's only campaign)")
      ->check(campaign_name());
  command->add_option("--out", options->out, "The HTML file to write")->required();
  command->callback([options, &exit_status] { exit_status = run_report(*options); });
}

}  // namespace pantopt::app
