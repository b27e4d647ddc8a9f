#include "study/study_file.hpp"
#include "io/result_files.hpp"
#include "io/text_file.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace girdle::study {

const char* toString(SamplingMethod m) { return m == SamplingMethod::kMonteCarlo ? "monte-carlo" : "latin-hypercube"; }

namespace {

int lineOf(const YAML::Node& n) { return n.Mark().is_null() ? 0 : n.Mark().line + 1; }

class Reader {
 public:
  Reader(std::string source, std::string base_dir) : source_(std::move(source)), base_(std::move(base_dir)) {}

  [[noreturn]] void fail(int line, const std::string& key, const std::string& problem) const {
    std::string where = source_;
    if (line > 0) where += " line " + std::to_string(line);
    throw StudyError(where + ": key '" + key + "': " + problem);
  }

  void onlyKeys(const YAML::Node& map, const std::string& path, const std::vector<std::string>& allowed) const {
    for (const auto& kv : map) {
      const std::string k = kv.first.as<std::string>();
      if (std::find(allowed.begin(), allowed.end(), k) == allowed.end()) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(lineOf(kv.first), path.empty() ? k : path + "." + k, "unknown key (expected one of: " + list + ")");
      }
    }
  }

  std::string scalar(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(lineOf(n), key, "must be a single value");
    return n.Scalar();
  }

