#include "report/interval_chart.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "report/svg_plot.hpp"

namespace girdle::report {

std::string intervalChart(const std::vector<IntervalRow>& rows, double t0, double t1, int width) {
  if (!(t1 > t0)) t1 = t0 + 1.0;
  const double left = 230, right = 16, top = 40, row_h = 34, bottom = 40;
  const int height = static_cast<int>(top + row_h * static_cast<double>(rows.size()) + bottom);
  const double pw = width - left - right, bottom_y = top + row_h * static_cast<double>(rows.size());
  const LinearScale sx{t0, t1, left, left + pw};
  std::ostringstream svg;
  svg << "<svg class=\"plot\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" viewBox=\"0 0 " << width << ' ' << height << "\" role=\"img\" aria-label=\"EMG and model on/off\">\n"
      << "<title>EMG and model on/off</title>\n"
      << "<text x=\"" << left << "\" y=\"15\" class=\"ttl\">on intervals: EMG (grey) and model (blue)</text>\n"
      << "<rect x=\"" << left << "\" y=\"22\" width=\"14\" height=\"8\" fill=\"#888\"/><text x=\"" << left + 18
      << "\" y=\"30\" class=\"leg\">EMG on</text><rect x=\"" << left + 80
      << "\" y=\"22\" width=\"14\" height=\"8\" fill=\"#0072B2\"/>"
      << "<text x=\"" << left + 98 << "\" y=\"30\" class=\"leg\">model on (activation above threshold)</text>\n";
  for (double t : niceTicks(t0, t1, 8)) {
    const std::string x = plotNumber(sx(t), 6);
    svg << "<line x1=\"" << x << "\" y1=\"" << top << "\" x2=\"" << x << "\" y2=\"" << bottom_y
        << "\" class=\"grid\"/><text x=\"" << x << "\" y=\"" << bottom_y + 13
        << "\" class=\"tk\" text-anchor=\"middle\">" << plotNumber(t, 3) << "</text>\n";
  }
  auto bars = [&](const std::vector<std::pair<double, double>>& iv, double y, const char* colour) {
    for (const auto& [on, off] : iv) {
      if (!std::isfinite(on) || !std::isfinite(off)) continue;
      const double a = sx(std::clamp(on, t0, t1)), b = sx(std::clamp(off, t0, t1));
      svg << "<rect x=\"" << plotNumber(a, 6) << "\" y=\"" << y << "\" width=\"" << plotNumber(std::max(b - a, 1.0), 6)
          << "\" height=\"11\" fill=\"" << colour << "\"/>\n";
    }
  };
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const double y = top + row_h * static_cast<double>(r);
    svg << "<text x=\"" << left - 6 << "\" y=\"" << y + 13 << "\" class=\"leg\" text-anchor=\"end\">"
        << escapeXml(rows[r].channel) << "</text>\n";
    if (!rows[r].note.empty())
      svg << "<text x=\"" << left - 6 << "\" y=\"" << y + 25 << "\" class=\"tk\" text-anchor=\"end\">"
          << escapeXml(rows[r].note) << "</text>\n";
    bars(rows[r].emg_on, y + 3, "#888");
    bars(rows[r].model_on, y + 16, "#0072B2");
    svg << "<line x1=\"" << left << "\" y1=\"" << y + row_h - 2 << "\" x2=\"" << left + pw << "\" y2=\""
        << y + row_h - 2 << "\" stroke=\"#ddd\"/>\n";
  }
  svg << "<text x=\"" << plotNumber(left + pw / 2) << "\" y=\"" << height - 8
      << "\" class=\"lbl\" text-anchor=\"middle\">time (s)</text>\n"
      << "</svg>\n";
  return svg.str();
}

}  // namespace girdle::report
