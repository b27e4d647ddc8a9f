#include "variants/variant_spec.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "io/text.hpp"

namespace girdle::variants {

VariantError::VariantError(std::string key, const std::string& problem)
    : Error("variant key '" + key + "': " + problem), key_(std::move(key)) {}

namespace {

struct Range {
  double lo, hi;
  bool lo_open;
  const char* unit;
};

// Ranges wide enough for any subject or implant in the literature (seed 002 Table II, the
// RSA designs of validation-data.md §8), narrow enough to catch a unit mistake (mm vs m).
const std::map<std::string, Range>& scalarRanges() {
  static const std::map<std::string, Range> r = {
      {"hand_load_kg", {0.0, 30.0, false, "kg"}},
      {"height_m", {1.2, 2.3, false, "m"}},
      {"body_mass_kg", {30.0, 200.0, false, "kg"}},
      {"rhythm_scale", {0.0, 3.0, false, ""}},
      {"ahi_mm", {0.0, 40.0, false, "mm"}},
      {"head_radius_mm", {15.0, 40.0, false, "mm"}},
      {"head_offset_mm", {-15.0, 15.0, false, "mm"}},
      {"rsa.medialise_mm", {-15.0, 40.0, false, "mm"}},
      {"rsa.distalise_mm", {-10.0, 30.0, false, "mm"}},
      {"rsa.glenosphere_radius_mm", {12.0, 25.0, false, "mm"}},
      {"rsa.cup_radius_mm", {12.0, 26.0, false, "mm"}},
      {"rsa.cup_depth_mm", {0.0, 26.0, true, "mm"}},
      {"rsa.neck_shaft_deg", {120.0, 170.0, false, "deg"}},
  };
  return r;
}

std::string fmt(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

double parseNumber(const std::string& key, const std::string& text) {
  const std::string t = trim(text);
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(t, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (t.empty() || used != t.size()) throw VariantError(key, "expected a number, got '" + text + "'");
  if (!std::isfinite(v)) throw VariantError(key, "must be finite, got '" + text + "'");
  return v;
}

double parseInRange(const std::string& key, const std::string& text) {
  const Range& r = scalarRanges().at(key);
  const double v = parseNumber(key, text);
  const bool below = r.lo_open ? v <= r.lo : v < r.lo;
  if (below || v > r.hi) {
    const std::string unit = *r.unit ? std::string(" ") + r.unit : "";
    throw VariantError(key, std::string("must be in ") + (r.lo_open ? "(" : "[") + fmt(r.lo) + ", " + fmt(r.hi) + "]" +
                                unit + ", got " + fmt(v));
  }
  return v;
}

std::vector<std::string> splitList(const std::string& key, const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  std::string item;
  while (std::getline(s, item, ',')) {
    item = trim(item);
    if (item.empty()) throw VariantError(key, "empty segment name in '" + text + "'");
    out.push_back(item);
  }
  if (out.empty()) throw VariantError(key, "expected one or more segment names, e.g. SUPR,INFR");
  return out;
}

ReverseArthroplastySpec& rsaOf(VariantSpec& spec) {
  if (!spec.rsa) spec.rsa = ReverseArthroplastySpec{};
  return *spec.rsa;
}

}  // namespace

const std::vector<std::pair<std::string, std::string>>& variantKeyHelp() {
  // What each key means; a numeric key's range is appended from scalarRanges(), so the help
  // and the check cannot disagree.
  static const std::vector<std::pair<std::string, std::string>> help = [] {
    const std::vector<std::pair<std::string, std::string>> meaning = {
        {"weaken.SEG", "F0 of segment SEG times a factor in [0, 5] (0 removes it)"},
        {"remove", "segments that carry no force, SEG1,SEG2 (as --disable)"},
        {"hand_load_kg", "mass held in the hand"},
        {"height_m", "subject height (anthropometric scaling, seed 002)"},
        {"body_mass_kg", "subject mass (scaling and % body weight)"},
        {"rhythm_scale", "scapular share of the built-in motion's elevation, times k"},
        {"ahi_mm", "acromiohumeral interval"},
        {"head_radius_mm", "anatomical prosthesis: humeral head radius"},
        {"head_offset_mm", "anatomical prosthesis: medial offset of the head"},
        {"rsa", "reverse shoulder arthroplasty: grammont (the preset) or none"},
        {"rsa.medialise_mm", "reverse prosthesis: centre of rotation moved medially"},
        {"rsa.distalise_mm", "reverse prosthesis: centre of rotation moved inferiorly"},
        {"rsa.glenosphere_radius_mm", "reverse prosthesis: glenosphere radius"},
        {"rsa.cup_radius_mm", "reverse prosthesis: humeral cup radius"},
        {"rsa.cup_depth_mm", "reverse prosthesis: cup depth from its rim plane"},
        {"rsa.neck_shaft_deg", "reverse prosthesis: neck-shaft angle"}};
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& [key, text] : meaning) {
      std::string line = text;
      if (const auto r = scalarRanges().find(key); r != scalarRanges().end())
        line += std::string(", ") + (r->second.lo_open ? "(" : "[") + fmt(r->second.lo) + ", " + fmt(r->second.hi) +
                "]" + (*r->second.unit ? std::string(" ") + r->second.unit : "");
      out.emplace_back(key, line);
    }
    return out;
  }();
  return help;
}

const std::vector<std::string>& variantKeys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k;
    for (const auto& [key, text] : variantKeyHelp()) k.push_back(key);
    return k;
  }();
  return keys;
}

