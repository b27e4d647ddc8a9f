#include "report/load_comparison_output.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "io/csv.hpp"
#include "report/svg_plot.hpp"

namespace girdle::report {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const char* kAxes[3] = {"Fx", "Fy", "Fz"};

nlohmann::json number(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

nlohmann::json metricsJson(const ErrorMetrics& e) {
  return {
      {"n", e.n}, {"rmse_N", number(e.rmse_N)}, {"bias_N", number(e.bias_N)}, {"correlation", number(e.correlation)}};
}

nlohmann::json peakJson(const LoadPeak& p) {
  return {{"F_N", number(p.F_N)},
          {"time_s", number(p.time_s)},
          {"measured_time_s", number(p.measured_time_s)},
          {"elevation_deg", number(p.elevation_deg)}};
}

std::string csvNumber(double x) {
  if (std::isnan(x)) return "nan";
  return formatNumber(x, significantDigits(10));
}

std::string fmt(double x, int digits = 4) { return std::isfinite(x) ? plotNumber(x, digits) : "–"; }

}  // namespace

nlohmann::json loadComparisonJson(const LoadComparison& c, const LoadComparisonInputs& in, const PredictedLoad& p,
                                  const LoadSeries& m) {
  nlohmann::json j;
  j["joint"] = in.joint;
  j["inputs"] = {{"result_dir", in.result_dir},
                 {"measured_file", in.measured_file},
                 {"measured_format", in.measured_format},
                 {"measured_samples", m.time_s.size()},
                 {"measured_time_range_s", {m.time_s.front(), m.time_s.back()}},
                 {"measured_sample_spacing_s", c.measured_sample_spacing_s},
                 {"measured_resultant", in.measured_resultant_computed ? "computed from Fx, Fy, Fz" : "from the file"},
                 {"measured_skipped_lines", in.measured_skipped_lines},
                 {"measured_components", m.hasComponents()},
                 {"predicted_frames", c.frames},
                 {"predicted_time_range_s", {p.load.time_s.front(), p.load.time_s.back()}},
                 {"predicted_components",
                  in.components_source.empty() ? nlohmann::json(nullptr) : nlohmann::json(in.components_source)}};
  nlohmann::json a = {
      {"convention", "t_measured = t_predicted + offset_s"}, {"offset_s", c.offset_s}, {"method", in.offset_method}};
  if (in.search)
    a["search"] = {{"criterion", "largest Pearson correlation of the resultants over the overlap"},
                   {"correlation", number(in.search->correlation)},
                   {"range_s", {in.search->range_lo_s, in.search->range_hi_s}},
                   {"min_overlap_fraction_of_predicted_duration", in.min_overlap_fraction},
                   {"coarse_step_s", in.search->coarse_step_s},
                   {"fine_step_s", in.search->fine_step_s},
                   {"offsets_evaluated", in.search->evaluated},
                   {"at_range_edge", in.search->at_range_edge}};
  j["alignment"] = a;
  j["frames"] = {{"predicted", c.frames},
                 {"compared", c.compared},
                 {"excluded_not_solved", c.not_solved},
                 {"excluded_non_finite", c.non_finite},
                 {"excluded_outside_measured", c.outside_measured},
                 {"excluded_measured_gap", c.in_measured_gap}};
  nlohmann::json r = metricsJson(c.resultant);
  r["rmse_percent_of_measured_peak"] = number(c.rmse_percent_of_measured_peak);
  r["measured_peak"] = peakJson(c.measured_peak);
  r["predicted_peak"] = peakJson(c.predicted_peak);
  j["resultant"] = r;
  if (c.has_components) {
    nlohmann::json comp = {{"frame", in.components_source},
                           {"signs", "measured components as the file gives them (the implant's convention)"}};
    for (int k = 0; k < 3; ++k) comp[kAxes[k]] = metricsJson(c.components[k]);
    j["components"] = comp;
  } else {
    j["components"] = nullptr;
  }
  if (c.has_elevation) {
    nlohmann::json bands = nlohmann::json::array();
    for (const ElevationBand& b : c.elevation_bands) {
      nlohmann::json e = metricsJson(b.metrics);
      e["from_deg"] = b.from_deg;
      e["to_deg"] = b.to_deg;
      e["mean_measured_N"] = number(b.mean_measured_N);
      e["mean_predicted_N"] = number(b.mean_predicted_N);
      bands.push_back(e);
    }
    j["by_elevation"] = {{"band_deg", c.elevation_band_deg}, {"bands", bands}};
  } else {
    j["by_elevation"] = nullptr;
  }
  return j;
}

std::string loadComparisonCsv(const LoadComparison& c, const PredictedLoad& p) {
  CsvWriter csv;
  const bool mc = !c.measured_components_N.empty(), pc = p.load.hasComponents();
  std::vector<std::string> header = {"time", "measured_time", "humerus_elevation_deg", "measured_F_N", "predicted_F_N"};
  if (mc) header.insert(header.end(), {"measured_Fx_N", "measured_Fy_N", "measured_Fz_N"});
  if (pc) header.insert(header.end(), {"predicted_Fx_N", "predicted_Fy_N", "predicted_Fz_N"});
  header.push_back("status");
  csv.record(header);
  for (std::size_t i = 0; i < c.status.size(); ++i) {
    for (double v : {p.load.time_s[i], c.measured_time_s[i], p.elevation_deg.empty() ? kNaN : p.elevation_deg[i],
                     c.measured_F_N[i], p.load.F_N[i]})
      csv.field(csvNumber(v));
    if (mc)
      for (double v : c.measured_components_N[i]) csv.field(csvNumber(v));
    if (pc)
      for (double v : {p.load.Fx_N[i], p.load.Fy_N[i], p.load.Fz_N[i]}) csv.field(csvNumber(v));
    csv.field(frameStatusName(c.status[i])).endRecord();
  }
  return csv.text();
}

std::string loadComparisonHtml(const LoadComparison& c, const LoadComparisonInputs& in, const PredictedLoad& p,
                               const LoadSeries& m) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>girdle: " << escapeXml(in.joint)
    << " load, predicted against measured</title>\n<style>\n"
       "body { font-family: \"DejaVu Sans\", Arial, sans-serif; margin: 20px 28px; color: #222; max-width: 1400px; }\n"
       "h1 { font-size: 22px; } h2 { font-size: 17px; margin-top: 24px; border-bottom: 1px solid #ccc; }\n"
       "p.note { font-size: 13px; color: #444; max-width: 1000px; } .plots { display: flex; flex-wrap: wrap; gap: "
       "10px; }\n"
       "table.kv { border-collapse: collapse; font-size: 13px; } table.kv td, table.kv th { border: 1px solid #ccc; "
       "padding: 3px 8px; }\n"
       "table.kv th { background: #f3f3f3; text-align: left; } td.num { text-align: right; font-variant-numeric: "
       "tabular-nums; }\n"
       "svg text { font-family: \"DejaVu Sans\", Arial, sans-serif; fill: #222; }\n"
       "svg .ttl { font-size: 12px; font-weight: bold; } svg .tk { font-size: 10px; fill: #444; }\n"
       "svg .lbl { font-size: 11px; } svg .leg { font-size: 10px; }\n"
       "svg .grid { stroke: #e6e6e6; stroke-width: 1; } svg .frame { fill: none; stroke: #555; stroke-width: 1; }\n"
       "</style>\n</head>\n<body>\n";
  h << "<h1>" << escapeXml(in.joint) << " load: predicted against measured</h1>\n<p class=\"note\">Predicted <code>"
    << escapeXml(in.result_dir) << "</code>, measured <code>" << escapeXml(in.measured_file) << "</code> ("
    << escapeXml(in.measured_format) << ", " << m.time_s.size() << " samples). Time offset " << fmt(c.offset_s, 6)
    << " s (" << escapeXml(in.offset_method) << "): t<sub>measured</sub> = t<sub>predicted</sub> + offset. "
    << c.compared << " of " << c.frames << " frames compared (" << c.not_solved << " not solved, " << c.non_finite
    << " non-finite, " << c.outside_measured << " outside the measured time span, " << c.in_measured_gap
    << " in a measured gap).</p>\n";

