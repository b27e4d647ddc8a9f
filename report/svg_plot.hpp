// SVG plot primitives for the HTML report: XML escaping, linear scales, "nice" ticks, polyline
// coordinates and a small line plot with axes, labels and a legend. Output is plain SVG text
// (no scripts, no external resources) so the report reads offline in any browser.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace girdle::report {

/// Escapes &, <, >, " and ' for XML text and attribute values (muscle and channel names come
/// from user files).
std::string escapeXml(std::string_view text);

/// Number as short text for coordinates and tick labels: up to `digits` significant digits,
/// no exponent for ordinary magnitudes; "0" for -0 and tiny values; never "nan"/"inf"
/// (non-finite input gives "0": callers skip non-finite points before they get here).
std::string plotNumber(double value, int digits = 4);

/// Maps the data interval [d0, d1] linearly onto the pixel interval [r0, r1]; a degenerate
/// interval (d0 == d1) maps everything to the middle of the pixel range.
struct LinearScale {
  double d0 = 0.0, d1 = 1.0, r0 = 0.0, r1 = 1.0;
  double operator()(double value) const;
};

/// About `target` round tick values (steps 1, 2, 5 × 10^k) covering [lo, hi], inclusive of
/// ticks that fall on the ends. lo == hi gives the single value. Non-finite input: empty.
std::vector<double> niceTicks(double lo, double hi, int target = 5);

/// [lo, hi] widened outwards to the nearest tick step, so axes end on a labelled value; a
/// degenerate interval is widened to ±1 (or ±10 % of |lo|).
std::pair<double, double> niceDomain(double lo, double hi, int target = 5);

/// "x,y x,y ..." pixel coordinates of each run of consecutive finite points (a NaN or
/// infinite value breaks the line instead of writing NaN into the SVG).
std::vector<std::string> polylinePoints(const std::vector<double>& x, const std::vector<double>& y,
                                        const LinearScale& sx, const LinearScale& sy);

/// One line of a plot.
struct Series {
  std::string name;
  std::vector<double> x, y;
  std::string colour;  ///< CSS colour; empty: the palette's colour for its index
  bool dashed = false;
};

/// The i-th colour of a colour-blind-safe palette (Okabe & Ito), cycling.
std::string paletteColour(int index);

struct PlotOptions {
  std::string title;
  std::string x_label;            ///< with unit, e.g. "time (s)"
  std::string y_label;            ///< with unit, e.g. "force (N)"
  int width = 320, height = 210;  // four to a row in a 1400-px window
  bool fixed_y = false;           ///< use y_min..y_max as given instead of the data range
  double y_min = 0.0, y_max = 1.0;
  bool y_from_zero = false;  ///< include 0 in the y range (forces, magnitudes)
  /// Smallest y range shown: a segment that carries 1e-9 N of solver noise should look flat,
  /// not fill its plot like a real force.
  double min_y_span = 0.0;
  bool legend = true;           ///< name the series above the plot area (when more than one)
  bool legend_for_one = false;  ///< ... also a single series: small multiples then keep equal plot areas
};

/// A complete <svg> element: frame, grid, ticks, axis labels, title, legend and the series.
std::string linePlot(const PlotOptions& options, const std::vector<Series>& series);

}  // namespace girdle::report
