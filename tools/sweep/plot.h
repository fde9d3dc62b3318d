// Figures drawn by gnuplot (Debian's gnuplot-nox, pngcairo terminal): x/y series with error bars,
// histograms, vertical marks, titles and axis labels with units. Each figure is a script NAME.gp
// and its data NAME.dat written beside the NAME.png that gnuplot renders from them, so a
// researcher can restyle a plot and run `gnuplot NAME.gp` again. Used by `tactus sweep report`
// (docs/sweeps.md, "Report") and `tactus plot` (docs/traces.md, "Plots").
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace tactus::plot {

struct Axis {
  std::string label, unit;         // drawn as "label (unit)"; no parentheses when unit is ""
  std::optional<double> min, max;  // the range's ends; unset = from the data
  double pad = 0;  // this fraction of the plot added at each end taken from the data (unset)
  // Named tics (categories): (position, text); empty = numbered tics.
  std::vector<std::pair<double, std::string>> tics;
  std::string text() const { return unit.empty() ? label : label + " (" + unit + ")"; }
};

struct Series {
  enum class Style { kLines, kPoints, kLinesPoints, kBoxes };
  std::string title;  // legend entry; "" = none
  Style style = Style::kLinesPoints;
  std::vector<double> x, y;       // NaN in y: no point there (a gap in lines)
  std::vector<double> low, high;  // error bars: each point's bounds (same size as y); empty = none
  double box_width = 0;  // kBoxes: bar width in x units; 0 = the smallest step between x values
  double dodge = 0;      // drawn this far right of x (the data file keeps x): series side by side
};

// A vertical line across the plot at x, with its label at the top.
struct Mark {
  double x = 0;
  std::string label;
};

struct Figure {
  std::string title;
  Axis x, y;
  std::vector<Series> series;  // drawn in order; the legend follows it
  std::vector<Mark> marks;
  int width_px = 800, height_px = 500;
  std::string doc = "docs/sweeps.md, \"Report\"";  // the page the script's comment names
};

// Equal-width bins for a histogram of `values` (finite numbers, at least one): for integers
// spanning at most 60, one bin per integer (centred on it); otherwise Sturges' rule,
// ceil(log2 n) + 1 bins over [min, max]; a single value gets one bin of width 1 around it.
struct Bins {
  double first = 0, width = 1;  // bin i covers [first + i*width, first + (i+1)*width)
  int count = 1;
};
Bins bins_for(const std::vector<double>& values);
// The counts of `values` in `bins` (values past the last bin's end count in the last bin) as a
// kBoxes series: x the bins' centres, y the counts.
Series histogram(const std::vector<double>& values, const Bins& bins, std::string title);

// `s` as a single-quoted gnuplot string: '' for each quote, control bytes as spaces (a script
// line cannot hold a newline). gnuplot reads no escapes in single quotes, and the terminal is
// `noenhanced`, so _ ^ @ & { } and backslashes are drawn as written.
std::string gnuplot_quote(std::string_view s);
// The data file: one block per series that has points ("x y [low high] [width]"), blocks
// separated by two blank lines (gnuplot's `index`). Numbers in the shortest form that reads
// back to the same double.
std::string gnuplot_data(const Figure& fig);
// The script that draws NAME.dat into NAME.png (both named relative to its own folder).
std::string gnuplot_script(const Figure& fig, const std::string& name);

// SpecError "gnuplot not found on PATH: WHO; install ..." naming Debian's gnuplot-nox, unless
// it is there.
void require_gnuplot(std::string_view who = "the report draws its plots with it");
// Writes DIR/NAME.gp and DIR/NAME.dat, then runs `gnuplot NAME.gp` in DIR, which writes
// DIR/NAME.png. SpecError if gnuplot is missing (require_gnuplot(who)); RunError with gnuplot's
// messages if it fails; std::invalid_argument if no series has a point.
void render(const Figure& fig, const std::string& dir, const std::string& name,
            std::string_view who = "the report draws its plots with it");

}  // namespace tactus::plot
