// Gnuplot: the plots of `pantopt report`, drawn by gnuplot's SVG terminal (Debian's gnuplot-nox)
// and returned as SVG text to inline into an HTML page.
//
// A Gnuplot finds the `gnuplot` program on PATH (or $PANTOPT_GNUPLOT) when constructed and owns a
// temporary folder for the data files and scripts, removed when it is destroyed. svg() writes the
// plot's data files and script there, runs gnuplot on the script without a shell (stdin from
// /dev/null, stderr kept for the message), and returns the SVG from its `<svg` on, every id in it
// prefixed with the plot's id so that several SVGs can share one page (gnuplot names its point
// symbols gpPt0, gpPt1, ... in every file). The terminal line is
// `set terminal svg size W,H dynamic enhanced font "sans,12" background "white"`: the SVG scales
// to the width of its container.
//
// Example:
//   Gnuplot gnuplot;  // throws pantopt::Error naming the package when gnuplot is missing
//   GnuplotPlot plot;
//   plot.id = "curve";
//   plot.data["curve.dat"] = "0 1\n1 2\n";
//   plot.script = "set xlabel 'angle (deg)'\nplot 'curve.dat' using 1:2 with lines title 'U'\n";
//   std::string svg = gnuplot.svg(plot);  // "<svg ... </svg>"
#pragma once

#include <map>
#include <string>

namespace pantopt::app {

struct GnuplotPlot {
  std::string id;                           // letters, digits and '-': prefixes the SVG's ids
  std::map<std::string, std::string> data;  // file name (no '/') -> contents
  std::string script;                       // gnuplot commands after the terminal and output
  int width_px = 800;
  int height_px = 450;
};

class Gnuplot {
 public:
  Gnuplot();
  ~Gnuplot();
  Gnuplot(const Gnuplot&) = delete;
  Gnuplot& operator=(const Gnuplot&) = delete;

  // Throws pantopt::Error with gnuplot's own message when the script fails.
  std::string svg(const GnuplotPlot& plot);
  const std::string& program() const { return program_; }

 private:
  std::string program_;
  std::string dir_;
};

// Text as a gnuplot string literal in single quotes ('' for each ').
std::string gnuplot_quoted(const std::string& text);

}  // namespace pantopt::app
