#include "report/predicted_load.hpp"
#include "io/result_files.hpp"

#include <algorithm>
#include <cmath>

#include "report/result_tables.hpp"

namespace girdle::report {

namespace {

const std::vector<double>& column(const ResultTable& t, const std::string& label) {
  const auto c = t.find(label);
  if (!c) throw ReportError(t.path + ": no column '" + label + "'");
  return t.columns[*c];
}

void requireSameFrames(const ResultTable& a, const ResultTable& b) {
  bool same = a.time.size() == b.time.size();
  for (std::size_t i = 0; same && i < a.time.size(); ++i) same = std::abs(a.time[i] - b.time[i]) <= 1e-9;
  if (!same)
    throw ReportError(b.path + ": its frames (" + std::to_string(b.time.size()) + ") differ from those of " + a.path +
                      " (" + std::to_string(a.time.size()) + ")");
}

}  // namespace

PredictedJointLoad readPredictedJointLoad(const std::filesystem::path& dir, const std::string& joint) {
  if (!std::filesystem::is_directory(dir)) throw ReportError("no result folder " + dir.string());
  const auto need = [&](const std::string& name) {
    const std::filesystem::path f = dir / name;
    if (!std::filesystem::exists(f)) throw ReportError("missing " + f.string() + " (written by girdle solve)");
    return readResultTable(f.string());
  };
  const ResultTable reactions = need(result_files::csv(result_files::kReactionsN));
  PredictedJointLoad out;
  for (const std::string& label : reactions.labels) {
    // A joint is there when all four of its columns are.
    if (label.size() < 3 || label.compare(label.size() - 2, 2, "_f") != 0) continue;
    const std::string j = label.substr(0, label.size() - 2);
    if (reactions.find(j + "_fx") && reactions.find(j + "_fy") && reactions.find(j + "_fz")) out.joints.push_back(j);
  }
  if (std::find(out.joints.begin(), out.joints.end(), joint) == out.joints.end()) {
    std::string list;
    for (const auto& j : out.joints) list += (list.empty() ? "" : ", ") + j;
    throw ReportError("unknown joint '" + joint + "': " + reactions.path + " has " + (list.empty() ? "none" : list));
  }
  PredictedLoad& p = out.predicted;
  p.load.time_s = reactions.time;
  p.load.F_N = column(reactions, joint + "_f");

  const ResultTable frames = need(result_files::csv(result_files::kFrames));
  requireSameFrames(reactions, frames);
  const auto& ok = column(frames, "ok");
  const auto& within = column(frames, "within_tolerance");
  for (std::size_t i = 0; i < ok.size(); ++i) p.kept.push_back(!(ok[i] == 0.0 && within[i] == 0.0));
  if (frames.find("humerus_elevation_deg")) p.elevation_deg = column(frames, "humerus_elevation_deg");

  const std::filesystem::path gh = dir / result_files::csv(result_files::kGhStability);
  if (joint == "GH" && std::filesystem::exists(gh)) {
    const ResultTable g = readResultTable(gh.string());
    requireSameFrames(reactions, g);
    p.load.Fx_N = column(g, "glenoid_Fx_anterior_N");
    p.load.Fy_N = column(g, "glenoid_Fy_superior_N");
    p.load.Fz_N = column(g, "glenoid_Fz_lateral_N");
    out.components_source = "gh_stability.csv (glenoid frame: X anterior, Y superior, Z lateral)";
  }
  return out;
}

}  // namespace girdle::report
