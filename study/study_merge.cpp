#include "study/study_merge.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "study/motion_elevation.hpp"
#include "study/study_plan.hpp"
#include "study/text_table.hpp"

namespace girdle::study {

namespace fs = std::filesystem;

namespace {
std::string cell(const nlohmann::json& v) {
  if (v.is_number()) return formatValue(v.get<double>());
  if (v.is_null()) return "";
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}
}  // namespace

MergeCounts mergeStudy(const std::string& run_dir) {
  readManifest(run_dir);  // checks the subject table against its hash
  const std::vector<Subject> subjects = readSubjects(run_dir);
  const TextTable plan = readCsv((fs::path(run_dir) / "subjects.csv").string());
  const fs::path dir(run_dir), merged = dir / "merged";
  std::map<std::string, std::vector<double>> elevation;
  {
    std::ifstream f(dir / "motions.json");
    if (f) {
      const nlohmann::json motions = nlohmann::json::parse(f);
      for (const auto& [name, c] : motions.items()) elevation[name] = c.at("elevation_deg").get<std::vector<double>>();
    }
  }

  MergeCounts counts;
  std::vector<nlohmann::json> results(subjects.size());
  std::set<std::string> outputs, curves;
  for (std::size_t i = 0; i < subjects.size(); ++i) {
    const fs::path path = dir / "results" / (subjects[i].id + ".json");
    std::ifstream f(path);
    if (f) {
      try {
        results[i] = nlohmann::json::parse(f);
      } catch (const std::exception& e) {
        throw StudyError(path.string() + ": " + e.what());
      }
    } else {
      results[i] = {{"status", "missing"}, {"message", "no result (not run yet, or interrupted)"}};
    }
    const std::string st = results[i].value("status", "missing");
    ++counts.subjects;
    (st == "ok"           ? counts.ok
     : st == "acceptable" ? counts.acceptable
     : st == "infeasible" ? counts.infeasible
     : st == "timeout"    ? counts.timeout
     : st == "missing"    ? counts.missing
                          : counts.failed)++;
    if (results[i].contains("outputs"))
      for (const auto& [k, v] : results[i]["outputs"].items()) outputs.insert(k);
    if (results[i].contains("curves"))
      for (const auto& [k, v] : results[i]["curves"].items())
        if (k != "time") curves.insert(k);
  }

  TextTable table, curve_table, status;
  table.header = plan.header;
  table.header.push_back("status");
  table.header.push_back("message");
  table.header.insert(table.header.end(), outputs.begin(), outputs.end());
  curve_table.header = {"subject", "time", "elevation_deg"};
  curve_table.header.insert(curve_table.header.end(), curves.begin(), curves.end());
  // No timings in the merged tables (RUN/status.csv has them): a killed and resumed run merges
  // to the same bytes as an uninterrupted one.
  status.header = {"subject", "status", "exit_code", "message"};
  for (std::size_t i = 0; i < subjects.size(); ++i) {
    const nlohmann::json& r = results[i];
    std::vector<std::string> row = plan.rows[i];
    row.push_back(r.value("status", "missing"));
    row.push_back(r.value("message", ""));
    for (const auto& k : outputs)
      row.push_back(r.contains("outputs") && r["outputs"].contains(k) ? cell(r["outputs"][k]) : "");
    table.rows.push_back(std::move(row));
    status.rows.push_back({subjects[i].id, r.value("status", "missing"),
                           r.contains("exit_code") ? cell(r["exit_code"]) : "", r.value("message", "")});
    if (!r.contains("curves") || !r["curves"].contains("time")) continue;
    const nlohmann::json& c = r["curves"];
    const auto e = elevation.find(subjects[i].motion);
    for (std::size_t k = 0; k < c["time"].size(); ++k) {
      std::vector<std::string> crow = {subjects[i].id, cell(c["time"][k]),
                                       e != elevation.end() && k < e->second.size() ? formatValue(e->second[k]) : ""};
      for (const auto& name : curves) crow.push_back(c.contains(name) && k < c[name].size() ? cell(c[name][k]) : "");
      curve_table.rows.push_back(std::move(crow));
    }
  }
  fs::create_directories(merged);
  writeFileAtomically((merged / "subjects.csv").string(), toCsv(table));
  writeFileAtomically((merged / "curves.csv").string(), toCsv(curve_table));
  writeFileAtomically((merged / "status.csv").string(), toCsv(status));
  return counts;
}

}  // namespace girdle::study
