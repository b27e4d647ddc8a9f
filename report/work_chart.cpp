#include "report/work_chart.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "report/svg_plot.hpp"

namespace girdle::report {

namespace {
double finiteOrZero(double v) { return std::isfinite(v) ? v : 0.0; }
}  // namespace

std::string workChart(const std::vector<WorkRow>& rows, int width) {
  const double left = 70, right = 90, top = 40, row_h = 14, bottom = 40;
  const int height = static_cast<int>(top + row_h * static_cast<double>(rows.size()) + bottom);
  const double bottom_y = top + row_h * static_cast<double>(rows.size());
  double extent = 0.0;
  for (const WorkRow& r : rows) extent = std::max({extent, finiteOrZero(r.positive_J), -finiteOrZero(r.negative_J)});
  // A motion without work (all zero) still gets a readable ±1 J axis.
  const auto [lo, hi] = niceDomain(-std::max(extent, 1e-3), std::max(extent, 1e-3), 6);
  const double span = std::max(-lo, hi);
  const LinearScale sx{-span, span, left, width - right};
  const std::string x0 = plotNumber(sx(0.0), 6);

  std::ostringstream svg;
  svg << "<svg class=\"plot\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" viewBox=\"0 0 " << width << ' ' << height << "\" role=\"img\" aria-label=\"muscle work\">\n"
      << "<title>Positive and negative work per segment</title>\n"
      << "<text x=\"" << left
      << "\" y=\"15\" class=\"ttl\">work over the motion: positive (concentric, right) and "
         "negative (eccentric, left); net at the end of each row</text>\n"
      << "<rect x=\"" << left << "\" y=\"22\" width=\"14\" height=\"8\" fill=\"#0072B2\"/><text x=\"" << left + 18
      << "\" y=\"30\" class=\"leg\">positive</text><rect x=\"" << left + 80 << "\" y=\"22\" width=\"14\" height=\"8\" "
      << "fill=\"#D55E00\"/><text x=\"" << left + 98 << "\" y=\"30\" class=\"leg\">negative</text>\n";
  for (double w : niceTicks(-span, span, 8)) {
    const std::string x = plotNumber(sx(w), 6);
    svg << "<line x1=\"" << x << "\" y1=\"" << top << "\" x2=\"" << x << "\" y2=\"" << bottom_y
        << "\" class=\"grid\"/><text x=\"" << x << "\" y=\"" << bottom_y + 13
        << "\" class=\"tk\" text-anchor=\"middle\">" << plotNumber(w, 3) << "</text>\n";
  }
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const double y = top + row_h * static_cast<double>(r);
    const double pos = finiteOrZero(rows[r].positive_J), neg = finiteOrZero(rows[r].negative_J);
    svg << "<text x=\"" << left - 6 << "\" y=\"" << y + 10 << "\" class=\"tk\" text-anchor=\"end\">"
        << escapeXml(rows[r].segment) << "</text>\n";
    if (pos > 0.0)
      svg << "<rect x=\"" << x0 << "\" y=\"" << y + 2 << "\" width=\"" << plotNumber(sx(pos) - sx(0.0), 6)
          << "\" height=\"10\" fill=\"#0072B2\"/>\n";
    if (neg < 0.0)
      svg << "<rect x=\"" << plotNumber(sx(neg), 6) << "\" y=\"" << y + 2 << "\" width=\""
          << plotNumber(sx(0.0) - sx(neg), 6) << "\" height=\"10\" fill=\"#D55E00\"/>\n";
    svg << "<text x=\"" << width - right + 6 << "\" y=\"" << y + 10 << "\" class=\"tk\">"
        << plotNumber(finiteOrZero(rows[r].net_J), 3) << " J</text>\n";
  }
  svg << "<line x1=\"" << x0 << "\" y1=\"" << top << "\" x2=\"" << x0 << "\" y2=\"" << bottom_y
      << "\" stroke=\"#333\"/>\n"
      << "<text x=\"" << plotNumber((left + width - right) / 2) << "\" y=\"" << height - 8
      << "\" class=\"lbl\" text-anchor=\"middle\">work (J)</text>\n</svg>\n";
  return svg.str();
}

}  // namespace girdle::report