  h << "<h2>Resultant</h2>\n<table class=\"kv\">\n<tr><th></th><th>measured</th><th>predicted</th></tr>\n"
    << "<tr><td>peak (N)</td><td class=\"num\">" << fmt(c.measured_peak.F_N) << "</td><td class=\"num\">"
    << fmt(c.predicted_peak.F_N) << "</td></tr>\n<tr><td>time of peak, predicted time (s)</td><td class=\"num\">"
    << fmt(c.measured_peak.time_s) << "</td><td class=\"num\">" << fmt(c.predicted_peak.time_s)
    << "</td></tr>\n<tr><td>elevation at peak (°)</td><td class=\"num\">" << fmt(c.measured_peak.elevation_deg)
    << "</td><td class=\"num\">" << fmt(c.predicted_peak.elevation_deg) << "</td></tr>\n</table>\n"
    << "<p></p><table class=\"kv\">\n<tr><th>RMSE (N)</th><th>RMSE (% of measured peak)</th><th>bias (N, predicted − "
       "measured)</th>"
       "<th>Pearson r</th><th>frames</th></tr>\n<tr><td class=\"num\">"
    << fmt(c.resultant.rmse_N) << "</td><td class=\"num\">" << fmt(c.rmse_percent_of_measured_peak, 3)
    << "</td><td class=\"num\">" << fmt(c.resultant.bias_N) << "</td><td class=\"num\">"
    << fmt(c.resultant.correlation, 3) << "</td><td class=\"num\">" << c.resultant.n << "</td></tr>\n</table>\n";
  if (c.has_components) {
    h << "<h2>Components</h2>\n<p class=\"note\">" << escapeXml(in.components_source)
      << "; the measured components as the file gives them (the implant's sign convention).</p>\n<table class=\"kv\">\n"
         "<tr><th>component</th><th>RMSE (N)</th><th>bias (N)</th><th>Pearson r</th></tr>\n";
    for (int k = 0; k < 3; ++k)
      h << "<tr><td>" << kAxes[k] << "</td><td class=\"num\">" << fmt(c.components[k].rmse_N)
        << "</td><td class=\"num\">" << fmt(c.components[k].bias_N) << "</td><td class=\"num\">"
        << fmt(c.components[k].correlation, 3) << "</td></tr>\n";
    h << "</table>\n";
  }
  if (!c.elevation_bands.empty()) {
    h << "<h2>By humeral elevation</h2>\n<table class=\"kv\">\n<tr><th>elevation (°)</th><th>frames</th><th>mean "
         "measured (N)</th>"
         "<th>mean predicted (N)</th><th>RMSE (N)</th><th>bias (N)</th><th>Pearson r</th></tr>\n";
    for (const ElevationBand& b : c.elevation_bands)
      h << "<tr><td>" << fmt(b.from_deg) << "–" << fmt(b.to_deg) << "</td><td class=\"num\">" << b.metrics.n
        << "</td><td class=\"num\">" << fmt(b.mean_measured_N) << "</td><td class=\"num\">" << fmt(b.mean_predicted_N)
        << "</td><td class=\"num\">" << fmt(b.metrics.rmse_N) << "</td><td class=\"num\">" << fmt(b.metrics.bias_N)
        << "</td><td class=\"num\">" << fmt(b.metrics.correlation, 3) << "</td></tr>\n";
    h << "</table>\n";
  }