void setVariantKey(VariantSpec& spec, const std::string& raw_key, const std::string& value) {
  const std::string key = trim(raw_key);
  if (key.rfind("weaken.", 0) == 0) {
    const std::string seg = key.substr(7);
    if (seg.empty()) throw VariantError(key, "name the segment: weaken.SEG=factor, e.g. weaken.SUPR=0.5");
    const double f = parseNumber(key, value);
    if (f < 0.0 || f > 5.0) throw VariantError(key, "factor must be in [0, 5] (0 removes the segment), got " + fmt(f));
    spec.weaken[seg] = f;
  } else if (key == "remove") {
    for (const std::string& s : splitList(key, value))
      if (std::find(spec.remove.begin(), spec.remove.end(), s) == spec.remove.end()) spec.remove.push_back(s);
  } else if (key == "hand_load_kg") {
    spec.hand_load_kg = parseInRange(key, value);
  } else if (key == "height_m") {
    spec.height_m = parseInRange(key, value);
  } else if (key == "body_mass_kg") {
    spec.body_mass_kg = parseInRange(key, value);
  } else if (key == "rhythm_scale") {
    spec.rhythm_scale = parseInRange(key, value);
  } else if (key == "ahi_mm") {
    spec.ahi_mm = parseInRange(key, value);
  } else if (key == "head_radius_mm") {
    spec.head_radius_mm = parseInRange(key, value);
  } else if (key == "head_offset_mm") {
    spec.head_offset_mm = parseInRange(key, value);
  } else if (key == "rsa") {
    const std::string v = trim(value);
    if (v == "grammont")
      spec.rsa = ReverseArthroplastySpec{};
    else if (v == "none")
      spec.rsa.reset();
    else
      throw VariantError(key, "expected 'grammont' (the preset) or 'none', got '" + value + "'");
  } else if (key == "rsa.medialise_mm") {
    rsaOf(spec).medialise_mm = parseInRange(key, value);
  } else if (key == "rsa.distalise_mm") {
    rsaOf(spec).distalise_mm = parseInRange(key, value);
  } else if (key == "rsa.glenosphere_radius_mm") {
    rsaOf(spec).glenosphere_radius_mm = parseInRange(key, value);
  } else if (key == "rsa.cup_radius_mm") {
    rsaOf(spec).cup_radius_mm = parseInRange(key, value);
  } else if (key == "rsa.cup_depth_mm") {
    rsaOf(spec).cup_depth_mm = parseInRange(key, value);
  } else if (key == "rsa.neck_shaft_deg") {
    rsaOf(spec).neck_shaft_deg = parseInRange(key, value);
  } else {
    std::string known;
    for (const std::string& k : variantKeys()) known += (known.empty() ? "" : ", ") + k;
    throw VariantError(key, "unknown key (known: " + known + ")");
  }
  spec.assignments.emplace_back(key, trim(value));
}

