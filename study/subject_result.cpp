#include "study/subject_result.hpp"
#include "io/result_files.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "io/text.hpp"
#include "study/study_file.hpp"
#include "study/text_table.hpp"

namespace girdle::study {

namespace fs = std::filesystem;

namespace {

nlohmann::json readJson(const fs::path& path) {
  std::ifstream f(path);
  if (!f) throw StudyError("cannot read " + path.string());
  return nlohmann::json::parse(f);
}

/// A value of a table the solve wrote ("nan" where there is none).
double number(const std::string& text) {
  const auto v = parseNumber(text);
  if (!v) throw StudyError("'" + clipForMessage(text) + "' in a result table is not a number");
  return *v;
}

/// Column `name` of a TextTable as numbers.
std::vector<double> columnValues(const TextTable& t, int c) {
  std::vector<double> v;
  v.reserve(t.rows.size());
  for (const auto& r : t.rows) v.push_back(number(r[c]));
  return v;
}

double interpolate(const std::vector<double>& time, const std::vector<double>& y, double t) {
  for (std::size_t k = 1; k < time.size(); ++k)
    if (t <= time[k]) {
      const double s = (t - time[k - 1]) / (time[k] - time[k - 1]);
      return y[k - 1] + s * (y[k] - y[k - 1]);
    }
  return y.empty() ? NAN : y.back();
}

nlohmann::json numberOrNull(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

/// The last line of a log that says something: CLI11's closing hint ("Run with --help ...")
/// is skipped so that the message is the line naming the problem.
std::string lastLines(const fs::path& log, std::size_t max_chars) {
  std::ifstream f(log);
  std::string line, last;
  while (std::getline(f, line)) {
    while (!line.empty() && (line.back() == ' ' || line.back() == '\r')) line.pop_back();
    if (!line.empty() && line.rfind("Run with --help", 0) != 0) last = line;
  }
  if (last.size() > max_chars) last = last.substr(0, max_chars) + "...";
  return last;
}

}  // namespace

nlohmann::json reduceSolveOutput(const fs::path& dir, const std::vector<std::string>& curves,
                                 const ElevationCurve* elevation, const std::vector<double>& at_deg) {
  const nlohmann::json s = readJson(dir / result_files::kSummary);
  nlohmann::json out = nlohmann::json::object();
  const double bw = s.at("body_weight_N").get<double>();
  for (const char* key : {"min_gh_stability_margin", "max_gh_utilisation", "min_st_compression_N", "reserves_max",
                          "max_equation_residual", "objective", "iterations", "body_weight_N"})
    out[key] = s.contains(key) && s[key].is_number() ? s[key] : nlohmann::json(nullptr);
  for (const auto& [joint, pct] : s.at("peak_reaction_BW").items()) {
    out["peak_reaction_BW." + joint] = pct;
    out["peak_reaction_N." + joint] = pct.get<double>() * bw / 100.0;
  }
  for (const auto& [seg, f] : s.at("peak_muscle_force_N").items()) out["peak_force_N." + seg] = f;
  // A muscle's force is the sum of its segments' (the deltoid: DLTc + DLTa + DLTs), frame by frame.
  if (s.contains("segment_muscle") && fs::exists(dir / result_files::csv(result_files::kForces))) {
    const TextTable forces = readCsv((dir / result_files::csv(result_files::kForces)).string());
    std::map<std::string, std::vector<double>> total;
    for (const auto& [seg, muscle] : s["segment_muscle"].items()) {
      const int c = forces.column(seg);
      if (c < 0) continue;
      std::vector<double>& sum = total[muscle.get<std::string>()];
      sum.resize(forces.rows.size(), 0.0);
      for (std::size_t r = 0; r < forces.rows.size(); ++r) sum[r] += number(forces.rows[r][c]);
    }
    for (const auto& [muscle, sum] : total)
      out["peak_muscle_force_N." + muscle] =
          sum.empty() ? nlohmann::json(nullptr) : nlohmann::json(*std::max_element(sum.begin(), sum.end()));
  }

  // The curves, table by table (a table is read once however many of its columns are asked for).
  nlohmann::json c = nlohmann::json::object();
  std::map<std::string, TextTable> tables;
  for (const auto& curve : curves) {
    const std::string table = curve.substr(0, curve.find('.')), column = curve.substr(curve.find('.') + 1);
    if (!tables.count(table)) {
      const fs::path path = dir / (table + ".csv");
      if (!fs::exists(path)) {
        // gh_stability is absent without the stability constraints, reserves without reserves:
        // the curve is then empty for this subject rather than an error for the whole study.
        tables[table] = TextTable{};
        continue;
      }
      tables[table] = readCsv(path.string());
      if (!c.contains("time")) c["time"] = columnValues(tables[table], tables[table].column("time"));
    }
    const TextTable& t = tables[table];
    if (t.header.empty()) continue;
    std::vector<std::string> columns;
    if (column == "*") {
      for (const auto& h : t.header)
        if (h != "time") columns.push_back(h);
    } else if (t.column(column) >= 0) {
      columns.push_back(column);
    } else {
      throw StudyError("outputs.curves: " + curve + ": " + table + ".csv has no column '" + column + "'");
    }
    for (const auto& col : columns) {
      const std::vector<double> y = columnValues(t, t.column(col));
      nlohmann::json values = nlohmann::json::array();
      for (double v : y) values.push_back(numberOrNull(v));
      c[table + "." + col] = values;
      if (elevation)
        for (double e : at_deg) {
          const auto te = elevation->timeAt(e);
          out[table + "." + col + "@" + formatValue(e) + "deg"] =
              te ? numberOrNull(interpolate(columnValues(t, t.column("time")), y, *te)) : nlohmann::json(nullptr);
        }
    }
  }
  return {{"outputs", out}, {"curves", c}};
}

SubjectOutcome classifySolve(int exit_code, bool timed_out, double timeout_s, const fs::path& dir,
                             const fs::path& log) {
  SubjectOutcome o;
  o.exit_code = exit_code;
  if (timed_out) {
    o.status = "timeout";
    o.message = "no result after " + formatValue(timeout_s) + " s (killed)";
    return o;
  }
  if (exit_code == 0) {
    // A result on every frame; "acceptable" when Ipopt stopped at its acceptable level and
    // girdle's own checks (equations, bounds, rows, coupling) pass on every frame.
    o.status = "ok";
    if (fs::exists(dir / result_files::kSummary) &&
        readJson(dir / result_files::kSummary).value("status", "") == "acceptable") {
      o.status = "acceptable";
      o.message = "within tolerance at Ipopt's acceptable level (girdle's checks pass on every frame)";
    }
    return o;
  }
  // Exit code 3: the solve ran but did not succeed; summary.json says how.
  if (exit_code == 3 && fs::exists(dir / result_files::kSummary)) {
    const nlohmann::json s = readJson(dir / result_files::kSummary);
    const std::string st = s.value("status", "unknown");
    o.status = st.find("infeasible") != std::string::npos ? "infeasible" : "failed";
    o.message = "solver status " + st;
    // The physical reason, where the solve found one (optim/infeasibility.hpp).
    for (const auto& e : s.value("infeasibility", nlohmann::json::array()))
      o.message += "; " + std::to_string(e.value("frames", 0)) +
                   " frames infeasible (t = " + formatValue(e.value("first_time_s", 0.0)) + " to " +
                   formatValue(e.value("last_time_s", 0.0)) + " s): " + e.value("explanation", std::string());
    return o;
  }
  o.status = "failed";
  o.message =
      exit_code < 0 ? "killed by signal " + std::to_string(-exit_code) : "exit code " + std::to_string(exit_code);
  const std::string tail = lastLines(log, 300);
  if (!tail.empty()) o.message += ": " + tail;
  return o;
}

}  // namespace girdle::study