  // Plots: the measured samples shifted into predicted time over the predicted span; the
  // prediction at its frames, an excluded frame breaking the line.
  Series measured_t{"measured", {}, {}, paletteColour(0), false};
  const double tp0 = p.load.time_s.front(), tp1 = p.load.time_s.back();
  for (std::size_t j = 0; j < m.time_s.size(); ++j) {
    const double t = m.time_s[j] - c.offset_s;
    if (t >= tp0 && t <= tp1) measured_t.x.push_back(t), measured_t.y.push_back(m.F_N[j]);
  }
  Series predicted_t{"predicted", p.load.time_s, {}, paletteColour(1), false};
  Series measured_e{"measured", {}, {}, paletteColour(0), false},
      predicted_e{"predicted", {}, {}, paletteColour(1), false};
  for (std::size_t i = 0; i < c.status.size(); ++i) {
    const bool kept = c.status[i] == FrameStatus::kCompared;
    predicted_t.y.push_back(c.status[i] == FrameStatus::kNotSolved ? kNaN : p.load.F_N[i]);
    if (!p.elevation_deg.empty()) {
      measured_e.x.push_back(p.elevation_deg[i]);
      predicted_e.x.push_back(p.elevation_deg[i]);
      measured_e.y.push_back(kept ? c.measured_F_N[i] : kNaN);
      predicted_e.y.push_back(kept ? p.load.F_N[i] : kNaN);
    }
  }
  PlotOptions o;
  o.width = 640;
  o.height = 380;
  o.y_from_zero = true;
  o.min_y_span = 1.0;
  o.y_label = "resultant force (N)";
  o.title = in.joint + " resultant against time";
  o.x_label = "time (s, predicted; measured at t − offset)";
  h << "<h2>Plots</h2>\n<div class=\"plots\">\n<figure>" << linePlot(o, {measured_t, predicted_t}) << "</figure>\n";
  if (!p.elevation_deg.empty()) {
    o.title = in.joint + " resultant against humeral elevation";
    o.x_label = "humeral elevation (°)";
    h << "<figure>" << linePlot(o, {measured_e, predicted_e}) << "</figure>\n";
  }
  h << "</div>\n</body>\n</html>\n";
  return h.str();
}

}  // namespace girdle::report
