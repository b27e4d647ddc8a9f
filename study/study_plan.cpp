#include "study/study_plan.hpp"
#include "io/result_files.hpp"

#include <algorithm>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>

#include "io/builtin_models.hpp"
#include "study/motion_elevation.hpp"
#include "study/sampling.hpp"
#include "study/sha256.hpp"
#include "variants/variant_spec.hpp"

namespace girdle::study {

namespace fs = std::filesystem;

std::vector<Subject> planSubjects(const StudySpec& spec) {
  std::vector<Subject> out;
  const std::size_t variants = spec.variants.empty() ? static_cast<std::size_t>(spec.count) : spec.variants.size();
  const std::size_t width = std::max<std::size_t>(4, std::to_string(variants).size());
  std::vector<std::vector<double>> samples;
  if (spec.variants.empty()) samples = sampleInputs(spec.inputs, spec.method, spec.count, spec.seed);
  for (std::size_t i = 0; i < variants; ++i) {
    std::string number = std::to_string(i + 1);
    number.insert(0, width - number.size(), '0');
    Subject base;
    base.settings = spec.settings;
    if (spec.variants.empty()) {
      base.id = "s" + number;
      for (std::size_t j = 0; j < spec.inputs.size(); ++j)
        base.settings.emplace_back(spec.inputs[j].key, formatValue(samples[i][j]));
    } else {
      const Variant& v = spec.variants[i];
      base.id = v.id.empty() ? "v" + number : v.id;
      base.variant = base.id;
      for (const auto& s : v.settings) {
        // A subject's own value replaces the common one.
        bool replaced = false;
        for (auto& common : base.settings)
          if (common.first == s.first) common.second = s.second, replaced = true;
        if (!replaced) base.settings.push_back(s);
      }
    }
    for (std::size_t m = 0; m < spec.motions.size(); ++m) {
      Subject s = base;
      s.motion = spec.motions[m];
      if (spec.motions.size() > 1) s.id += "-m" + std::to_string(m + 1);
      out.push_back(std::move(s));
    }
  }
  return out;
}

TextTable subjectTable(const std::vector<Subject>& subjects) {
  TextTable t;
  t.header = {"subject", "motion", "variant"};
  for (const auto& s : subjects)
    for (const auto& [key, value] : s.settings)
      if (t.column(key) < 0) t.header.push_back(key);
  for (const auto& s : subjects) {
    std::vector<std::string> row(t.header.size());
    row[0] = s.id, row[1] = s.motion, row[2] = s.variant;
    for (const auto& [key, value] : s.settings) row[t.column(key)] = value;
    t.rows.push_back(std::move(row));
  }
  return t;
}

std::vector<Subject> subjectsFromTable(const TextTable& t, const std::string& source) {
  if (t.header.size() < 3 || t.header[0] != "subject" || t.header[1] != "motion" || t.header[2] != "variant")
    throw StudyError(source + ": not a subject table (its header must start with subject,motion,variant)");
  std::vector<Subject> out;
  std::set<std::string> ids;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    Subject s;
    s.id = t.rows[r][0], s.motion = t.rows[r][1], s.variant = t.rows[r][2];
    if (s.id.empty() || !ids.insert(s.id).second)
      throw StudyError(source + " line " + std::to_string(r + 2) + ": subject '" + s.id + "' is empty or repeated");
    for (std::size_t c = 3; c < t.header.size(); ++c)
      if (!t.rows[r][c].empty()) s.settings.emplace_back(t.header[c], t.rows[r][c]);
    out.push_back(std::move(s));
  }
  return out;
}

namespace {

std::string modelHash(const std::string& model) {
  if (const auto text = builtinModelText(model)) return sha256Hex(*text);
  return sha256OfFile(model);
}

std::string utcNow() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

/// f(), with an error about the model or a motion the study names located in the study file.
template <class F>
auto inStudy(const StudySpec& spec, const std::string& what, F&& f) {
  try {
    return f();
  } catch (const StudyError&) {
    throw;
  } catch (const std::exception& e) {
    throw StudyError(spec.source + ": " + what + ": " + e.what());
  }
}

/// The columns of the curves whose names come from the model: segments in the muscle tables,
/// joints in the reaction tables (a misspelt one would give every subject an empty curve).
void checkCurveColumns(const StudySpec& spec) {
  const MusculoskeletalModel model =
      inStudy(spec, "model " + spec.model, [&] { return loadMusculoskeletalModel(spec.model); });
  namespace rf = result_files;
  static const std::vector<std::string> kMuscleTables = {rf::kActivations,   rf::kForces,        rf::kForcesActive,
                                                         rf::kForcesPassive, rf::kMuscleLengths, rf::kMuscleVelocities};
  static const std::vector<std::string> kReactionSuffixes = {"_fx", "_fy", "_fz", "_f"};
  for (const std::string& curve : spec.curves) {
    const std::string table = curve.substr(0, curve.find('.')), column = curve.substr(curve.find('.') + 1);
    std::vector<std::string> known;
    if (std::find(kMuscleTables.begin(), kMuscleTables.end(), table) != kMuscleTables.end()) {
      for (const MuscleSegment& m : model.segments()) known.push_back(m.name);
    } else if (table == rf::kReactionsN || table == rf::kReactionsBW) {
      for (const auto& c : model.skeleton().constraints())
        for (const std::string& suffix : kReactionSuffixes) known.push_back(c->name() + suffix);
    } else {
      continue;  // columns fixed by girdle itself
    }
    if (std::find(known.begin(), known.end(), column) == known.end())
      throw StudyError(spec.source + ": outputs.curves: '" + curve + "': the model " + spec.model + " gives table " +
                       table + " no column '" + column + "' (" + std::to_string(known.size()) + " columns, e.g. " +
                       (known.empty() ? std::string("none") : known.front()) + ")");
  }
}

}  // namespace