  double number(const YAML::Node& n, const std::string& key) const {
    const std::string s = scalar(n, key);
    double v = 0.0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v))
      fail(lineOf(n), key, "must be a finite number, got '" + s + "'");
    return v;
  }

  /// A setting's value as text: a scalar, or a list joined with commas (--disable: [SUPR, INFR]).
  std::string settingValue(const YAML::Node& n, const std::string& key) const {
    if (n.IsSequence()) {
      std::string joined;
      for (const auto& item : n) joined += (joined.empty() ? "" : ",") + scalar(item, key);
      return joined;
    }
    const std::string v = scalar(n, key);
    if (v.empty()) fail(lineOf(n), key, "has no value");
    return v;
  }

  std::vector<Setting> settings(const YAML::Node& map, const std::string& path,
                                std::set<std::string> reserved = {}) const {
    if (!map.IsMap()) fail(lineOf(map), path, "must be a mapping of KEY: VALUE");
    std::vector<Setting> out;
    for (const auto& kv : map) {
      const std::string k = kv.first.as<std::string>();
      if (reserved.count(k)) continue;
      checkKey(kv.first, k);
      out.emplace_back(k, settingValue(kv.second, path + "." + k));
    }
    return out;
  }

  void checkKey(const YAML::Node& node, const std::string& k) const {
    // Keys end up on a command line and as CSV column names.
    const bool ok = !k.empty() && std::all_of(k.begin(), k.end(), [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
    });
    if (!ok || k == "subject" || k == "motion" || k == "variant")
      fail(lineOf(node), k, "a setting key is letters, digits, '_', '-' and '.' and not subject/motion/variant");
  }

  std::string resolvePath(const std::string& p) const {
    std::filesystem::path path(p);
    if (path.is_relative() && !base_.empty()) path = std::filesystem::path(base_) / path;
    return std::filesystem::absolute(path).lexically_normal().string();
  }

  Distribution distribution(const YAML::Node& n, const std::string& key) const {
    if (!n.IsMap() || n.size() != 1)
      fail(lineOf(n), key,
           "must be one of {uniform: [MIN, MAX]}, {normal: {mean: M, sd: S}}, "
           "{truncated_normal: {mean: M, sd: S, min: A, max: B}}");
    const auto kv = *n.begin();
    const std::string kind = kv.first.as<std::string>();
    const YAML::Node& v = kv.second;
    Distribution d;
    if (kind == "uniform") {
      if (!v.IsSequence() || v.size() != 2) fail(lineOf(v), key + ".uniform", "must be [MIN, MAX]");
      d.kind = Distribution::Kind::kUniform;
      d.min = number(v[0], key + ".uniform");
      d.max = number(v[1], key + ".uniform");
      if (!(d.min < d.max)) fail(lineOf(v), key + ".uniform", "MIN must be below MAX");
    } else if (kind == "normal" || kind == "truncated_normal") {
      const bool trunc = kind == "truncated_normal";
      const std::string p = key + "." + kind;
      if (!v.IsMap()) fail(lineOf(v), p, "must be a mapping");
      onlyKeys(v, p,
               trunc ? std::vector<std::string>{"mean", "sd", "min", "max"} : std::vector<std::string>{"mean", "sd"});
      for (const char* f : {"mean", "sd"})
        if (!v[f]) fail(lineOf(v), p + "." + f, "is missing");
      d.kind = trunc ? Distribution::Kind::kTruncatedNormal : Distribution::Kind::kNormal;
      d.mean = number(v["mean"], p + ".mean");
      d.sd = number(v["sd"], p + ".sd");
      if (!(d.sd > 0.0)) fail(lineOf(v["sd"]), p + ".sd", "must be > 0");
      if (trunc) {
        for (const char* f : {"min", "max"})
          if (!v[f]) fail(lineOf(v), p + "." + f, "is missing");
        d.min = number(v["min"], p + ".min");
        d.max = number(v["max"], p + ".max");
        if (!(d.min < d.max)) fail(lineOf(v["min"]), p, "min must be below max");
      }
    } else {
      fail(lineOf(kv.first), key + "." + kind, "unknown distribution (uniform, normal or truncated_normal)");
    }
    return d;
  }

  /// The subjects list: one variant per entry, {} or {id: ...} the base model as it is.
  void readSubjects(const YAML::Node& list, StudySpec& s) const {
    if (!list.IsSequence() || list.size() == 0) fail(lineOf(list), "subjects", "must be a non-empty list");
    std::set<std::string> ids;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string key = "subjects[" + std::to_string(i) + "]";
      Variant v;
      if (list[i].IsMap() && list[i]["id"]) {
        v.id = scalar(list[i]["id"], key + ".id");
        checkKey(list[i]["id"], v.id);
        if (!ids.insert(v.id).second) fail(lineOf(list[i]["id"]), key + ".id", "'" + v.id + "' is used twice");
      }
      if (list[i].IsMap() && list[i].size() == (v.id.empty() ? 0u : 1u)) {
        // {} or {id: intact}: the base model as it is.
      } else {
        v.settings = settings(list[i], key, {"id"});
      }
      s.variants.push_back(std::move(v));
    }
  }

  /// The sampling method, count and seed, and the sampled inputs' distributions.
  void readSampling(const YAML::Node& root, StudySpec& s) const {
    if (!root["sampling"])
      fail(lineOf(root["inputs"]), "sampling", "sampled inputs need sampling: {method:, count:, seed:}");
    if (!root["inputs"]) fail(lineOf(root["sampling"]), "inputs", "sampling needs inputs: {KEY: DISTRIBUTION, ...}");
    const YAML::Node sm = root["sampling"];
    if (!sm.IsMap()) fail(lineOf(sm), "sampling", "must be a mapping {method:, count:, seed:}");
    onlyKeys(sm, "sampling", {"method", "count", "seed"});
    for (const char* f : {"count", "seed"})
      if (!sm[f]) fail(lineOf(sm), std::string("sampling.") + f, "is missing");
    if (sm["method"]) {
      const std::string m = scalar(sm["method"], "sampling.method");
      if (m == "latin-hypercube" || m == "latin_hypercube" || m == "lhs")
        s.method = SamplingMethod::kLatinHypercube;
      else if (m == "monte-carlo" || m == "monte_carlo")
        s.method = SamplingMethod::kMonteCarlo;
      else
        fail(lineOf(sm["method"]), "sampling.method", "'" + m + "': expected latin-hypercube or monte-carlo");
    }
    const double count = number(sm["count"], "sampling.count");
    // 10^6 subjects plan in about 1 GB and 9 s; 10^7 took 10 GB (issue 18). A larger
    // population is several studies with different seeds.
    if (count < 1 || count > 1e6 || count != std::floor(count))
      fail(lineOf(sm["count"]), "sampling.count",
           "must be a whole number from 1 to 10^6 (for more subjects, plan several studies with different seeds)");
    s.count = static_cast<int>(count);
    const std::string seed = scalar(sm["seed"], "sampling.seed");
    const auto [end, ec] = std::from_chars(seed.data(), seed.data() + seed.size(), s.seed);
    if (ec != std::errc() || end != seed.data() + seed.size())
      fail(lineOf(sm["seed"]), "sampling.seed", "must be a whole number >= 0, got '" + seed + "'");
    const YAML::Node in = root["inputs"];
    if (!in.IsMap() || in.size() == 0) fail(lineOf(in), "inputs", "must be a non-empty mapping KEY: DISTRIBUTION");
    for (const auto& kv : in) {
      const std::string k = kv.first.as<std::string>();
      checkKey(kv.first, k);
      for (const auto& fixed : s.settings)
        if (fixed.first == k) fail(lineOf(kv.first), "inputs." + k, "is also in settings");
      s.inputs.push_back({k, distribution(kv.second, "inputs." + k), lineOf(kv.first)});
    }
  }

  StudySpec read(const YAML::Node& root) const {
    if (!root.IsMap()) fail(1, "(top level)", "a study file is a mapping (name:, model:, motion:, ...)");
    onlyKeys(root, "",
             {"name", "model", "motion", "settings", "subjects", "sampling", "inputs", "outputs", "timeout_s"});
    StudySpec s;
    s.source = source_;
    if (root["name"]) s.name = scalar(root["name"], "name");
    if (root["model"]) {
      s.model = scalar(root["model"], "model");
      // A built-in name has no path separator or extension; anything else is a file.
      if (s.model.find('/') != std::string::npos || s.model.find('.') != std::string::npos)
        s.model = resolvePath(s.model);
    }
    if (const YAML::Node m = root["motion"]) {
      s.motions.clear();
      const auto add = [&](const YAML::Node& n) {
        const std::string v = scalar(n, "motion");
        s.motions.push_back(v == "abduction" ? v : resolvePath(v));
      };
      if (m.IsSequence()) {
        for (const auto& item : m) add(item);
        if (s.motions.empty()) fail(lineOf(m), "motion", "the list is empty");
      } else {
        add(m);
      }
    }
    if (root["settings"]) s.settings = settings(root["settings"], "settings");
    if (root["timeout_s"]) {
      s.timeout_s = number(root["timeout_s"], "timeout_s");
      if (!(s.timeout_s > 0.0)) fail(lineOf(root["timeout_s"]), "timeout_s", "must be > 0");
    }
    const bool listed = bool(root["subjects"]), sampled = bool(root["inputs"]) || bool(root["sampling"]);
    if (listed && sampled)
      fail(lineOf(root["subjects"]), "subjects", "give either a subjects list or sampling + inputs, not both");
    if (!listed && !sampled)
      fail(1, "subjects", "the study has no subjects: give a subjects list or sampling + inputs");
    if (listed)
      readSubjects(root["subjects"], s);
    else
      readSampling(root, s);
    if (const YAML::Node out = root["outputs"]) {
      if (!out.IsMap()) fail(lineOf(out), "outputs", "must be a mapping {curves: [...], at_elevation_deg: [...]}");
      onlyKeys(out, "outputs", {"curves", "at_elevation_deg"});
      if (const YAML::Node c = out["curves"]) {
        if (!c.IsSequence()) fail(lineOf(c), "outputs.curves", "must be a list of TABLE.COLUMN");
        s.curves.clear();
        for (const auto& item : c) {
          const std::string name = scalar(item, "outputs.curves");
          const auto dot = name.find('.');
          if (dot == std::string::npos || dot == 0 || dot + 1 == name.size())
            fail(lineOf(item), "outputs.curves", "'" + name + "': expected TABLE.COLUMN, e.g. reactions_N.GH_f");
          // The per-frame tables `girdle solve` writes (cli/solve_command.cpp): a misspelt table
          // would otherwise give every subject an empty curve.
          static const std::vector<std::string> kTables(result_files::tables().begin(), result_files::tables().end());
          const std::string table = name.substr(0, dot);
          if (std::find(kTables.begin(), kTables.end(), table) == kTables.end()) {
            std::string known;
            for (const auto& t : kTables) known += (known.empty() ? "" : ", ") + t;
            fail(lineOf(item), "outputs.curves",
                 "'" + name + "': no table '" + table + "' (girdle solve writes " + known + ")");
          }
          s.curves.push_back(name);
        }
      }
      if (const YAML::Node e = out["at_elevation_deg"]) {
        if (!e.IsSequence()) fail(lineOf(e), "outputs.at_elevation_deg", "must be a list of angles");
        for (const auto& item : e) s.at_elevation_deg.push_back(number(item, "outputs.at_elevation_deg"));
      }
    }
    return s;
  }

 private:
  std::string source_, base_;
};

}  // namespace

StudySpec parseStudy(const std::string& text, const std::string& source, const std::string& base_dir) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw StudyError(source + " line " + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  return Reader(source, base_dir).read(root);
}

StudySpec readStudyFile(const std::string& path) {
  std::string problem;
  const auto text = readTextFile(path, problem);
  if (!text) throw StudyError("the study file " + path + ": " + problem);
  const std::filesystem::path p(path);
  return parseStudy(*text, path, p.has_parent_path() ? p.parent_path().string() : ".");
}

}  // namespace girdle::study