void setVariantAssignment(VariantSpec& spec, const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw VariantError(trim(text), "expected KEY=VALUE, e.g. rsa.medialise_mm=25");
  setVariantKey(spec, text.substr(0, eq), text.substr(eq + 1));
}

void setVariantMap(VariantSpec& spec, const std::vector<std::pair<std::string, std::string>>& kv) {
  for (const auto& [k, v] : kv) setVariantKey(spec, k, v);
}

namespace {

void flatten(VariantSpec& spec, const YAML::Node& node, const std::string& prefix, const std::string& path) {
  for (const auto& item : node) {
    const std::string name = item.first.as<std::string>();
    const std::string key = prefix.empty() ? name : prefix + "." + name;
    const YAML::Node& v = item.second;
    const std::string where = path + " line " + std::to_string(item.first.Mark().line + 1);
    try {
      if (v.IsMap()) {
        flatten(spec, v, key, path);
      } else if (v.IsSequence()) {
        std::string joined;
        for (const auto& e : v) joined += (joined.empty() ? "" : ",") + e.as<std::string>();
        setVariantKey(spec, key, joined);
      } else if (v.IsScalar()) {
        // `rsa: {preset: grammont, ...}` reads as rsa=grammont followed by the overrides.
        if (name == "preset" && !prefix.empty())
          setVariantKey(spec, prefix, v.as<std::string>());
        else
          setVariantKey(spec, key, v.as<std::string>());
      } else {
        throw VariantError(key, "has no value");
      }
    } catch (const VariantError& e) {
      throw VariantError(e.key(), std::string(e.what()).substr(std::string("variant key '" + e.key() + "': ").size()) +
                                      " (" + where + ")");
    }
  }
}

}  // namespace

void readVariantFile(VariantSpec& spec, const std::string& path) {
  YAML::Node doc;
  try {
    doc = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw VariantError("--variant", "cannot open the variant file " + path);
  } catch (const YAML::Exception& e) {
    throw VariantError("--variant", path + " line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (doc.IsNull()) return;  // an empty file (comments only) is the base model
  if (!doc.IsMap()) throw VariantError("--variant", path + ": expected a map of KEY: VALUE");
  flatten(spec, doc, "", path);
}

std::vector<std::string> VariantSpec::removedSegments() const {
  std::vector<std::string> out = remove;
  for (const auto& [seg, f] : weaken)
    if (f == 0.0 && std::find(out.begin(), out.end(), seg) == out.end()) out.push_back(seg);
  return out;
}

std::string VariantSpec::describe() const {
  std::string s;
  for (const auto& [k, v] : assignments) s += (s.empty() ? "" : " ") + k + "=" + v;
  return s;
}

void check(const VariantSpec& spec) {
  if (spec.rsa) {
    const ReverseArthroplastySpec& r = *spec.rsa;
    if (r.cup_radius_mm < r.glenosphere_radius_mm)
      throw VariantError("rsa.cup_radius_mm, rsa.glenosphere_radius_mm",
                         "the humeral cup (" + fmt(r.cup_radius_mm) +
                             " mm) must not be smaller than the glenosphere (" + fmt(r.glenosphere_radius_mm) + " mm)");
    if (r.cup_depth_mm >= r.cup_radius_mm)
      throw VariantError("rsa.cup_depth_mm",
                         "a cup deeper than its radius (" + fmt(r.cup_depth_mm) + " >= " + fmt(r.cup_radius_mm) +
                             " mm) would be more than a hemisphere: the glenosphere could not enter it");
    for (const char* k : {"head_radius_mm", "head_offset_mm", "ahi_mm"}) {
      const bool set = std::string(k) == "head_radius_mm"   ? spec.head_radius_mm.has_value()
                       : std::string(k) == "head_offset_mm" ? spec.head_offset_mm.has_value()
                                                            : spec.ahi_mm.has_value();
      if (set)
        throw VariantError(std::string(k) + ", rsa",
                           "describes the anatomical humeral head, which a reverse prosthesis replaces; use the rsa.* "
                           "keys to place the centre of rotation");
    }
  }
  for (const std::string& s : spec.remove) {
    const auto w = spec.weaken.find(s);
    if (w != spec.weaken.end() && w->second > 0.0)
      throw VariantError("remove, weaken." + s, "segment " + s + " is both removed and weakened");
  }
}

}  // namespace girdle::variants
