// Report HTML: the page `pantopt report` writes from a ReportContent: one self-contained HTML file
// (inline CSS, inline SVG plots drawn by gnuplot, no script, no font or other file fetched).
//
// Plots (each a <figure class="plot" id="..."> holding gnuplot's SVG and a caption; ids name the
// speed as in "350" or "287_5"):
//   plot-uplift-downstream-V, plot-uplift-upstream-V  evaluated uplift (failed ones as red crosses
//       at the bottom, labelled F1, F2, ... as in the evaluations table, reasons in the caption),
//       surrogate mean and 95% band, the window minus the static uplift, optimum and verification
//   plot-mismatch-V      D = U_down - U_up with its 95% band, evaluated pairs, root +/- 1.96 sd
//   plot-convergence     estimated angle +/- 1.96 sd per replayed step and its sd (right axis)
//       against the evaluations spent
//   plot-loo-V           leave-one-out predicted vs evaluated per direction, Q2 and RMSE
//   plot-speed-angle, plot-speed-window  (campaigns over speeds) the angle vs speed with its band
//       and the band of feasible angles; the window, static uplift and contact forces per speed
// Tables (<table id="...">): table-settings, table-evaluations (one row per evaluation, class
// "failed" on failed rows), table-fits, table-solver.
//
// Example:
//   ReportRequest request;
//   request.store_path = "paper-350.db";
//   Gnuplot gnuplot;
//   std::string html = render_report_html(collect_report_content(request), gnuplot);
#pragma once

#include <string>

#include "pantopt/app/report_content.hpp"
#include "pantopt/app/report_gnuplot.hpp"

namespace pantopt::app {

// Throws pantopt::Error when gnuplot fails on a plot.
std::string render_report_html(const ReportContent& content, Gnuplot& gnuplot);

// Text with &, <, >, " and ' escaped for HTML.
std::string html_escaped(const std::string& text);

}  // namespace pantopt::app