void writePlan(const StudySpec& spec, const std::string& run_dir, const std::string& girdle_version) {
  const fs::path dir(run_dir);
  if (fs::exists(dir / "manifest.json"))
    throw StudyError(run_dir + " already holds a plan (manifest.json); plan into a new folder");
  // Everything that can fail is checked before the folder is written, including every
  // subject's variant keys and values (a misspelt key or an out-of-range value would otherwise
  // fail every subject at `study run`).
  const std::vector<Subject> subjects = planSubjects(spec);
  for (const Subject& s : subjects) {
    variants::VariantSpec v;
    for (const auto& [key, value] : s.settings) {
      if (key.rfind("--", 0) == 0) continue;  // an option of girdle solve
      try {
        variants::setVariantAssignment(v, key + "=" + value);
      } catch (const variants::VariantError& e) {
        throw StudyError(spec.source + ": subject " + s.id + ": " + e.what());
      }
    }
  }
  checkCurveColumns(spec);
  nlohmann::json motions = nlohmann::json::object();
  for (const auto& m : spec.motions) {
    const auto curve = inStudy(spec, "motion " + m, [&] { return humeralElevation(spec.model, m); });
    if (!curve) {
      if (!spec.at_elevation_deg.empty())
        throw StudyError(spec.source + ": outputs.at_elevation_deg: the model " + spec.model +
                         " has no humerus whose elevation could be computed for motion " + m);
      continue;
    }
    for (double e : spec.at_elevation_deg)
      if (!curve->timeAt(e))
        throw StudyError(spec.source + ": outputs.at_elevation_deg: motion " + m + " never reaches " + formatValue(e) +
                         "° of humeral elevation");
    motions[m] = {{"time_s", curve->time_s}, {"elevation_deg", curve->elevation_deg}};
  }
  fs::create_directories(dir);
  fs::copy_file(spec.source, dir / "study.yaml", fs::copy_options::overwrite_existing);
  const std::string table = toCsv(subjectTable(subjects));
  writeFileAtomically((dir / "subjects.csv").string(), table);
  writeFileAtomically((dir / "motions.json").string(), motions.dump(1) + "\n");

  nlohmann::json j;
  j["study"] = spec.name;
  j["girdle_version"] = girdle_version;
  j["created_utc"] = utcNow();
  j["model"] = spec.model;
  j["motions"] = spec.motions;
  j["subjects"] = subjects.size();
  if (spec.variants.empty()) {
    j["sampling"] = {{"method", toString(spec.method)}, {"count", spec.count}, {"seed", spec.seed}};
    for (const auto& in : spec.inputs) j["inputs"].push_back(in.key);
  } else {
    j["sampling"] = nullptr;
    j["inputs"] = nlohmann::json::array();
  }
  j["curves"] = spec.curves;
  j["at_elevation_deg"] = spec.at_elevation_deg;
  j["timeout_s"] = spec.timeout_s;
  j["sha256"]["study_file"] = sha256OfFile(spec.source);
  j["sha256"]["model"] = modelHash(spec.model);
  for (const auto& m : spec.motions)
    if (m != "abduction") j["sha256"]["motion:" + m] = sha256OfFile(m);
  j["sha256"]["subjects_csv"] = sha256Hex(table);
  writeFileAtomically((dir / "manifest.json").string(), j.dump(2) + "\n");
}

nlohmann::json readManifest(const std::string& run_dir) {
  const fs::path path = fs::path(run_dir) / "manifest.json";
  std::ifstream f(path);
  if (!f)
    throw StudyError(run_dir + " is not a study run folder (no manifest.json; make one with `girdle study plan`)");
  nlohmann::json j;
  try {
    f >> j;
  } catch (const std::exception& e) {
    throw StudyError(path.string() + ": " + e.what());
  }
  const std::string table = (fs::path(run_dir) / "subjects.csv").string();
  if (sha256OfFile(table) != j["sha256"]["subjects_csv"].get<std::string>())
    throw StudyError(table + " has changed since it was planned (its SHA-256 differs from manifest.json)");
  return j;
}

std::vector<Subject> readSubjects(const std::string& run_dir) {
  const std::string path = (fs::path(run_dir) / "subjects.csv").string();
  return subjectsFromTable(readCsv(path), path);
}

}  // namespace girdle::study
