#include "report/html_report.hpp"
#include "io/result_files.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <system_error>

#include "io/text.hpp"
#include "optim/joint_stability.hpp"
#include "report/glenoid_plot.hpp"
#include "report/interval_chart.hpp"
#include "report/result_tables.hpp"
#include "report/svg_plot.hpp"
#include "report/view_page.hpp"
#include "report/work_chart.hpp"

namespace girdle::report {

namespace {

namespace fs = std::filesystem;

const char* kStyle = R"(
body { font-family: "DejaVu Sans", Arial, sans-serif; margin: 20px 28px; color: #222; max-width: 1400px; }
h1 { font-size: 22px; margin-bottom: 4px; } h2 { font-size: 17px; margin-top: 28px; border-bottom: 1px solid #ccc; }
p.note { font-size: 13px; color: #444; max-width: 1000px; }
.grid-plots { display: flex; flex-wrap: wrap; gap: 6px 10px; }
figure { margin: 0; }
table.kv { border-collapse: collapse; font-size: 13px; } table.kv td, table.kv th { border: 1px solid #ccc; padding: 3px 8px; }
table.kv th { background: #f3f3f3; text-align: left; } td.num { text-align: right; font-variant-numeric: tabular-nums; }
.bad { color: #b00; font-weight: bold; } .good { color: #070; font-weight: bold; }
svg text { font-family: "DejaVu Sans", Arial, sans-serif; fill: #222; }
svg .ttl { font-size: 12px; font-weight: bold; } svg .tk { font-size: 10px; fill: #444; }
svg .lbl { font-size: 11px; } svg .leg { font-size: 10px; }
svg .grid { stroke: #e6e6e6; stroke-width: 1; } svg .frame { fill: none; stroke: #555; stroke-width: 1; }
)";

fs::path need(const fs::path& dir, const std::string& name) {
  const fs::path p = dir / name;
  if (!fs::exists(p))
    throw ReportError(dir.string() + ": no " + name + " (is this a folder written by `girdle solve`?)");
  return p;
}

std::string figure(const std::string& svg) { return "<figure>" + svg + "</figure>\n"; }

std::vector<double> column(const ResultTable& t, std::size_t c) { return t.columns.at(c); }

std::string numberCell(const nlohmann::json& v) {
  if (v.is_null()) return "–";
  if (v.is_number()) {
    return formatNumber(v.get<double>(), significantDigits(4));
  }
  if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
  if (v.is_string()) return escapeXml(v.get<std::string>());
  return escapeXml(v.dump());
}

// Groups of column indices of a per-segment table: by muscle when summary.json maps segments
// to muscles, else one group per segment. Order: first appearance in the table.
std::vector<std::pair<std::string, std::vector<std::size_t>>> segmentGroups(const ResultTable& t,
                                                                            const nlohmann::json& summary) {
  std::vector<std::pair<std::string, std::vector<std::size_t>>> groups;
  std::map<std::string, std::size_t> index;
  const bool by_muscle = summary.contains("segment_muscle") && summary["segment_muscle"].is_object();
  for (std::size_t c = 0; c < t.labels.size(); ++c) {
    std::string g = t.labels[c];
    if (by_muscle && summary["segment_muscle"].contains(g)) g = summary["segment_muscle"][g].get<std::string>();
    auto [it, fresh] = index.try_emplace(g, groups.size());
    if (fresh) groups.push_back({g, {}});
    groups[it->second].second.push_back(c);
  }
  return groups;
}

std::string prettyMuscle(std::string s) {
  for (char& c : s)
    if (c == '_') c = ' ';
  if (!s.empty() && s[0] >= 'a' && s[0] <= 'z') s[0] = static_cast<char>(s[0] - 'a' + 'A');
  return s;
}

/// The abscissa of a plot grid: time, or another per-frame quantity (humeral elevation).
struct Abscissa {
  const std::vector<double>* values;
  std::string label;
};

std::string smallMultiples(const ResultTable& t, const nlohmann::json& summary, const std::string& y_label,
                           bool activation, const Abscissa& x) {
  std::string out = "<div class=\"grid-plots\">\n";
  for (const auto& [group, cols] : segmentGroups(t, summary)) {
    std::vector<Series> series;
    std::string title = prettyMuscle(group);
    if (cols.size() > 1 || t.labels[cols[0]] != group)
      title += " (" + std::to_string(cols.size()) + " segment" + (cols.size() > 1 ? "s" : "") + ")";
    for (std::size_t c : cols) series.push_back({t.labels[c], *x.values, column(t, c), "", false});
    PlotOptions o;
    o.title = title;
    o.x_label = x.label;
    o.y_label = y_label;
    o.y_from_zero = true;
    o.legend = true;
    if (activation)
      o.fixed_y = true, o.y_min = 0.0, o.y_max = 1.0;
    else
      o.min_y_span = 1.0;  // N
    // One segment: its name in the legend like the others, so every plot area of the grid
    // has the same size and the rows line up.
    if (series.size() == 1) o.title = prettyMuscle(group);
    o.legend_for_one = true;
    out += figure(linePlot(o, series));
  }
  return out + "</div>\n";
}

std::string summarySection(const nlohmann::json& s) {
  std::ostringstream h;
  h << "<section id=\"summary\"><h2>Solve summary</h2>\n";
  const bool ok = s.value("success", false);
  h << "<p>Status <span class=\"" << (ok ? "good" : "bad") << "\">"
    << escapeXml(s.value("status", std::string("unknown"))) << (ok ? "" : " (not every frame met the tolerances)")
    << "</span></p>\n<table class=\"kv\">\n";
  const std::vector<std::pair<const char*, const char*>> rows = {
      {"mode", "solver mode"},
      {"objective_kind", "objective"},
      {"frames", "frames"},
      {"iterations", "Ipopt iterations"},
      {"objective", "objective value"},
      {"max_equation_residual", "largest equation residual (N or N·m)"},
      {"min_gh_stability_margin", "smallest GH stability margin (ratio units, > 0 inside)"},
      {"max_gh_utilisation", "largest GH utilisation (≤ 1 stable)"},
      {"min_st_compression_N", "smallest ST compression (N)"},
      {"reserves_max", "largest reserve |u| (–; 0 = no reserve used)"},
      {"body_weight_N", "body weight (N)"},
      {"solve_seconds", "solve time (s)"}};
  for (const auto& [key, label] : rows)
    if (s.contains(key)) h << "<tr><th>" << label << "</th><td class=\"num\">" << numberCell(s[key]) << "</td></tr>\n";
  if (s.contains("linear_solver") && s["linear_solver"].is_array()) {
    std::string names;
    for (const auto& n : s["linear_solver"]) names += (names.empty() ? "" : ", ") + n.get<std::string>();
    h << "<tr><th>Ipopt's linear solver</th><td>" << escapeXml(names) << "</td></tr>\n";
  }
  h << "</table>\n";
  // A model variant (docs/variants.md): its keys and what each edit did.
  if (s.contains("variant") && s["variant"].is_object()) {
    const nlohmann::json& v = s["variant"];
    h << "<p>Model variant <code>" << escapeXml(v.value("description", std::string()))
      << "</code></p>\n<ul class=\"note\">\n";
    if (v.contains("notes"))
      for (const auto& n : v["notes"]) h << "<li>" << escapeXml(n.get<std::string>()) << "</li>\n";
    h << "</ul>\n";
  }
  // % body weight only when the solve knew the body mass (an OpenSim arm model gives none:
  // summary.json then has peak_reaction_N only).
  const bool per_bw = s.contains("peak_reaction_BW") && s["peak_reaction_BW"].is_object();
  const char* peak_key = per_bw ? "peak_reaction_BW" : "peak_reaction_N";
  if (s.contains(peak_key) && s[peak_key].is_object()) {
    // The shoulder's joints in anatomical order and the conoid ligament's force (the welds
    // that fix thorax and rib cage are not joints a reader asks about); another model: every entry.
    const nlohmann::json& peaks = s[peak_key];
    std::vector<std::string> keys;
    for (const char* k : {"SC", "AC", "GH", "HU", "RU", "TS_proj", "AI_proj", "CONOID"})
      if (peaks.contains(k)) keys.push_back(k);
    if (keys.empty())
      for (const auto& [k, v] : peaks.items()) keys.push_back(k);
    h << "<p class=\"note\">Peak joint reactions (" << (per_bw ? "% body weight" : "N")
      << "):</p><table class=\"kv\"><tr>";
    for (const auto& k : keys) h << "<th>" << escapeXml(k) << "</th>";
    h << "</tr><tr>";
    for (const auto& k : keys) h << "<td class=\"num\">" << numberCell(peaks[k]) << "</td>";
    h << "</tr></table>\n";
  }
  h << "</section>\n";
  return h.str();
}

// Joints of the shoulder model in anatomical order; other models: every *_f column.
std::vector<std::string> reactionJoints(const ResultTable& bw) {
  const std::vector<std::string> preferred = {"SC", "AC", "GH", "HU", "RU", "TS_proj", "AI_proj"};
  std::vector<std::string> out;
  for (const auto& j : preferred)
    if (bw.find(j + "_f")) out.push_back(j);
  if (!out.empty()) return out;
  for (const auto& l : bw.labels)
    if (l.size() > 2 && l.compare(l.size() - 2, 2, "_f") == 0) out.push_back(l.substr(0, l.size() - 2));
  return out;
}

/// `bw`: reactions_BW.csv (per_bw) or, without a body mass, reactions_N.csv.
std::string reactionsSection(const ResultTable& bw, bool per_bw) {
  std::string h = std::string(
                      "<section id=\"reactions\"><h2>Joint reaction magnitudes</h2>\n"
                      "<p class=\"note\">Magnitude of each joint's reaction force on its child body, ") +
                  (per_bw ? "in % of body weight." : "in N (the model gives no body mass, so no % of body weight).") +
                  (bw.find("TS_proj_f") ? " TS_proj and AI_proj are the scapulothoracic contacts (trigonum spinae, "
                                          "angulus inferior)."
                                        : "") +
                  "</p>\n<div class=\"grid-plots\">\n";
  for (const std::string& j : reactionJoints(bw)) {
    PlotOptions o;
    o.title = j + " reaction";
    o.x_label = "time (s)";
    o.y_label = per_bw ? "|force| (% body weight)" : "|force| (N)";
    o.y_from_zero = true;
    o.min_y_span = 1.0;  // % BW or N
    h += figure(linePlot(o, {{j, bw.time, column(bw, *bw.find(j + "_f")), "", false}}));
  }
  return h + "</div></section>\n";
}

std::string glenoidSection(const fs::path& dir, const nlohmann::json& summary) {
  std::string h = "<section id=\"glenoid\"><h2>Glenohumeral stability</h2>\n";
  const fs::path p = dir / result_files::csv(result_files::kGhStability);
  if (!fs::exists(p))
    return h +
           "<p class=\"note\">No gh_stability.csv in this folder (a solve without the GH stability constraint, or an "
           "older solve): nothing to show.</p></section>\n";
  const ResultTable g = readResultTable(p.string());
  for (const char* c : {"compression_N", "shear_N", "ratio_e0", "ratio_e90", "utilisation"})
    if (!g.find(c)) throw ReportError(p.string() + ": no column '" + c + "'");
  std::vector<GlenoidPoint> pts;
  int no_compression = 0;
  const auto& e0 = g.columns[*g.find("ratio_e0")];
  const auto& e90 = g.columns[*g.find("ratio_e90")];
  for (std::size_t r = 0; r < g.time.size(); ++r) {
    pts.push_back({g.time[r], e0[r], e90[r]});
    if (!std::isfinite(e0[r]) || !std::isfinite(e90[r])) ++no_compression;
  }
  // A reverse prosthesis (docs/variants.md §5): the cone about the humeral cup axis, in the cup frame.
  const bool reverse = summary.contains("variant") && summary["variant"].contains("rsa");
  std::array<double, 8> ratios = kLippittMatsenRatios;
  if (reverse) {
    ratios.fill(summary["variant"]["rsa"]["cone_ratio_limit"].get<double>());
    h += "<p class=\"note\">Reverse prosthesis: direction of the force on the humeral cup per unit compression "
         "(shear/compression in the cup frame: 0° = the humerus's anterior axis), one dot per frame (light: early, "
         "dark: late), inside the octagon inscribed in the reverse stability cone (half-angle " +
         plotNumber(summary["variant"]["rsa"]["cone_half_angle_deg"].get<double>(), 3) +
         "°, docs/variants.md §5). A dot outside it is a potentially dislocating load.";
  } else {
    h += "<p class=\"note\">Direction of the humeral head's load on the glenoid per unit compression "
         "(shear/compression), one dot per frame (light: early, dark: late), inside the stability polygon of the 8 "
         "directional limits of Lippitt &amp; Matsen (1993). A dot outside the polygon is a potentially dislocating "
         "load. In the built-in Quental 2012 model 90° is anterior (docs/sharing-problem.md §4).";
  }
  if (no_compression)
    h += " " + std::to_string(no_compression) + " frame(s) without compression have no ratio and are not drawn.";
  h += "</p>\n<div class=\"grid-plots\">\n";
  h += figure(reverse ? glenoidPlot(ratios, pts, "(90°)", "(270°)", 440, "reverse cone about the cup axis")
                      : glenoidPlot(ratios, pts, "(anterior)", "(posterior)"));
  PlotOptions u;
  u.title = "GH utilisation of the stability limit";
  u.x_label = "time (s)";
  u.y_label = "ratio / limit (–)";
  // Room above 1, so a load riding on the limit (utilisation 1) shows as a line, not as the
  // plot's top edge; the limit is drawn first, underneath.
  const auto& util = g.columns[*g.find("utilisation")];
  double umax = 0.0;
  for (double v : util)
    if (std::isfinite(v)) umax = std::max(umax, v);
  u.fixed_y = true;
  u.y_min = 0.0;
  u.y_max = std::max(1.2, niceDomain(0.0, 1.1 * umax).second);
  const std::vector<double> one(g.time.size(), 1.0);
  h += figure(linePlot(u, {{"limit (1)", g.time, one, "#b00", true}, {"utilisation", g.time, util, "#0072B2", false}}));
  PlotOptions f;
  f.title = "GH compression and shear";
  f.x_label = "time (s)";
  f.y_label = "force (N)";
  f.y_from_zero = true;
  h += figure(linePlot(f, {{"compression", g.time, g.columns[*g.find("compression_N")], "", false},
                           {"shear", g.time, g.columns[*g.find("shear_N")], "", false}}));
  return h + "</div></section>\n";
}

std::string scapulothoracicSection(const ResultTable& n) {
  std::string h =
      "<section id=\"scapulothoracic\"><h2>Scapulothoracic contact forces</h2>\n"
      "<p class=\"note\">Force of the rib cage on the scapula at the two contact points (TS: trigonum spinae, "
      "AI: angulus inferior), normal to the rib-cage ellipsoid; the solve only admits compression.</p>\n";
  std::vector<Series> s;
  for (const char* j : {"TS_proj", "AI_proj"})
    if (auto c = n.find(std::string(j) + "_f")) s.push_back({j, n.time, column(n, *c), "", false});
  if (s.empty()) return h + "<p class=\"note\">This model has no TS_proj/AI_proj contact.</p></section>\n";
  PlotOptions o;
  o.title = "Scapulothoracic contact force";
  o.x_label = "time (s)";
  o.y_label = "force (N)";
  o.y_from_zero = true;
  o.min_y_span = 1.0;  // N
  o.width = 460;
  o.height = 240;
  return h + "<div class=\"grid-plots\">" + figure(linePlot(o, s)) + "</div></section>\n";
}

std::string reservesSection(const fs::path& dir, const nlohmann::json& summary) {
  std::string h = "<section id=\"reserves\"><h2>Reserve actuators</h2>\n";
  const fs::path p = dir / result_files::csv(result_files::kReserves);
  if (!fs::exists(p)) return h + "<p class=\"note\">The solve had no reserves.</p></section>\n";
  const ResultTable r = readResultTable(p.string());
  h += "<p class=\"note\">Reserves are not muscles: non-zero values mark where the muscles alone could not balance "
       "the motion. Largest |u|: " +
       numberCell(summary.value("reserves_max", nlohmann::json(nullptr))) +
       ".</p>\n"
       "<div class=\"grid-plots\">\n";
  // One plot per body: labels are BODY_reserve_mx etc.
  std::vector<std::pair<std::string, std::vector<std::size_t>>> groups;
  for (std::size_t c = 0; c < r.labels.size(); ++c) {
    const std::string& l = r.labels[c];
    const auto cut = l.find("_reserve");
    const std::string body = cut == std::string::npos ? l : l.substr(0, cut);
    if (groups.empty() || groups.back().first != body) groups.push_back({body, {}});
    groups.back().second.push_back(c);
  }
  for (const auto& [body, cols] : groups) {
    std::vector<Series> s;
    for (std::size_t c : cols) {
      const std::string& l = r.labels[c];
      s.push_back({l.substr(l.find_last_of('_') + 1), r.time, column(r, c), "", false});
    }
    PlotOptions o;
    o.title = body + " reserves";
    o.x_label = "time (s)";
    o.y_label = "moment (N·m)";
    o.y_from_zero = true;
    o.min_y_span = 0.01;  // N·m: optimiser noise (1e-6) stays flat
    h += figure(linePlot(o, s));
  }
  return h + "</div></section>\n";
}

/// Per-frame solver state from frames.csv: how many frames are optimal and within tolerance,
/// which are not, and the largest equation residual and reserve of every frame.
std::string diagnosticsSection(const std::optional<ResultTable>& frames) {
  std::string h = "<section id=\"diagnostics\"><h2>Solver diagnostics per frame</h2>\n";
  if (!frames) return h + "<p class=\"note\">No frames.csv (a solve of an older girdle).</p></section>\n";
  const ResultTable& f = *frames;
  const auto ok = f.find("ok"), residual = f.find("max_equation_residual"), reserve = f.find("max_reserve");
  if (!ok || !residual || !reserve)
    throw ReportError(f.path + ": needs the columns ok, max_equation_residual, max_reserve");
  std::vector<std::string> bad;
  for (std::size_t k = 0; k < f.time.size(); ++k)
    if (f.columns[*ok][k] != 1.0) bad.push_back(plotNumber(f.time[k], 4));
  h += "<p class=\"note\">" + std::to_string(f.time.size() - bad.size()) + " of " + std::to_string(f.time.size()) +
       " frames optimal and within tolerance";
  if (!bad.empty()) {
    h += "; not: t = ";
    for (std::size_t i = 0; i < std::min<std::size_t>(bad.size(), 20); ++i) h += (i ? ", " : "") + bad[i];
    h += bad.size() > 20 ? ", … s (all in frames.csv)" : " s";
  }
  h += ". Residual: the largest |equation of motion| error of the frame (N or N·m).</p>\n<div class=\"grid-plots\">\n";
  std::vector<double> log_residual;
  for (double r : f.columns[*residual]) log_residual.push_back(std::log10(std::max(r, 1e-16)));
  PlotOptions o;
  o.title = "equation residual";
  o.x_label = "time (s)";
  o.y_label = "log10 max residual";
  o.min_y_span = 1.0;
  h += figure(linePlot(o, {{"residual", f.time, log_residual, "", false}}));
  o.title = "largest reserve";
  o.y_label = "|reserve| (N·m)";
  o.y_from_zero = true;
  o.min_y_span = 0.01;
  h += figure(linePlot(o, {{"reserve", f.time, f.columns[*reserve], "", false}}));
  return h + "</div></section>\n";
}

std::string workSection(const nlohmann::json& summary) {
  const nlohmann::json& w = summary.value("muscle_work_J", nlohmann::json::object());
  std::string h = "<section id=\"work\"><h2>Muscle work</h2>\n";
  if (!w.is_object() || w.empty())
    return h + "<p class=\"note\">summary.json has no muscle_work_J (a solve of an older girdle).</p></section>\n";
  std::vector<WorkRow> rows;
  for (const auto& [segment, v] : w.items())
    rows.push_back({segment, v.value("positive", 0.0), v.value("negative", 0.0), v.value("net", 0.0)});
  // summary.json's objects are keyed alphabetically; the segments doing most work come first.
  std::stable_sort(rows.begin(), rows.end(), [](const WorkRow& a, const WorkRow& b) {
    return a.positive_J - a.negative_J > b.positive_J - b.negative_J;
  });
  return h +
         "<p class=\"note\">Work of each segment's musculotendon force on the skeleton, P = −F·dl/dt integrated "
         "over the motion (trapezoidal, split where P changes sign); positive while the segment shortens under load. "
         "Also in muscle_work.csv.</p>\n" +
         figure(workChart(rows)) + "</section>\n";
}

std::vector<std::pair<double, double>> intervals(const nlohmann::json& j) {
  std::vector<std::pair<double, double>> out;
  if (!j.is_array()) return out;
  for (const auto& i : j)
    if (i.is_array() && i.size() == 2 && i[0].is_number() && i[1].is_number())
      out.push_back({i[0].get<double>(), i[1].get<double>()});
  return out;
}

std::string emgSection(const fs::path& dir, double t0, double t1) {
  const fs::path p = dir / result_files::kEmgCompare;
  if (!fs::exists(p)) return "";
  nlohmann::json j;
  try {
    std::ifstream f(p);
    j = nlohmann::json::parse(f);
  } catch (const std::exception& e) {
    throw ReportError(p.string() + ": " + e.what());
  }
  std::vector<IntervalRow> rows;
  for (const auto& [channel, c] : j.items()) {
    IntervalRow row;
    row.channel = channel;
    row.emg_on = intervals(c.value("emg_intervals", nlohmann::json()));
    row.model_on = intervals(c.value("model_intervals", nlohmann::json()));
    if (c.contains("agreement") && c["agreement"].is_number()) {
      std::ostringstream s;
      s << std::fixed << std::setprecision(0) << 100.0 * c["agreement"].get<double>() << " % agree";
      // Onset difference, model − EMG (s): the number a reader compares with the literature.
      if (c.contains("onset_diff_s") && c["onset_diff_s"].is_number())
        s << std::showpos << std::setprecision(2) << ", onset " << c["onset_diff_s"].get<double>() << " s";
      row.note = s.str();
    }
    rows.push_back(row);
  }
  return "<section id=\"emg\"><h2>EMG on/off against the model</h2>\n<p class=\"note\">From emg_compare.json "
         "(`girdle emg compare`): per channel, when the EMG is on (grey) and when the largest activation of its model "
         "segments is above the threshold (blue); under each name the fraction of frames on which they agree and the "
         "onset difference, model − EMG.</p>\n<div class=\"grid-plots\">" +
         figure(intervalChart(rows, t0, t1)) + "</div></section>\n";
}

// The 3-D view from view.json (written by `girdle solve` beside the tables), or a note.
std::string viewSection3d(const fs::path& dir) {
  const fs::path p = dir / result_files::kView;
  if (!fs::exists(p))
    return "<section id=\"view3d\"><h2>3-D view of the motion</h2>\n<p class=\"note\">No view.json in this folder (a "
           "solve with --no-report or of an older girdle): no 3-D view. <code>girdle view MOTION --results DIR --out "
           "view.html</code> draws one from the motion file and these tables.</p></section>\n";
  try {
    std::ifstream f(p);
    return viewSection(nlohmann::json::parse(f));
  } catch (const std::exception& e) {
    throw ReportError(p.string() + ": " + e.what());
  }
}

/// A reverse prosthesis' impingement (summary.json's variant.impingement, from impingement.csv):
/// frames at 0 mm clearance are frames where the humeral component touches the scapula.
std::string impingementSection(const nlohmann::json& summary) {
  if (!summary.contains("variant") || !summary["variant"].is_object() || !summary["variant"].contains("impingement"))
    return "";
  const nlohmann::json& imp = summary["variant"]["impingement"];
  const auto times = imp.value("impinged_times_s", std::vector<double>{});
  std::string h = "<section id=\"impingement\"><h2>Implant impingement</h2>\n<p class=\"note\">";
  if (times.empty()) {
    h += "The humeral component does not touch the scapula in any frame; smallest clearance " +
         plotNumber(imp.value("min_distance_mm", 0.0), 3) +
         " mm at t = " + plotNumber(imp.value("min_distance_time_s", 0.0), 3) + " s.";
  } else {
    h += "<span class=\"bad\">" + std::to_string(times.size()) + " of " + std::to_string(summary.value("frames", 0)) +
         " frames at 0 mm clearance</span>: the humeral cup or stem touches the scapular neck or the inferior glenoid "
         "pillar (the contact behind scapular notching), t = " +
         plotNumber(*std::min_element(times.begin(), times.end()), 3) + " to " +
         plotNumber(*std::max_element(times.begin(), times.end()), 3) + " s.";
  }
  return h + " Distances per frame and solid pair in impingement.csv (docs/variants.md).</p></section>\n";
}

/// "model quental2012, motion abduction" from summary.json's run record (older folders: none).
std::string runDescription(const nlohmann::json& summary) {
  if (!summary.contains("run") || !summary["run"].is_object()) return "";
  const nlohmann::json& r = summary["run"];
  std::string d = "model " + r.value("model", std::string("?")) + ", motion " + r.value("motion", std::string("?"));
  const std::string v = r.value("variant", std::string());
  return v.empty() ? d : d + ", variant " + v;
}

nlohmann::json readSummary(const fs::path& dir) {
  const fs::path p = need(dir, result_files::kSummary);
  try {
    std::ifstream f(p);
    return nlohmann::json::parse(f);
  } catch (const std::exception& e) {
    throw ReportError(p.string() + ": " + e.what());
  }
}

}  // namespace

std::string buildReport(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw ReportError("no such folder: " + dir.string());
  const nlohmann::json summary = readSummary(dir);
  const ResultTable act = readResultTable(need(dir, result_files::csv(result_files::kActivations)).string());
  const ResultTable force = readResultTable(need(dir, result_files::csv(result_files::kForces)).string());
  const ResultTable rn = readResultTable(need(dir, "reactions_N.csv").string());
  // reactions_BW.csv only when the solve knew the body mass (summary.json's body_weight_N).
  std::optional<ResultTable> rbw;
  if (!summary.contains("body_weight_N") || !summary["body_weight_N"].is_null())
    rbw = readResultTable(need(dir, "reactions_BW.csv").string());
  std::optional<ResultTable> frames;  // per-frame solver state and humeral elevation
  if (fs::exists(dir / result_files::csv(result_files::kFrames)))
    frames = readResultTable((dir / result_files::csv(result_files::kFrames)).string());
  const double t0 = act.time.empty() ? 0.0 : act.time.front(), t1 = act.time.empty() ? 1.0 : act.time.back();

  // The sections this folder has, in page order; the contents links are made from the same
  // list, so none points at a section that is not there. The shoulder's own sections (GH
  // stability, scapulothoracic contact, reserves) are left out for a model without a
  // shoulder (an OpenSim arm) instead of standing there empty.
  const bool shoulder = rn.find("GH_f").has_value();
  std::vector<std::pair<std::string, std::string>> sections;  // link text, HTML
  sections.push_back({"3-D view", viewSection3d(dir)});
  sections.push_back({"summary", summarySection(summary)});
  const std::string impingement = impingementSection(summary);
  if (!impingement.empty()) sections.push_back({"impingement", impingement});
  const Abscissa by_time{&act.time, "time (s)"};
  sections.push_back({"activations",
                      "<section id=\"activations\"><h2>Muscle activations</h2>\n<p class=\"note\">"
                      "Activation of each segment (0 = none, 1 = maximal), one plot per muscle.</p>\n" +
                          smallMultiples(act, summary, "activation (–)", true, by_time) + "</section>\n"});
  sections.push_back({"muscle forces",
                      "<section id=\"forces\"><h2>Muscle forces</h2>\n<p class=\"note\">Musculotendon "
                      "force of each segment (active + passive), one plot per muscle; scales differ "
                      "between plots.</p>\n" +
                          smallMultiples(force, summary, "force (N)", false, by_time) + "</section>\n"});
  // Against humeral elevation, when the motion has it (frames.csv of a shoulder model).
  if (frames && frames->find("humerus_elevation_deg") && frames->time.size() == act.time.size()) {
    const Abscissa by_elevation{&frames->columns[*frames->find("humerus_elevation_deg")], "humeral elevation (°)"};
    sections.push_back({"against elevation",
                        "<section id=\"elevation\"><h2>Activations and forces against humeral elevation</h2>\n<p "
                        "class=\"note\">The same curves over the thoracohumeral elevation angle of each frame, as the "
                        "paper plots them.</p>\n" +
                            smallMultiples(act, summary, "activation (–)", true, by_elevation) +
                            smallMultiples(force, summary, "force (N)", false, by_elevation) + "</section>\n"});
  }
  sections.push_back({"muscle work", workSection(summary)});
  sections.push_back({"joint reactions", reactionsSection(rbw ? *rbw : rn, rbw.has_value())});
  if (shoulder) {
    sections.push_back({"GH stability", glenoidSection(dir, summary)});
    sections.push_back({"scapulothoracic contact", scapulothoracicSection(rn)});
  }
  if (shoulder || fs::exists(dir / result_files::csv(result_files::kReserves)))
    sections.push_back({"reserves", reservesSection(dir, summary)});
  sections.push_back({"solver diagnostics", diagnosticsSection(frames)});
  const std::string emg = emgSection(dir, t0, t1);
  if (!emg.empty()) sections.push_back({"EMG", emg});

  const std::string run = runDescription(summary);
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>girdle report: "
    << escapeXml(run.empty() ? dir.filename().string() : run) << "</title>\n<style>" << kStyle
    << "</style>\n</head>\n<body>\n<h1>girdle solve report" << (run.empty() ? "" : ": " + escapeXml(run))
    << "</h1>\n<p class=\"note\">Folder <code>" << escapeXml(fs::absolute(dir).string()) << "</code>; "
    << act.time.size() << " frames, t = " << plotNumber(t0) << "–" << plotNumber(t1) << " s. Contents: ";
  for (std::size_t i = 0; i < sections.size(); ++i) {
    const std::string& html = sections[i].second;
    const auto id_at = html.find("id=\"") + 4;
    h << (i ? " · " : "") << "<a href=\"#" << html.substr(id_at, html.find('"', id_at) - id_at) << "\">"
      << sections[i].first << "</a>";
  }
  h << "</p>\n";
  for (const auto& [name, html] : sections) h << html;
  h << "</body>\n</html>\n";
  return h.str();
}

fs::path writeReport(const fs::path& dir) {
  const std::string html = buildReport(dir);
  const fs::path final_path = dir / result_files::kReport;
  // Same folder, so the rename is atomic on one file system; *.partial as for the solve's files.
  const fs::path tmp = dir / "report.html.partial";
  {
    std::ofstream f(tmp, std::ios::binary);
    f << html;
    f.close();
    if (!f) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw ReportError("cannot write " + tmp.string());
    }
  }
  std::error_code ec;
  fs::rename(tmp, final_path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw ReportError("cannot rename the report to " + final_path.string());
  }
  return final_path;
}

}  // namespace girdle::report
