#include "study/sensitivity.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "io/text.hpp"
#include "report/svg_plot.hpp"
#include "study/study_plan.hpp"
#include "study/text_table.hpp"

namespace girdle::study {

namespace fs = std::filesystem;

namespace {

/// `s` as a finite number into `v`; false for an empty, non-numeric or non-finite field.
bool finiteNumber(const std::string& s, double& v) {
  const auto x = parseNumber(s);
  if (!x || !std::isfinite(*x)) return false;
  v = *x;
  return true;
}

std::string fileStem(const std::string& output) {
  std::string s = output;
  for (char& c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) c = '_';
  return s;
}

/// The merged table's column of each input; throws StudyError for a missing one.
std::vector<int> inputColumns(const TextTable& t, const std::vector<std::string>& inputs, const fs::path& merged) {
  std::vector<int> in_cols;
  for (const auto& k : inputs) {
    if (t.column(k) < 0) throw StudyError(merged.string() + " has no input column '" + k + "'");
    in_cols.push_back(t.column(k));
  }
  return in_cols;
}

/// The output columns: OUTPUT itself (elevation NaN), or OUTPUT@Edeg for each elevation E.
std::vector<std::pair<int, double>> outputColumns(const TextTable& t, const std::string& output,
                                                  const fs::path& merged) {
  std::vector<std::pair<int, double>> out_cols;
  for (std::size_t c = 0; c < t.header.size(); ++c) {
    const std::string& h = t.header[c];
    if (h == output)
      out_cols.emplace_back(static_cast<int>(c), NAN);
    else if (h.rfind(output + "@", 0) == 0 && h.size() > output.size() + 4 && h.substr(h.size() - 3) == "deg")
      out_cols.emplace_back(static_cast<int>(c), std::stod(h.substr(output.size() + 1)));
  }
  if (out_cols.empty())
    throw StudyError(merged.string() + " has no output '" + output + "' (nor " + output +
                     "@Edeg columns; ask for the curve at elevations with outputs.at_elevation_deg)");
  return out_cols;
}

/// The regression of column `col` on the inputs over the subjects with a result and numbers.
Regression regressColumn(const TextTable& t, int col, const std::vector<int>& in_cols) {
  const int status_col = t.column("status");
  std::vector<std::vector<double>> xs;
  std::vector<double> ys;
  for (const auto& row : t.rows) {
    if (row[status_col] != "ok" && row[status_col] != "acceptable") continue;  // the subjects with a result
    double y = 0.0;
    std::vector<double> x(in_cols.size());
    bool ok = finiteNumber(row[col], y);
    for (std::size_t j = 0; j < in_cols.size() && ok; ++j) ok = finiteNumber(row[in_cols[j]], x[j]);
    if (ok) xs.push_back(x), ys.push_back(y);
  }
  Eigen::MatrixXd x(static_cast<Eigen::Index>(xs.size()), static_cast<Eigen::Index>(in_cols.size()));
  Eigen::VectorXd y(static_cast<Eigen::Index>(ys.size()));
  for (std::size_t i = 0; i < xs.size(); ++i) {
    y[static_cast<Eigen::Index>(i)] = ys[i];
    for (std::size_t j = 0; j < in_cols.size(); ++j)
      x(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = xs[i][j];
  }
  try {
    return linearRegression(x, y);
  } catch (const std::invalid_argument& e) {
    throw StudyError(t.header[col] + ": " + e.what());
  }
}

/// STEM.json and STEM.csv: every regression, one CSV row per input.
void writeRegressions(const fs::path& dir, const std::string& stem, const std::string& output, const Sensitivity& s) {
  const std::vector<std::string>& inputs = s.inputs;
  nlohmann::json j;
  j["output"] = output;
  j["inputs"] = inputs;
  TextTable csv;
  csv.header = {"output",      "elevation_deg", "n",        "r2",       "adjusted_r2", "input",
                "coefficient", "standardised",  "ci95_low", "ci95_high"};
  for (const auto& r : s.rows) {
    nlohmann::json jr = {{"column", r.output},
                         {"n", r.regression.n},
                         {"r2", r.regression.r2},
                         {"adjusted_r2", r.regression.adjusted_r2},
                         {"intercept", r.regression.intercept}};
    jr["elevation_deg"] = std::isfinite(r.elevation_deg) ? nlohmann::json(r.elevation_deg) : nlohmann::json(nullptr);
    for (std::size_t k = 0; k < inputs.size(); ++k) {
      jr["coefficients"][inputs[k]] = {{"coefficient", r.regression.coefficient[k]},
                                       {"standardised", r.regression.standardised[k]},
                                       {"ci95", {r.regression.ci_low[k], r.regression.ci_high[k]}}};
      csv.rows.push_back({r.output, std::isfinite(r.elevation_deg) ? formatValue(r.elevation_deg) : "",
                          std::to_string(r.regression.n), formatValue(r.regression.r2),
                          formatValue(r.regression.adjusted_r2), inputs[k], formatValue(r.regression.coefficient[k]),
                          formatValue(r.regression.standardised[k]), formatValue(r.regression.ci_low[k]),
                          formatValue(r.regression.ci_high[k])});
    }
    j["regressions"].push_back(jr);
  }
  writeFileAtomically((dir / (stem + ".json")).string(), j.dump(2) + "\n");
  writeFileAtomically((dir / (stem + ".csv")).string(), toCsv(csv));
}

/// The standardised coefficients along the elevation with their 95 % intervals, as a
/// stand-alone SVG (the rows are at two or more elevations).
std::string sensitivityPlot(const std::string& output, const Sensitivity& s) {
  const std::vector<std::string>& inputs = s.inputs;
  std::vector<report::Series> series;
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    report::Series mid{inputs[k], {}, {}, report::paletteColour(static_cast<int>(k)), false};
    // The interval as one dashed series: the lower bounds, a NaN break, the upper bounds.
    report::Series band{inputs[k] + " 95% CI", {}, {}, mid.colour, true};
    for (const auto& r : s.rows) {
      mid.x.push_back(r.elevation_deg), mid.y.push_back(r.regression.standardised[k]);
      band.x.push_back(r.elevation_deg), band.y.push_back(r.regression.ci_low[k]);
    }
    band.x.push_back(NAN), band.y.push_back(NAN);
    for (const auto& r : s.rows) band.x.push_back(r.elevation_deg), band.y.push_back(r.regression.ci_high[k]);
    series.push_back(mid), series.push_back(band);
  }
  report::PlotOptions po;
  double r2_lo = 1.0, r2_hi = 0.0;
  for (const auto& r : s.rows) r2_lo = std::min(r2_lo, r.regression.r2), r2_hi = std::max(r2_hi, r.regression.r2);
  po.title = "Sensitivity of " + output + " (R² " + formatValue(std::round(r2_lo * 100) / 100) +
             (r2_hi - r2_lo >= 0.005 ? "–" + formatValue(std::round(r2_hi * 100) / 100) : std::string()) + ")";
  po.x_label = "humeral elevation (deg)";
  po.y_label = "standardised coefficient";
  po.width = 640, po.height = 420;
  // A file of its own needs the styles the HTML report otherwise supplies.
  std::string svg = report::linePlot(po, series);
  const auto head_end = svg.find('>') + 1;
  svg.insert(head_end,
             "\n<style>.ttl{font:bold 12px sans-serif}.tk{font:10px sans-serif;fill:#444}"
             ".lbl{font:11px sans-serif}.leg{font:10px sans-serif}.grid{stroke:#e6e6e6}"
             ".frame{fill:none;stroke:#555}</style>");
  return svg;
}

/// The report: one self-contained page with the plot and the table, readable offline.
std::string sensitivityPage(const std::string& run_dir, const std::string& output, const Sensitivity& s,
                            const std::string& plot) {
  const std::vector<std::string>& inputs = s.inputs;
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>girdle study sensitivity: "
    << report::escapeXml(output) << "</title>\n<style>body{font:14px sans-serif;margin:24px;max-width:1100px}"
    << "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:3px 8px}td.num{text-align:right}"
    << ".ttl{font:bold 12px sans-serif}.tk{font:10px sans-serif;fill:#444}.lbl{font:11px sans-serif}"
    << ".leg{font:10px sans-serif}.grid{stroke:#e6e6e6}.frame{fill:none;stroke:#555}</style>\n</head>\n<body>\n"
    << "<h1>Sensitivity of " << report::escapeXml(output) << "</h1>\n<p>Multiple linear regression on the sampled "
    << "inputs of the ok subjects of " << report::escapeXml(std::filesystem::absolute(run_dir).string())
    << "; standardised coefficients (β · sd(input) / sd(output)) and R², as in seed 002's Fig. 5.</p>\n";
  if (!plot.empty()) h << "<figure>" << plot << "</figure>\n";
  h << "<table>\n<tr><th>output</th><th>n</th><th>R²</th>";
  for (const auto& in : inputs) h << "<th>" << report::escapeXml(in) << "</th>";
  h << "</tr>\n";
  for (const auto& r : s.rows) {
    h << "<tr><td>" << report::escapeXml(r.output) << "</td><td class=\"num\">" << r.regression.n
      << "</td><td class=\"num\">" << report::plotNumber(r.regression.r2, 3) << "</td>";
    for (std::size_t k = 0; k < inputs.size(); ++k)
      h << "<td class=\"num\">" << report::plotNumber(r.regression.standardised[k], 3) << "</td>";
    h << "</tr>\n";
  }
  h << "</table>\n</body>\n</html>\n";
  return h.str();
}

}  // namespace

Sensitivity studySensitivity(const std::string& run_dir, const std::string& output, std::vector<std::string> inputs) {
  const nlohmann::json manifest = readManifest(run_dir);
  const fs::path merged = fs::path(run_dir) / "merged" / "subjects.csv";
  if (!fs::exists(merged))
    throw StudyError(run_dir + ": no merged/subjects.csv; run `girdle study merge " + run_dir + "` first");
  const TextTable t = readCsv(merged.string());
  if (inputs.empty()) inputs = manifest.value("inputs", std::vector<std::string>{});
  if (inputs.empty()) throw StudyError("the study samples no inputs; name them with --inputs KEY,...");
  const std::vector<int> in_cols = inputColumns(t, inputs, merged);
  const std::vector<std::pair<int, double>> out_cols = outputColumns(t, output, merged);

  Sensitivity s;
  s.inputs = inputs;
  for (const auto& [col, elevation] : out_cols)
    s.rows.push_back({t.header[col], elevation, regressColumn(t, col, in_cols)});
  std::sort(s.rows.begin(), s.rows.end(),
            [](const SensitivityRow& a, const SensitivityRow& b) { return a.elevation_deg < b.elevation_deg; });

  const fs::path dir = fs::path(run_dir) / "sensitivity";
  fs::create_directories(dir);
  const std::string stem = fileStem(output);
  writeRegressions(dir, stem, output, s);
  s.files = {(dir / (stem + ".json")).string(), (dir / (stem + ".csv")).string()};
  std::string plot;  // the SVG, also embedded in the HTML page
  if (s.rows.size() >= 2 && std::isfinite(s.rows.front().elevation_deg)) {
    plot = sensitivityPlot(output, s);
    writeFileAtomically((dir / (stem + ".svg")).string(), plot + "\n");
    s.files.push_back((dir / (stem + ".svg")).string());
  }
  writeFileAtomically((dir / (stem + ".html")).string(), sensitivityPage(run_dir, output, s, plot));
  s.files.push_back((dir / (stem + ".html")).string());
  return s;
}

}  // namespace girdle::study
