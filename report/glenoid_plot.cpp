#include "report/glenoid_plot.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "report/svg_plot.hpp"

namespace girdle::report {

namespace {

// Early frames light blue, late frames dark blue: the direction of travel without a legend
// per point.
std::string timeColour(double f) {
  f = std::clamp(f, 0.0, 1.0);
  const int r = static_cast<int>(std::lround(170 - 160 * f)), g = static_cast<int>(std::lround(210 - 170 * f)),
            b = static_cast<int>(std::lround(240 - 110 * f));
  char buf[16];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", r, g, b);
  return buf;
}

}  // namespace

std::string glenoidPlot(const std::array<double, 8>& ratios, const std::vector<GlenoidPoint>& points,
                        const std::string& ninety_label, const std::string& two_seventy_label, int size,
                        const std::string& polygon_title) {
  // Symmetric range that holds the polygon and every finite point (points far outside are
  // clamped to the frame edge rather than shrinking the polygon to a dot).
  double extent = *std::max_element(ratios.begin(), ratios.end());
  double tmin = 0.0, tmax = 0.0;
  bool any = false;
  for (const GlenoidPoint& p : points) {
    if (!std::isfinite(p.ratio_e0) || !std::isfinite(p.ratio_e90)) continue;
    extent = std::max({extent, std::abs(p.ratio_e0), std::abs(p.ratio_e90)});
    tmin = any ? std::min(tmin, p.time_s) : p.time_s;
    tmax = any ? std::max(tmax, p.time_s) : p.time_s;
    any = true;
  }
  extent = std::min(niceDomain(0.0, extent * 1.1, 4).second, 2.0);
  const double margin = 50, top = 24, bottom = 62, plot = size - 2 * margin;
  const int height = static_cast<int>(top + plot + bottom);
  const LinearScale sx{-extent, extent, margin, margin + plot};
  const LinearScale sy{-extent, extent, top + plot, top};  // superior up
  auto px = [&](double v) { return plotNumber(sx(std::clamp(v, -extent, extent)), 6); };
  auto py = [&](double v) { return plotNumber(sy(std::clamp(v, -extent, extent)), 6); };

  std::ostringstream svg;
  svg << "<svg class=\"plot\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" << size << "\" height=\"" << height
      << "\" viewBox=\"0 0 " << size << ' ' << height << "\" role=\"img\" aria-label=\"GH reaction on the glenoid\">\n"
      << "<title>GH reaction on the glenoid</title>\n"
      << "<text x=\"" << margin << "\" y=\"15\" class=\"ttl\">GH shear/compression ratio on the glenoid</text>\n";
  for (double t : niceTicks(-extent, extent, 4)) {
    svg << "<line x1=\"" << px(t) << "\" y1=\"" << top << "\" x2=\"" << px(t) << "\" y2=\"" << top + plot
        << "\" class=\"grid\"/><text x=\"" << px(t) << "\" y=\"" << top + plot + 13
        << "\" class=\"tk\" text-anchor=\"middle\">" << plotNumber(t, 3) << "</text>\n";
    svg << "<line x1=\"" << margin << "\" y1=\"" << py(t) << "\" x2=\"" << margin + plot << "\" y2=\"" << py(t)
        << "\" class=\"grid\"/><text x=\"" << margin - 4 << "\" y=\"" << py(t)
        << "\" class=\"tk\" text-anchor=\"end\" dy=\"0.32em\">" << plotNumber(t, 3) << "</text>\n";
  }
  svg << "<rect x=\"" << margin << "\" y=\"" << top << "\" width=\"" << plot << "\" height=\"" << plot
      << "\" class=\"frame\"/>\n";
  // Spokes and the polygon: vertex d at r_d (cos θ_d, sin θ_d), cos along e0 (up), sin along e90.
  std::string poly;
  for (int d = 0; d < 8; ++d) {
    const double th = d * std::numbers::pi / 4.0, r = ratios[d];
    const double e0 = r * std::cos(th), e90 = r * std::sin(th);
    if (!poly.empty()) poly += ' ';
    poly += px(e90) + "," + py(e0);
    svg << "<line x1=\"" << px(0) << "\" y1=\"" << py(0) << "\" x2=\"" << px(e90) << "\" y2=\"" << py(e0)
        << "\" stroke=\"#bbb\" stroke-dasharray=\"2 2\"/>\n";
    // Limit labels just outside each vertex.
    // Anchored away from the polygon so the text never sits on an edge.
    const double lr = r + 0.04 * extent, sn = std::sin(th);
    const char* anchor = sn > 0.1 ? "start" : sn < -0.1 ? "end" : "middle";
    svg << "<text x=\"" << px(lr * sn) << "\" y=\"" << py(lr * std::cos(th)) << "\" class=\"tk\" text-anchor=\""
        << anchor << "\" dy=\""
        << (std::cos(th) > 0.1    ? "-0.2em"
            : std::cos(th) < -0.1 ? "0.9em"
                                  : "0.32em")
        << "\">" << d * 45 << "°: " << plotNumber(r, 2) << "</text>\n";
  }
  svg << "<polygon points=\"" << poly
      << "\" fill=\"#e8f3e8\" fill-opacity=\"0.6\" stroke=\"#2a7a2a\" stroke-width=\"1.5\">"
      << "<title>" << escapeXml(polygon_title) << "</title></polygon>\n";
  // Path in time order, then the points on top.
  std::vector<double> xs, ys;
  for (const GlenoidPoint& p : points) xs.push_back(p.ratio_e90), ys.push_back(p.ratio_e0);
  for (const std::string& run : polylinePoints(xs, ys, sx, sy))
    svg << "<polyline points=\"" << run << "\" fill=\"none\" stroke=\"#7a9cc0\" stroke-width=\"0.8\"/>\n";
  for (const GlenoidPoint& p : points) {
    if (!std::isfinite(p.ratio_e0) || !std::isfinite(p.ratio_e90)) continue;
    const double f = tmax > tmin ? (p.time_s - tmin) / (tmax - tmin) : 1.0;
    svg << "<circle cx=\"" << px(p.ratio_e90) << "\" cy=\"" << py(p.ratio_e0) << "\" r=\"2.6\" fill=\"" << timeColour(f)
        << "\"><title>t = " << plotNumber(p.time_s, 4) << " s</title></circle>\n";
  }
  // Axis labels: the glenoid directions, so no one has to remember the frame convention.
  svg << "<text x=\"" << plotNumber(margin + plot / 2) << "\" y=\"" << top + plot + 28
      << "\" class=\"lbl\" text-anchor=\"middle\">← 270° " << escapeXml(two_seventy_label)
      << "   ratio along e90   90° " << escapeXml(ninety_label) << " →</text>\n";
  const std::string cy = plotNumber(top + plot / 2);
  svg << "<text x=\"13\" y=\"" << cy << "\" class=\"lbl\" text-anchor=\"middle\" transform=\"rotate(-90 13 " << cy
      << ")\">← 180° inferior   ratio along e0   0° superior →</text>\n";
  // Colour key for time.
  if (any) {
    const double ky = top + plot + 44;
    for (int i = 0; i <= 10; ++i)
      svg << "<rect x=\"" << plotNumber(margin + 60 + i * 12.0) << "\" y=\"" << ky
          << "\" width=\"12\" height=\"8\" fill=\"" << timeColour(i / 10.0) << "\"/>\n";
    svg << "<text x=\"" << margin + 56 << "\" y=\"" << ky + 7
        << "\" class=\"tk\" text-anchor=\"end\">t = " << plotNumber(tmin, 3) << " s</text><text x=\""
        << margin + 60 + 11 * 12 + 4 << "\" y=\"" << ky + 7 << "\" class=\"tk\">" << plotNumber(tmax, 3)
        << " s</text>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace girdle::report
