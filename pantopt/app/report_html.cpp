#include "pantopt/app/report_html.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>

#include "pantopt/core/number_text.hpp"
#include "pantopt/core/speed.hpp"
#include "pantopt/core/version.hpp"
#include "pantopt/doe/contour_criterion.hpp"
#include "pantopt/doe/verification.hpp"

namespace pantopt::app {
namespace {

constexpr double kZ95 = 1.959963984540054;  // the 97.5% normal quantile: 95% bands

const char* const kStyle = R"(
body { font-family: sans-serif; font-size: 15px; color: #222; margin: 0 auto; padding: 12px 24px;
       max-width: 1220px; line-height: 1.4; }
h1 { font-size: 24px; margin: 8px 0; } h2 { font-size: 20px; margin: 28px 0 8px;
     border-bottom: 1px solid #ccc; } h3 { font-size: 17px; margin: 18px 0 6px; }
.meta { color: #555; font-size: 13px; }
.summary { background: #f4f7fb; border: 1px solid #d5deea; padding: 8px 14px; margin: 10px 0; }
.summary p { margin: 4px 0; }
.bad { color: #b00020; font-weight: bold; } .good { color: #1b7a1b; font-weight: bold; }
figure.plot { margin: 12px 0 20px; max-width: 1000px; }
figure.plot svg { width: 100%; height: auto; display: block; border: 1px solid #e2e2e2; }
figcaption { font-size: 14px; color: #333; margin-top: 4px; }
figcaption ul { margin: 2px 0; }
.note { font-size: 14px; color: #444; }
table { border-collapse: collapse; font-size: 13px; margin: 6px 0 14px; }
th, td { border: 1px solid #ccc; padding: 3px 7px; text-align: left; vertical-align: top; }
th { background: #eef1f5; } td.num { text-align: right; font-variant-numeric: tabular-nums; }
tr.failed td { background: #fdecec; } tr.pending td { background: #fff8e0; }
td.path { font-family: monospace; font-size: 12px; word-break: break-all; max-width: 280px; }
pre { background: #f6f6f6; border: 1px solid #ddd; padding: 8px; font-size: 12px; overflow-x: auto; }
.scroll { overflow-x: auto; }
)";

std::string dat(double x) {
  if (!std::isfinite(x)) return "NaN";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", x);
  return buffer;
}

std::string fixed(double x, int digits) {
  if (std::isnan(x)) return "&ndash;";
  if (std::isinf(x)) return x > 0 ? "&infin;" : "-&infin;";
  std::ostringstream text;
  text << std::fixed << std::setprecision(digits) << x;
  return text.str();
}

std::string speed_id(double speed_kmh) {
  std::string text = format_compact(speed_kmh);
  std::replace(text.begin(), text.end(), '.', '_');
  return text;
}

std::string speed_text(double speed_kmh) { return format_compact(speed_kmh) + " km/h"; }

std::string verdict_text(doe::VerificationVerdict verdict) {
  switch (verdict) {
    case doe::VerificationVerdict::verified:
      return "verified";
    case doe::VerificationVerdict::nothing_evaluated:
      return "not verified: no angle evaluated in both directions";
    case doe::VerificationVerdict::candidate_too_far:
      return "not verified: the nearest evaluated angle lies beyond the tolerance";
    case doe::VerificationVerdict::candidate_outside_window:
      return "not verified: every evaluated angle within the tolerance leaves the window";
    case doe::VerificationVerdict::mismatch_too_large:
      return "not verified: the evaluated mismatch over the slope exceeds the tolerance";
    case doe::VerificationVerdict::root_sd_too_large:
      return "not verified: the root's sd exceeds the accepted sd";
    case doe::VerificationVerdict::violation_above_least:
      return "not verified: the evaluated least violation exceeds the accepted one";
    case doe::VerificationVerdict::feasibility_uncertain:
      return "not verified: at an unexplored angle the surrogates may still meet the window "
             "better";
  }
  return "?";
}

// The sentences of the broken limits ("upstream contact 183.1 N > 180 N by 3.1 N").
std::vector<std::string> broken_limit_messages(const std::vector<optimize::BrokenLimit>& limits) {
  std::vector<std::string> messages;
  for (const auto& limit : limits) messages.push_back(limit.message);
  return messages;
}

std::string joined(const std::vector<std::string>& items, const std::string& separator) {
  std::string text;
  for (const auto& item : items) text += (text.empty() ? "" : separator) + item;
  return text;
}

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double x) {
    if (std::isfinite(x)) lo = std::min(lo, x), hi = std::max(hi, x);
  }
  // Padded by `pad` of the span on each side (a span of at least 1 unit).
  Range padded(double pad) const {
    Range r = *this;
    if (!std::isfinite(r.lo)) r.lo = 0.0, r.hi = 1.0;
    const double span = std::max(r.hi - r.lo, 1.0);
    r.lo -= pad * span;
    r.hi += pad * span;
    return r;
  }
};

// One series of a plot: its data file and the `plot` clause using it. Empty data: the series
// draws the file an earlier series of the plot wrote (other columns of it), or, when none did,
// nothing (e.g. no failed evaluation).
struct Series {
  std::string file;
  std::string data;
  std::string clause;  // e.g. "using 1:2 with lines title 'mean'"
};

class PlotBuilder {
 public:
  explicit PlotBuilder(std::string id) { plot_.id = std::move(id); }
  void set(const std::string& line) { setup_ += line + "\n"; }
  void add(const Series& series) {
    const auto written = plot_.data.find(series.file);
    if (series.data.empty() && (written == plot_.data.end() || written->second.empty())) return;
    plot_.data[series.file] += series.data;
    clauses_.push_back(gnuplot_quoted(series.file) + " " + series.clause);
  }
  int series() const { return static_cast<int>(clauses_.size()); }
  std::string svg(Gnuplot& gnuplot) {
    plot_.script = setup_ + "plot " + joined(clauses_, ", \\\n     ") + "\n";
    return gnuplot.svg(plot_);
  }
  const std::string& id() const { return plot_.id; }

 private:
  GnuplotPlot plot_;
  std::string setup_;
  std::vector<std::string> clauses_;
};

const char* const kCommonSetup =
    "set grid lc rgb '#dddddd'\n"
    "set key below maxrows 3 width -2\n"
    "set border lw 1\n"
    "set tics nomirror\n";

std::string title(const std::string& text) { return gnuplot_quoted(text) + " noenhanced"; }

std::string figure(PlotBuilder& plot, Gnuplot& gnuplot, const std::string& caption) {
  const int series = plot.series();
  const std::string svg = plot.svg(gnuplot);
  return "<figure class=\"plot\" id=\"" + plot.id() + "\" data-series=\"" + std::to_string(series) +
         "\">\n" + svg + "\n<figcaption>" + caption + "</figcaption>\n</figure>\n";
}

// Failed evaluations labelled F1, F2, ... in row order; the label of a row id.
std::map<std::int64_t, std::string> failure_labels(const ReportContent& content) {
  std::map<std::int64_t, std::string> labels;
  int n = 0;
  for (const auto& row : content.evaluations)
    if (row.evaluation.status == EvaluationStatus::failed)
      labels[row.id] = "F" + std::to_string(++n);
  return labels;
}

bool at_speed(const Evaluation& e, double speed_kmh) {
  return same_speed(e.point.speed_kmh, speed_kmh) && e.point.angle_deg.has_value();
}

std::string uplift_plot(const ReportContent& content, const SpeedPart& part, Direction d,
                        const std::map<std::int64_t, std::string>& labels, Gnuplot& gnuplot) {
  const SpeedAnswer& answer = *part.answer;
  const auto& direction = part.directions[index(d)];
  const double amin = answer.problem.angle_min_deg, amax = answer.problem.angle_max_deg;
  const double wlo = answer.problem.window.min_N - answer.problem.static_uplift_N;
  const double whi = answer.problem.window.max_N - answer.problem.static_uplift_N;

  Range y;
  y.add(wlo);
  y.add(whi);
  std::string curve, ok, failed, failed_labels;
  for (const auto& p : direction.curve) {
    curve += dat(p.angle_deg) + " " + dat(p.mean_N) + " " + dat(p.mean_N - kZ95 * p.sd_N) + " " +
             dat(p.mean_N + kZ95 * p.sd_N) + "\n";
    y.add(p.mean_N - kZ95 * p.sd_N);
    y.add(p.mean_N + kZ95 * p.sd_N);
  }
  std::vector<const StoredEvaluation*> failures;
  for (const auto& row : content.evaluations) {
    const Evaluation& e = row.evaluation;
    if (e.point.direction != d || !at_speed(e, part.speed_kmh)) continue;
    if (e.ok()) {
      ok += dat(*e.point.angle_deg) + " " + dat(*e.uplift_N) + "\n";
      y.add(*e.uplift_N);
    } else if (e.status == EvaluationStatus::failed) {
      failures.push_back(&row);
    }
  }
  const Range yr = y.padded(0.1);
  const double marker_y = yr.lo + 0.04 * (yr.hi - yr.lo);
  for (const auto* row : failures) {
    failed += dat(*row->evaluation.point.angle_deg) + " " + dat(marker_y) + "\n";
    failed_labels += dat(*row->evaluation.point.angle_deg) + " " + dat(marker_y) + " \"" +
                     labels.at(row->id) + "\"\n";
  }
  const auto& o = answer.optimum;
  const double m_opt = d == Direction::downstream ? o.down.uplift_N : o.up.uplift_N;

  PlotBuilder plot("plot-uplift-" + to_string(d) + "-" + speed_id(part.speed_kmh));
  plot.set(kCommonSetup);
  plot.set("set title " + title("Uplift " + to_string(d) + ", " + speed_text(part.speed_kmh)));
  plot.set("set xlabel 'baffle angle (deg)'");
  plot.set("set ylabel 'aerodynamic uplift U (N)'");
  plot.set("set xrange [" + dat(amin) + ":" + dat(amax) + "]");
  plot.set("set yrange [" + dat(yr.lo) + ":" + dat(yr.hi) + "]");
  plot.set("set arrow from " + dat(o.angle_deg) + ", graph 0 to " + dat(o.angle_deg) +
           ", graph 1 nohead dt 2 lc rgb '#ff7f0e'");
  plot.add(
      {"window.dat",
       dat(amin) + " " + dat(wlo) + " " + dat(whi) + "\n" + dat(amax) + " " + dat(wlo) + " " +
           dat(whi) + "\n",
       "using 1:2:3 with filledcurves fc rgb '#2ca02c' fs transparent solid 0.12 noborder "
       "title " +
           title("window - static uplift (" + fixed(wlo, 0) + " to " + fixed(whi, 0) + " N)")});
  plot.add({"curve.dat", curve,
            "using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.25 noborder "
            "title '95% band'"});
  plot.add({"curve.dat", "", "using 1:2 with lines lw 2 lc rgb '#1f77b4' title 'surrogate mean'"});
  plot.add({"ok.dat", ok, "using 1:2 with points pt 7 ps 1.1 lc rgb 'black' title 'evaluated'"});
  plot.add({"failed.dat", failed,
            "using 1:2 with points pt 2 ps 1.8 lw 2 lc rgb '#d62728' title 'failed (F#: table)'"});
  plot.add({"failed_labels.dat", failed_labels,
            "using 1:2:3 with labels offset 0,1.2 tc rgb '#d62728' notitle"});
  plot.add({"optimum.dat", dat(o.angle_deg) + " " + dat(m_opt) + "\n",
            "using 1:2 with points pt 9 ps 2 lc rgb '#ff7f0e' title " +
                title("estimate " + fixed(o.angle_deg, 3) + " deg")});
  if (part.verification && part.verification->verified())
    plot.add({"verification.dat",
              dat(*part.verification->angle_deg) + " " +
                  dat(part.verification->uplifts_N[index(d)]) + "\n",
              "using 1:2 with points pt 6 ps 2.6 lw 2 lc rgb '#9467bd' title " +
                  title("verification point " + fixed(*part.verification->angle_deg, 3) + " deg")});

  std::string caption = "Aerodynamic uplift " + to_string(d) + " at " + speed_text(part.speed_kmh) +
                        ": evaluated points, the surrogate's mean and 95% band, the contact "
                        "window as the uplift it allows (window minus the static uplift of " +
                        fixed(answer.problem.static_uplift_N, 1) +
                        " N), the estimated optimum "
                        "(dashed line) and the evaluated verification point.";
  if (!failures.empty()) {
    caption += " Failed evaluations (red crosses at the bottom, no uplift):<ul class=\"failures\">";
    for (const auto* row : failures)
      caption += "<li><b>" + labels.at(row->id) + "</b> at " +
                 fixed(*row->evaluation.point.angle_deg, 3) +
                 " deg: " + html_escaped(row->evaluation.message) + "</li>";
    caption += "</ul>";
  }
  return figure(plot, gnuplot, caption);
}

std::string mismatch_plot(const ReportContent& content, const SpeedPart& part, Gnuplot& gnuplot) {
  const SpeedAnswer& answer = *part.answer;
  const auto& o = answer.optimum;
  Range y;
  std::string curve, evaluated;
  for (const auto& p : part.mismatch) {
    curve += dat(p.angle_deg) + " " + dat(p.mean_N) + " " + dat(p.mean_N - kZ95 * p.sd_N) + " " +
             dat(p.mean_N + kZ95 * p.sd_N) + "\n";
    y.add(p.mean_N - kZ95 * p.sd_N);
    y.add(p.mean_N + kZ95 * p.sd_N);
  }
  std::vector<Evaluation> at_v;
  for (const auto& row : content.evaluations)
    if (row.evaluation.ok() && at_speed(row.evaluation, part.speed_kmh))
      at_v.push_back(row.evaluation);
  for (const auto& [angle, u] : doe::evaluated_pairs(at_v)) {
    evaluated += dat(angle) + " " + dat(u[0] - u[1]) + "\n";
    y.add(u[0] - u[1]);
  }
  y.add(0.0);
  const Range yr = y.padded(0.08);
  const bool finite_sd = std::isfinite(o.root_sd_deg);

  PlotBuilder plot("plot-mismatch-" + speed_id(part.speed_kmh));
  plot.set(kCommonSetup);
  plot.set("set title " + title("Mismatch D = U_down - U_up, " + speed_text(part.speed_kmh)));
  plot.set("set xlabel 'baffle angle (deg)'");
  plot.set("set ylabel 'U_{down} - U_{up} (N)'");
  plot.set("set xrange [" + dat(answer.problem.angle_min_deg) + ":" +
           dat(answer.problem.angle_max_deg) + "]");
  plot.set("set yrange [" + dat(yr.lo) + ":" + dat(yr.hi) + "]");
  plot.set("set arrow from graph 0, first 0 to graph 1, first 0 nohead lc rgb '#888888'");
  plot.add({"curve.dat", curve,
            "using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.25 noborder "
            "title '95% band'"});
  plot.add({"curve.dat", "", "using 1:2 with lines lw 2 lc rgb '#1f77b4' title 'mean of D'"});
  plot.add({"pairs.dat", evaluated,
            "using 1:2 with points pt 7 ps 1.1 lc rgb 'black' title 'evaluated pairs'"});
  const std::string root_title =
      "root " + fixed(o.angle_deg, 3) + " deg" +
      (finite_sd ? " +/- 1.96 sd (sd " + fixed(o.root_sd_deg, 3) + " deg)" : " (sd infinite)");
  plot.add(
      {"root.dat", dat(o.angle_deg) + " 0 " + dat(finite_sd ? kZ95 * o.root_sd_deg : 0.0) + "\n",
       "using 1:2:3 with xerrorbars pt 9 ps 2 lw 2 lc rgb '#ff7f0e' title " + title(root_title)});
  const std::string caption =
      "The mismatch of the two surrogates, D = U<sub>down</sub> - U<sub>up</sub>, with its 95% "
      "band (sd = sqrt(sd<sub>down</sub><sup>2</sup> + sd<sub>up</sub><sup>2</sup>)), the "
      "mismatch of the angles evaluated in both directions, and the root x* = " +
      fixed(o.angle_deg, 4) + " deg with its uncertainty, sd " +
      (finite_sd ? fixed(o.root_sd_deg, 4) + " deg" : std::string("infinite")) +
      " (delta method: sd(D) / |D'(x*)|; the bar spans +/- 1.96 sd).";
  return figure(plot, gnuplot, caption);
}

std::string convergence_plot(const ReportContent& content, Gnuplot& gnuplot) {
  PlotBuilder plot("plot-convergence");
  plot.set(kCommonSetup);
  plot.set("set title 'Convergence of the estimate'");
  plot.set("set xlabel 'evaluations spent (failed ones included)'");
  plot.set("set ylabel 'estimated angle x* (deg), bars +/- 1.96 sd'");
  plot.set("set y2label 'sd of x* (deg)'");
  plot.set("set logscale y2");
  plot.set("set y2tics");
  plot.set("set xtics 2");
  Range x;
  double sd_lo = std::numeric_limits<double>::infinity(), sd_hi = 0.0;
  for (const auto& s : content.convergence) {
    x.add(s.evaluations);
    if (std::isfinite(s.root_sd_deg) && s.root_sd_deg > 0.0)
      sd_lo = std::min(sd_lo, s.root_sd_deg), sd_hi = std::max(sd_hi, s.root_sd_deg);
  }
  const double tol = content.speeds.empty() ? 0.05 : content.speeds.front().tolerance_deg;
  // The root sd a verification accepts without noise (a noise floor may raise it).
  const double accepted_sd = doe::accepted_root_sd_deg(tol, 0.0);
  if (std::isfinite(sd_lo)) {
    sd_lo = std::min(sd_lo, accepted_sd);
    sd_hi = std::max(sd_hi, accepted_sd);
    plot.set("set y2range [" + dat(sd_lo / 2.0) + ":" + dat(sd_hi * 2.0) + "]");
  }
  const Range xr = x.padded(0.05);
  plot.set("set xrange [" + dat(xr.lo) + ":" + dat(xr.hi) + "]");
  const char* colors[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b"};
  int k = 0;
  for (const auto& part : content.speeds) {
    std::string estimate, sd;
    for (const auto& s : content.convergence) {
      if (!same_speed(s.speed_kmh, part.speed_kmh)) continue;
      const double bar = std::isfinite(s.root_sd_deg) ? kZ95 * s.root_sd_deg : 0.0;
      estimate += std::to_string(s.evaluations) + " " + dat(s.angle_deg) + " " +
                  dat(std::max(s.angle_deg - bar, content.problem.angle_min_deg)) + " " +
                  dat(std::min(s.angle_deg + bar, content.problem.angle_max_deg)) + "\n";
      if (std::isfinite(s.root_sd_deg) && s.root_sd_deg > 0.0)
        sd += std::to_string(s.evaluations) + " " + dat(s.root_sd_deg) + "\n";
    }
    const std::string color = colors[k++ % 6];
    const std::string v = speed_id(part.speed_kmh);
    plot.add({"estimate_" + v + ".dat", estimate,
              "using 1:2:3:4 with yerrorlines pt 7 ps 1 lw 2 lc rgb '" + color + "' title " +
                  title("x*, " + speed_text(part.speed_kmh))});
    plot.add({"sd_" + v + ".dat", sd,
              "using 1:2 axes x1y2 with linespoints dt 2 pt 4 lc rgb '" + color + "' title " +
                  title("sd of x*, " + speed_text(part.speed_kmh) + " (right axis)")});
  }
  if (std::isfinite(sd_lo))
    plot.add(
        {"accepted_sd.dat",
         dat(xr.lo) + " " + dat(accepted_sd) + "\n" + dat(xr.hi) + " " + dat(accepted_sd) + "\n",
         "using 1:2 axes x1y2 with lines dt 3 lc rgb '#555555' title " +
             title("accepted sd, tolerance / 2 = " + format_compact(accepted_sd) +
                   " deg (right axis; more with a noise floor)")});
  return figure(plot, gnuplot, html_escaped(content.convergence_note));
}

std::string loo_plot(const SpeedPart& part, Gnuplot& gnuplot) {
  PlotBuilder plot("plot-loo-" + speed_id(part.speed_kmh));
  plot.set(kCommonSetup);
  plot.set("set title " + title("Leave-one-out, " + speed_text(part.speed_kmh)));
  plot.set("set xlabel 'evaluated uplift (N)'");
  plot.set("set ylabel 'predicted without the point (N), bars 95%'");
  Range r;
  std::string caption =
      "Each evaluated uplift against the prediction of the per-speed fit to the other samples "
      "(hyperparameters estimated again). Q2 and LOO RMSE: the fit's closed-form values (its "
      "hyperparameters); RMSE of the refits as plotted in brackets.<ul>";
  const char* colors[] = {"#1f77b4", "#d62728"};
  const int types[] = {7, 5};
  for (Direction d : kDirections) {
    const auto& direction = part.directions[index(d)];
    std::string points;
    double sum2 = 0.0;
    for (const auto& p : direction.loo) {
      points += dat(p.evaluated_N) + " " + dat(p.predicted_N) + " " + dat(kZ95 * p.sd_N) + "\n";
      r.add(p.evaluated_N);
      r.add(p.predicted_N - kZ95 * p.sd_N);
      r.add(p.predicted_N + kZ95 * p.sd_N);
      sum2 += (p.predicted_N - p.evaluated_N) * (p.predicted_N - p.evaluated_N);
    }
    if (direction.loo.empty()) {
      caption += "<li>" + to_string(d) + ": " + html_escaped(direction.loo_error) + "</li>";
      continue;
    }
    const double refit_rmse = std::sqrt(sum2 / direction.loo.size());
    const auto& fit = *direction.loo_fit;
    const std::string stats = "Q2 " + fixed(fit.q2, 4) + ", RMSE " + fixed(fit.loo_rmse, 3) +
                              " N (refits " + fixed(refit_rmse, 3) + " N)";
    plot.add({"loo_" + to_string(d) + ".dat", points,
              "using 1:2:3 with yerrorbars pt " + std::to_string(types[index(d)]) +
                  " ps 1.3 lc rgb '" + colors[index(d)] + "' title " +
                  title(to_string(d) + ": " + stats)});
    caption += "<li>" + to_string(d) + ": " + stats + ", " + std::to_string(direction.loo.size()) +
               " samples</li>";
  }
  caption += "</ul>";
  const Range rr = r.padded(0.06);
  plot.set("set xrange [" + dat(rr.lo) + ":" + dat(rr.hi) + "]");
  plot.set("set yrange [" + dat(rr.lo) + ":" + dat(rr.hi) + "]");
  plot.set("set size ratio -1");
  plot.add({"identity.dat",
            dat(rr.lo) + " " + dat(rr.lo) + "\n" + dat(rr.hi) + " " + dat(rr.hi) + "\n",
            "using 1:2 with lines dt 2 lc rgb '#777777' title 'predicted = evaluated'"});
  return figure(plot, gnuplot, caption);
}

std::string speed_plots(const ReportContent& content, Gnuplot& gnuplot) {
  std::string html;
  std::string estimate, band, campaign, infeasible, window, contacts;
  const double amin = content.problem.angle_min_deg, amax = content.problem.angle_max_deg;
  Range x, y;
  for (const auto& s : content.sweep) {
    const auto& o = s.optimum;
    x.add(s.speed_kmh);
    const double bar = std::isfinite(o.root_sd_deg) ? kZ95 * o.root_sd_deg : 0.0;
    if (o.feasible) {  // the band clipped to the angle bounds: a flat D gives a huge sd
      estimate += dat(s.speed_kmh) + " " + dat(o.angle_deg) + " " +
                  dat(std::max(o.angle_deg - bar, amin)) + " " +
                  dat(std::min(o.angle_deg + bar, amax)) + "\n";
      y.add(std::max(o.angle_deg - bar, amin));
      y.add(std::min(o.angle_deg + bar, amax));
      if (s.campaign_speed) campaign += dat(s.speed_kmh) + " " + dat(o.angle_deg) + "\n";
    } else {
      infeasible += dat(s.speed_kmh) + " " + dat(o.angle_deg) + "\n";
      y.add(o.angle_deg);
    }
    if (s.band) {
      band += dat(s.speed_kmh) + " " + dat(s.band->min_deg) + " " + dat(s.band->max_deg) + "\n";
      y.add(s.band->min_deg);
      y.add(s.band->max_deg);
    }
    window += dat(s.speed_kmh) + " " + dat(o.window.min_N) + " " + dat(o.window.max_N) + " " +
              dat(s.static_uplift_N) + "\n";
    contacts += dat(s.speed_kmh) + " " + dat(o.down.contact_N) + " " + dat(o.up.contact_N) + "\n";
  }
  const Range xr = x.padded(0.02);
  {
    PlotBuilder plot("plot-speed-angle");
    plot.set(kCommonSetup);
    plot.set("set title 'Equal-uplift angle over speed'");
    plot.set("set xlabel 'train speed (km/h)'");
    plot.set("set ylabel 'baffle angle (deg)'");
    plot.set("set xrange [" + dat(xr.lo) + ":" + dat(xr.hi) + "]");
    const Range yr = y.padded(0.08);
    plot.set("set yrange [" + dat(yr.lo) + ":" + dat(yr.hi) + "]");
    plot.add({"band.dat", band,
              "using 1:2:3 with filledcurves fc rgb '#2ca02c' fs transparent solid 0.18 noborder "
              "title 'feasible angles (both contacts inside the window)'"});
    plot.add({"estimate.dat", estimate,
              "using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.3 noborder "
              "title 'x* +/- 1.96 sd (within the angle bounds)'"});
    plot.add({"estimate.dat", "", "using 1:2 with lines lw 2 lc rgb '#1f77b4' title 'x*'"});
    plot.add({"campaign.dat", campaign,
              "using 1:2 with points pt 7 ps 1.3 lc rgb 'black' title 'campaign speeds'"});
    plot.add({"infeasible.dat", infeasible,
              "using 1:2 with points pt 2 ps 1.5 lc rgb '#d62728' title "
              "'no feasible angle: least violation'"});
    html += figure(plot, gnuplot,
                   "The equal-uplift angle x* at " + std::to_string(content.sweep.size()) +
                       " speeds (the answer `pantopt sweep` gives), its 95% band, and the band of "
                       "angles that keep both directions' contact forces inside the window.");
  }
  {
    PlotBuilder plot("plot-speed-window");
    plot.set(kCommonSetup);
    plot.set("set title 'Contact window and contact forces over speed'");
    plot.set("set xlabel 'train speed (km/h)'");
    plot.set("set ylabel 'force (N)'");
    plot.set("set xrange [" + dat(xr.lo) + ":" + dat(xr.hi) + "]");
    plot.add({"window.dat", window,
              "using 1:2:3 with filledcurves fc rgb '#2ca02c' fs transparent solid 0.15 noborder "
              "title 'contact window'"});
    plot.add({"window.dat", "",
              "using 1:4 with lines dt 2 lw 2 lc rgb '#555555' title "
              "'static uplift'"});
    plot.add({"contacts.dat", contacts,
              "using 1:2 with linespoints pt 7 ps 0.8 lc rgb '#1f77b4' title "
              "'contact at x*, downstream'"});
    plot.add({"contacts.dat", "",
              "using 1:3 with linespoints pt 5 ps 0.8 lc rgb '#d62728' title "
              "'contact at x*, upstream'"});
    html += figure(plot, gnuplot,
                   "The window in force at each speed, the static uplift, and the contact force "
                   "(static + aerodynamic uplift) of each direction at the equal-uplift angle.");
  }
  return html;
}

std::string row(const std::vector<std::string>& cells, const std::string& cls = "") {
  std::string html = cls.empty() ? "<tr>" : "<tr class=\"" + cls + "\">";
  for (const auto& c : cells) html += "<td>" + c + "</td>";
  return html + "</tr>\n";
}

std::string num_cell(const std::string& text) { return "<td class=\"num\">" + text + "</td>"; }

std::string settings_table(const ReportContent& content) {
  const auto& p = content.study.problem;
  const auto& r = content.problem;
  std::string speeds;
  for (double v : p.speeds_kmh) speeds += (speeds.empty() ? "" : ", ") + format_compact(v);
  std::string html = "<table id=\"table-settings\">\n<tr><th>setting</th><th>value</th></tr>\n";
  html += row({"campaign", html_escaped(content.campaign.name)});
  html += row({"problem source", html_escaped(content.study.source)});
  html += row({"created", html_escaped(content.campaign.created_at)});
  html += row(
      {"angle bounds", fixed(r.angle_min_deg, 2) + " to " + fixed(r.angle_max_deg, 2) + " deg"});
  html += row({"speeds", html_escaped(speeds) + " km/h"});
  html += row({"static uplift", html_escaped(r.static_uplift.describe())});
  html += row({"contact window", html_escaped(r.window.describe())});
  html += row({"air density", fixed(r.air_density_kg_m3, 4) + " kg/m<sup>3</sup>"});
  const auto& s = r.surrogate;
  html += row({"surrogate", html_escaped(surrogate::to_string(s.kind) + ", kernel " +
                                         surrogate::kernel_setting(s) + ", trend " +
                                         surrogate::to_string(s.trend) + ", nugget " +
                                         surrogate::nugget_setting(s))});
  if (content.spec) {
    const auto& spec = *content.spec;
    html += row({"evaluator", html_escaped(doe::to_string(spec.evaluator.kind))});
    html += row({"executor",
                 std::string(spec.executor.kind == doe::ExecutorKind::local ? "local" : "slurm") +
                     ", max_parallel " + std::to_string(spec.executor.max_parallel)});
    std::string design = doe::to_string(spec.design.kind);
    if (spec.design.kind == doe::DesignKind::explicit_angles) {
      std::string angles;
      for (double a : spec.design.angles_deg)
        angles += (angles.empty() ? "" : ", ") + format_compact(a);
      design += ": " + angles + " deg";
    } else {
      design += ", " + std::to_string(spec.design.points) + " points";
    }
    html += row({"design", html_escaped(design)});
    html +=
        row({"refinement",
             html_escaped(doe::to_string(spec.refine.criterion) + ", tolerance " +
                          format_compact(spec.refine.tolerance_deg) + " deg, batch " +
                          std::to_string(spec.refine.batch) + ", max_evaluations " +
                          std::to_string(spec.refine.max_evaluations) + ", max_failure_fraction " +
                          format_compact(spec.refine.max_failure_fraction))});
  }
  html += "</table>\n";
  if (!content.campaign.spec_text.empty())
    html += "<details><summary>The stored campaign text</summary><pre>" +
            html_escaped(content.campaign.spec_text) + "</pre></details>\n";
  return html;
}

std::string duration_text(const std::string& start, const std::string& end) {
  // "YYYY-MM-DDTHH:MM:SS.mmmZ": the difference within a day is enough for a table.
  const auto seconds = [](const std::string& t) -> double {
    if (t.size() < 19) return std::nan("");
    try {
      return std::stod(t.substr(11, 2)) * 3600.0 + std::stod(t.substr(14, 2)) * 60.0 +
             std::stod(t.substr(17, t.size() > 23 ? 6 : 2));
    } catch (...) {
      return std::nan("");
    }
  };
  double d = seconds(end) - seconds(start);
  if (std::isnan(d)) return "";
  if (d < 0) d += 86400.0;
  return fixed(d, 3);
}

std::string evaluations_table(const ReportContent& content,
                              const std::map<std::int64_t, std::string>& labels) {
  std::string html =
      "<div class=\"scroll\"><table id=\"table-evaluations\">\n<tr><th>#</th><th>label</th>"
      "<th>angle (deg)</th><th>direction</th><th>speed (km/h)</th><th>status</th>"
      "<th>uplift (N)</th><th>reason / message</th><th>started (UTC)</th><th>finished (UTC)</th>"
      "<th>duration (s)</th><th>attempt</th><th>run directory</th></tr>\n";
  int n = 0;
  for (const auto& stored : content.evaluations) {
    const Evaluation& e = stored.evaluation;
    const std::string status = to_string(e.status);
    const auto label = labels.find(stored.id);
    html += "<tr class=\"" + status + "\">";
    html += num_cell(std::to_string(++n));
    html += "<td>" + (label == labels.end() ? "" : label->second) + "</td>";
    html += num_cell(e.point.angle_deg ? fixed(*e.point.angle_deg, 4) : "no baffle");
    html += "<td>" + to_string(e.point.direction) + "</td>";
    html += num_cell(format_compact(e.point.speed_kmh));
    html += "<td>" + status + "</td>";
    html += num_cell(e.uplift_N ? fixed(*e.uplift_N, 3) : "");
    html += "<td>" + html_escaped(e.message) + "</td>";
    html +=
        "<td>" + html_escaped(e.started_at) + "</td><td>" + html_escaped(e.finished_at) + "</td>";
    html += num_cell(duration_text(e.started_at, e.finished_at));
    html += num_cell(std::to_string(e.attempt));
    html += "<td class=\"path\">" + html_escaped(e.run_dir) + "</td></tr>\n";
  }
  return html + "</table></div>\n";
}

std::string fit_cells(const surrogate::FitSummary& fit) {
  std::string hyper;
  for (const auto& [name, value] : fit.hyperparameters)
    hyper += (hyper.empty() ? "" : "<br>") + html_escaped(name) + " = " +
             html_escaped(format_compact(value));
  return "<td>" + html_escaped(fit.model) + "</td>" + num_cell(std::to_string(fit.samples)) +
         "<td>" + hyper + "</td>" + num_cell(fixed(fit.log_likelihood, 3)) +
         num_cell(fixed(fit.loo_rmse, 4)) + num_cell(fixed(fit.q2, 5)) + "<td>" +
         (fit.converged ? "yes" : "<span class=\"bad\">no</span>") + "</td><td>" +
         html_escaped(joined(fit.warnings, "; ")) + "</td>";
}

std::string fits_table(const ReportContent& content) {
  std::string html =
      "<table id=\"table-fits\">\n<tr><th>speed (km/h)</th><th>direction</th><th>fit</th>"
      "<th>model</th><th>samples</th><th>hyperparameters</th><th>log-likelihood</th>"
      "<th>LOO RMSE (N)</th><th>Q2</th><th>converged</th><th>warnings</th></tr>\n";
  for (const auto& part : content.speeds)
    for (Direction d : kDirections) {
      const auto& direction = part.directions[index(d)];
      if (direction.fit)
        html += "<tr><td>" + format_compact(part.speed_kmh) + "</td><td>" + to_string(d) +
                "</td><td>the answer's</td>" + fit_cells(*direction.fit) + "</tr>\n";
      const bool same = direction.fit && direction.loo_fit &&
                        direction.fit->model == direction.loo_fit->model &&
                        direction.fit->hyperparameters == direction.loo_fit->hyperparameters;
      if (direction.loo_fit && !same)
        html += "<tr><td>" + format_compact(part.speed_kmh) + "</td><td>" + to_string(d) +
                "</td><td>per-speed (leave-one-out)</td>" + fit_cells(*direction.loo_fit) +
                "</tr>\n";
    }
  return html + "</table>\n";
}

std::string solver_table(const ReportContent& content) {
  std::string html =
      "<table id=\"table-solver\">\n<tr><th>speed (km/h)</th><th>angle x* (deg)</th>"
      "<th>sd (deg)</th><th>feasible</th><th>status</th><th>mismatch (N)</th>"
      "<th>contact down / up (N)</th><th>window (N)</th><th>band (deg)</th>"
      "<th>active limits</th><th>broken limits</th><th>verification</th></tr>\n";
  for (const auto& part : content.speeds) {
    if (!part.answer) {
      html += "<tr><td>" + format_compact(part.speed_kmh) +
              "</td><td colspan=\"11\" class=\"bad\">no answer: " + html_escaped(part.error) +
              "</td></tr>\n";
      continue;
    }
    const auto& o = part.answer->optimum;
    std::string verification = part.verification ? verdict_text(part.verification->verdict) : "";
    if (part.verification && part.verification->verified())
      verification += " at " + fixed(*part.verification->angle_deg, 4) + " deg (error " +
                      fixed(part.verification->error_deg, 4) + " deg, tolerance " +
                      format_compact(part.tolerance_deg) + " deg)";
    html +=
        "<tr><td>" + format_compact(part.speed_kmh) + "</td>" + num_cell(fixed(o.angle_deg, 4)) +
        num_cell(fixed(o.root_sd_deg, 4)) + "<td>" +
        (o.feasible ? "yes" : "<span class=\"bad\">no</span>") + "</td><td>" +
        html_escaped(o.status) + " (" + html_escaped(optimize::to_string(o.solve_status)) +
        ")</td>" + num_cell(fixed(o.mismatch_N, 4) + " &plusmn; " + fixed(o.mismatch_sd_N, 4)) +
        num_cell(fixed(o.down.contact_N, 2) + " / " + fixed(o.up.contact_N, 2)) +
        num_cell(fixed(o.window.min_N, 1) + " - " + fixed(o.window.max_N, 1)) +
        num_cell(part.band ? fixed(part.band->min_deg, 3) + " to " + fixed(part.band->max_deg, 3) +
                                 (part.band_contiguous ? "" : " (gaps)")
                           : "none") +
        "<td>" + html_escaped(joined(o.active_constraints, "; ")) + "</td><td>" +
        html_escaped(joined(broken_limit_messages(o.broken_limits), "; ")) + "</td><td>" +
        html_escaped(verification) + "</td></tr>\n";
  }
  return html + "</table>\n";
}

std::string summary(const ReportContent& content) {
  int ok = 0, failed = 0, pending = 0;
  for (const auto& row : content.evaluations) {
    ok += row.evaluation.status == EvaluationStatus::ok;
    failed += row.evaluation.status == EvaluationStatus::failed;
    pending += row.evaluation.status == EvaluationStatus::pending;
  }
  std::string html = "<div class=\"summary\" id=\"summary\">\n<p>" +
                     std::to_string(content.evaluations.size()) +
                     " evaluations: " + std::to_string(ok) + " ok, " +
                     (failed ? "<span class=\"bad\">" + std::to_string(failed) + " failed</span>"
                             : std::string("0 failed")) +
                     ", " + std::to_string(pending) + " pending.</p>\n";
  for (const auto& part : content.speeds) {
    html += "<p><b>" + speed_text(part.speed_kmh) + ":</b> ";
    if (!part.answer) {
      html += "<span class=\"bad\">no answer</span>: " + html_escaped(part.error) + "</p>\n";
      continue;
    }
    const auto& o = part.answer->optimum;
    html += (o.feasible ? "" : "<span class=\"bad\">infeasible</span>, least-violating ") +
            std::string("angle x* = ") + fixed(o.angle_deg, 3) + " deg (sd " +
            fixed(o.root_sd_deg, 3) + " deg), uplift " + fixed(o.down.uplift_N, 2) + " / " +
            fixed(o.up.uplift_N, 2) + " N, contact " + fixed(o.down.contact_N, 2) + " / " +
            fixed(o.up.contact_N, 2) + " N (down / up), window " + fixed(o.window.min_N, 0) + "-" +
            fixed(o.window.max_N, 0) + " N; ";
    if (part.verification && part.verification->verified())
      html += "<span class=\"good\">verified</span> at the evaluated angle " +
              fixed(*part.verification->angle_deg, 3) + " deg";
    else if (part.verification)
      html += "<span class=\"bad\">" + html_escaped(verdict_text(part.verification->verdict)) +
              "</span>";
    html += ".</p>\n";
  }
  for (const auto& w : content.warnings) html += "<p class=\"note\">" + html_escaped(w) + "</p>\n";
  return html + "</div>\n";
}

}  // namespace

std::string html_escaped(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string render_report_html(const ReportContent& content, Gnuplot& gnuplot) {
  const auto labels = failure_labels(content);
  const std::string name = html_escaped(content.campaign.name);
  std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
      "<title>pantopt report: " +
      name + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n";
  html += "<h1>Campaign " + name + "</h1>\n<p class=\"meta\">Store " +
          html_escaped(content.store_path) + " &middot; written " +
          html_escaped(content.generated_at) + " by pantopt " + html_escaped(kVersion) +
          " &middot; plots by gnuplot (" + html_escaped(gnuplot.program()) + ")</p>\n";
  html += summary(content);

  for (const auto& part : content.speeds) {
    html += "<h2 id=\"speed-" + speed_id(part.speed_kmh) + "\">Uplift and mismatch at " +
            speed_text(part.speed_kmh) + "</h2>\n";
    if (!part.answer) {
      html +=
          "<p class=\"bad\">No surrogates at this speed: " + html_escaped(part.error) + "</p>\n";
      continue;
    }
    for (Direction d : kDirections) html += uplift_plot(content, part, d, labels, gnuplot);
    html += mismatch_plot(content, part, gnuplot);
  }

  html += "<h2 id=\"convergence\">Convergence</h2>\n";
  if (content.convergence.empty())
    html += "<p class=\"note\">No estimate could be fitted yet.</p>\n";
  else
    html += convergence_plot(content, gnuplot);

  html += "<h2 id=\"loo\">Leave-one-out</h2>\n";
  bool any_loo = false;
  for (const auto& part : content.speeds) {
    const bool has = !part.directions[0].loo.empty() || !part.directions[1].loo.empty();
    if (has) {
      html += loo_plot(part, gnuplot);
      any_loo = true;
    } else {
      html += "<p class=\"note\">" + speed_text(part.speed_kmh) + ": " +
              html_escaped(part.directions[0].loo_error) + "</p>\n";
    }
  }
  (void)any_loo;

  if (!content.sweep.empty() || !content.sweep_error.empty()) {
    html += "<h2 id=\"speeds\">Over speed</h2>\n";
    if (!content.sweep.empty())
      html += speed_plots(content, gnuplot);
    else
      html += "<p class=\"bad\">" + html_escaped(content.sweep_error) + "</p>\n";
  }

  html += "<h2 id=\"settings\">Campaign settings</h2>\n" + settings_table(content);
  html += "<h2 id=\"evaluations\">Evaluations</h2>\n" + evaluations_table(content, labels);
  html += "<h2 id=\"fits\">Fits</h2>\n" + fits_table(content);
  html += "<h2 id=\"solver\">Solver</h2>\n" + solver_table(content);
  html += "</body>\n</html>\n";
  return html;
}

}  // namespace pantopt::app
