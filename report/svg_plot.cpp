#include "report/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "io/text.hpp"

namespace girdle::report {

std::string escapeXml(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string plotNumber(double value, int digits) {
  if (!std::isfinite(value) || std::abs(value) < 1e-12) return "0";
  return formatNumber(value,
                      significantDigits(digits));  // an exponent only for |x| ≥ 10^digits or < 1e-4, which SVG accepts
}

double LinearScale::operator()(double value) const {
  if (d1 == d0) return 0.5 * (r0 + r1);
  return r0 + (value - d0) / (d1 - d0) * (r1 - r0);
}

namespace {

double niceStep(double lo, double hi, int target) {
  const double raw = (hi - lo) / std::max(1, target);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  return (f < 1.5 ? 1.0 : f < 3.0 ? 2.0 : f < 7.0 ? 5.0 : 10.0) * mag;
}

}  // namespace

std::vector<double> niceTicks(double lo, double hi, int target) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return {};
  if (lo > hi) std::swap(lo, hi);
  if (lo == hi) return {lo};
  const double step = niceStep(lo, hi, target);
  std::vector<double> ticks;
  // Integer multiples of the step avoid accumulating rounding (0.30000000000000004).
  const double first = std::ceil(lo / step - 1e-9), last = std::floor(hi / step + 1e-9);
  for (double k = first; k <= last; k += 1.0) {
    const double v = k * step;
    ticks.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
  }
  return ticks;
}

std::pair<double, double> niceDomain(double lo, double hi, int target) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return {0.0, 1.0};
  if (lo > hi) std::swap(lo, hi);
  if (hi - lo <= 1e-12 * std::max(1.0, std::abs(lo))) {
    const double pad = std::abs(lo) > 1e-9 ? 0.1 * std::abs(lo) : 1.0;
    lo -= pad;
    hi += pad;
  }
  const double step = niceStep(lo, hi, target);
  return {std::floor(lo / step + 1e-9) * step, std::ceil(hi / step - 1e-9) * step};
}

std::vector<std::string> polylinePoints(const std::vector<double>& x, const std::vector<double>& y,
                                        const LinearScale& sx, const LinearScale& sy) {
  std::vector<std::string> runs;
  std::string current;
  const std::size_t n = std::min(x.size(), y.size());
  for (std::size_t i = 0; i < n; ++i) {
    const double px = sx(x[i]), py = sy(y[i]);
    if (!std::isfinite(px) || !std::isfinite(py)) {
      if (!current.empty()) runs.push_back(std::move(current));
      current.clear();
      continue;
    }
    if (!current.empty()) current += ' ';
    current += plotNumber(px, 6) + "," + plotNumber(py, 6);
  }
  if (!current.empty()) runs.push_back(std::move(current));
  return runs;
}

std::string paletteColour(int index) {
  static const char* colours[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                  "#E69F00", "#56B4E9", "#000000", "#F0E442"};
  return colours[((index % 8) + 8) % 8];
}

std::string linePlot(const PlotOptions& o, const std::vector<Series>& series) {
  // Data ranges over finite values only.
  double xlo = std::numeric_limits<double>::infinity(), xhi = -xlo, ylo = xlo, yhi = -xlo;
  for (const Series& s : series)
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      xlo = std::min(xlo, s.x[i]);
      xhi = std::max(xhi, s.x[i]);
      ylo = std::min(ylo, s.y[i]);
      yhi = std::max(yhi, s.y[i]);
    }
  if (!std::isfinite(xlo)) xlo = 0.0, xhi = 1.0, ylo = 0.0, yhi = 1.0;
  if (xhi == xlo) xhi = xlo + 1.0;
  if (o.y_from_zero) ylo = std::min(ylo, 0.0), yhi = std::max(yhi, 0.0);
  if (yhi - ylo < o.min_y_span) {
    if (ylo >= 0.0)
      yhi = ylo + o.min_y_span;
    else if (yhi <= 0.0)
      ylo = yhi - o.min_y_span;
    else
      ylo = 0.5 * (ylo + yhi - o.min_y_span), yhi = ylo + o.min_y_span;
  }
  // Same tick target as the labels below, so the axis ends on a labelled tick.
  std::pair<double, double> yd = o.fixed_y ? std::make_pair(o.y_min, o.y_max) : niceDomain(ylo, yhi, 4);

  const bool show_legend = o.legend && (series.size() > 1 || (o.legend_for_one && series.size() == 1));
  // Legend entries flow left to right and wrap; the width of a name is estimated at 6.2 px a
  // character (10-px sans serif), enough that neighbours never overlap.
  const double left = 56, right = 12, bottom = 38, avail = o.width - left - right;
  std::vector<std::pair<double, int>> slots;  // x offset, row
  int rows = 0;
  if (show_legend) {
    double x = 0.0;
    rows = 1;
    for (const Series& s : series) {
      const double w = 22.0 + 6.2 * static_cast<double>(s.name.size());
      if (x > 0.0 && x + w > avail) x = 0.0, ++rows;
      slots.push_back({x, rows - 1});
      x += w;
    }
  }
  const double top = 24 + 13.0 * rows;
  const double pw = avail, ph = o.height - top - bottom;
  const LinearScale sx{xlo, xhi, left, left + pw};
  const LinearScale sy{yd.first, yd.second, top + ph, top};

  std::ostringstream svg;
  svg << "<svg class=\"plot\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" << o.width << "\" height=\"" << o.height
      << "\" viewBox=\"0 0 " << o.width << ' ' << o.height << "\" role=\"img\" aria-label=\"" << escapeXml(o.title)
      << "\">\n";
  svg << "<title>" << escapeXml(o.title) << "</title>\n";
  svg << "<text x=\"" << left << "\" y=\"15\" class=\"ttl\">" << escapeXml(o.title) << "</text>\n";
  for (std::size_t i = 0; i < slots.size(); ++i) {
    const double lx = left + slots[i].first, ly = 30 + 13.0 * slots[i].second;
    const std::string c = series[i].colour.empty() ? paletteColour(static_cast<int>(i)) : series[i].colour;
    svg << "<line x1=\"" << plotNumber(lx) << "\" y1=\"" << ly - 3 << "\" x2=\"" << plotNumber(lx + 14) << "\" y2=\""
        << ly - 3 << "\" stroke=\"" << c << "\" stroke-width=\"2\""
        << (series[i].dashed ? " stroke-dasharray=\"4 2\"" : "") << "/><text x=\"" << plotNumber(lx + 17) << "\" y=\""
        << ly << "\" class=\"leg\">" << escapeXml(series[i].name) << "</text>\n";
  }
  // Grid and tick labels.
  for (double t : niceTicks(yd.first, yd.second, 4)) {
    const std::string py = plotNumber(sy(t), 6);
    svg << "<line x1=\"" << left << "\" y1=\"" << py << "\" x2=\"" << left + pw << "\" y2=\"" << py
        << "\" class=\"grid\"/><text x=\"" << left - 4 << "\" y=\"" << py
        << "\" class=\"tk\" text-anchor=\"end\" dy=\"0.32em\">" << plotNumber(t, 6) << "</text>\n";
  }
  for (double t : niceTicks(xlo, xhi, 5)) {
    const std::string px = plotNumber(sx(t), 6);
    svg << "<line x1=\"" << px << "\" y1=\"" << top << "\" x2=\"" << px << "\" y2=\"" << top + ph
        << "\" class=\"grid\"/><text x=\"" << px << "\" y=\"" << top + ph + 13
        << "\" class=\"tk\" text-anchor=\"middle\">" << plotNumber(t, 6) << "</text>\n";
  }
  svg << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << pw << "\" height=\"" << ph
      << "\" class=\"frame\"/>\n";
  svg << "<text x=\"" << plotNumber(left + pw / 2) << "\" y=\"" << o.height - 6
      << "\" class=\"lbl\" text-anchor=\"middle\">" << escapeXml(o.x_label) << "</text>\n";
  const std::string ly = plotNumber(top + ph / 2);
  svg << "<text x=\"13\" y=\"" << ly << "\" class=\"lbl\" text-anchor=\"middle\" transform=\"rotate(-90 13 " << ly
      << ")\">" << escapeXml(o.y_label) << "</text>\n";
  // Series last, on top of the grid.
  for (std::size_t i = 0; i < series.size(); ++i) {
    const std::string c = series[i].colour.empty() ? paletteColour(static_cast<int>(i)) : series[i].colour;
    for (const std::string& pts : polylinePoints(series[i].x, series[i].y, sx, sy))
      svg << "<polyline points=\"" << pts << "\" fill=\"none\" stroke=\"" << c << "\" stroke-width=\"1.6\""
          << (series[i].dashed ? " stroke-dasharray=\"4 2\"" : "") << "><title>" << escapeXml(series[i].name)
          << "</title></polyline>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace girdle::report
