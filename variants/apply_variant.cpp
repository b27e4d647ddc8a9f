#include "variants/apply_variant.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>

#include "io/builtin_models.hpp"
#include "multibody/assembly.hpp"
#include "multibody/model_error.hpp"
#include "multibody/workspace.hpp"
#include "variants/anthropometric_scaling.hpp"
#include "variants/humeral_head.hpp"
#include "variants/model_document.hpp"
#include "variants/muscle_strength.hpp"
#include "variants/obstacle_clearance.hpp"

namespace girdle::variants {

namespace {

/// The geometric keys of the spec, for errors about a variant that cannot be built.
std::string geometryKeys(const VariantSpec& s) {
  std::string k;
  auto add = [&](bool set, const char* name) {
    if (set) k += (k.empty() ? "" : ", ") + std::string(name);
  };
  add(s.height_m.has_value(), "height_m");
  add(s.body_mass_kg.has_value(), "body_mass_kg");
  add(s.head_radius_mm.has_value(), "head_radius_mm");
  add(s.head_offset_mm.has_value(), "head_offset_mm");
  add(s.ahi_mm.has_value(), "ahi_mm");
  add(s.rsa.has_value(), "rsa");
  return k.empty() ? "(base model)" : k;
}

std::string num(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

}  // namespace

VariantModel applyVariant(const std::string& model_path_or_name, const VariantSpec& spec, double base_body_mass_kg) {
  check(spec);
  const std::string keys = geometryKeys(spec);
  const bool scaled = spec.height_m || spec.body_mass_kg;
  const bool head = spec.head_radius_mm || spec.head_offset_mm || spec.ahi_mm;
  const bool edits = scaled || head || spec.rsa;
  // An edited model's base is built from the same parsed document (one parse, not two).
  std::optional<ModelDocument> loaded;
  if (edits) loaded = ModelDocument::load(model_path_or_name);
  VariantModel out{loaded ? loaded->buildUnedited() : loadMusculoskeletalModel(model_path_or_name),
                   spec,
                   base_body_mass_kg,
                   std::nullopt,
                   {}};
  if (edits) {
    ModelDocument& doc = *loaded;
    const ModelDocument original = doc.clone();
    try {
      if (scaled) {
        const double M = spec.body_mass_kg.value_or(base_body_mass_kg);
        const BodyScaleFactors f =
            scaleFactors(doc, spec.height_m.value_or(referenceHeight(doc)), M / base_body_mass_kg);
        const ModelDocument before = doc.cloneSkeleton();
        scaleDocument(doc, f);
        doc.replaceBodies(before, [&](const std::string& child) { return f.lengthFactor(child); });
        out.body_mass_kg = M;
        out.notes.push_back("scaled from H0 = " + num(f.reference_height_m) + " m, M0 = " + num(base_body_mass_kg) +
                            " kg to " + num(f.height_m) + " m, " + num(M) + " kg: length factors trunk " +
                            num(f.trunk) + ", upper arm " + num(f.upper_arm) + ", lower arm " + num(f.lower_arm) +
                            "; mass factor " + num(f.mass_factor));
      }
      const ModelDocument before_head = doc.cloneSkeleton();
      if (head) {
        const HumeralHead h = findHumeralHead(doc);
        double R = h.radius_m;
        if (spec.head_radius_mm) {
          R = *spec.head_radius_mm * 1e-3;
          const auto n = changeHeadRadius(doc, h, R - h.radius_m);
          out.notes.insert(out.notes.end(), n.begin(), n.end());
          // The head's surface stays on the glenoid: its centre moves along the glenoid normal.
          moveCentreOnScapula(doc, h, (R - h.radius_m) * Vec3::UnitX());
          out.notes.push_back("GH centre moved " + num((R - h.radius_m) * 1e3) +
                              " mm along the glenoid normal (the head surface stays on the glenoid)");
        }
        if (spec.head_offset_mm) {
          moveHeadOnHumerus(doc, h, -*spec.head_offset_mm * 1e-3 * Vec3::UnitZ());
          out.notes.push_back("head centre moved " + num(*spec.head_offset_mm) + " mm medially in the humerus frame");
        }
        if (spec.ahi_mm) {
          const double ahi0 = acromiohumeralInterval(doc, R);
          const double d = *spec.ahi_mm * 1e-3 - ahi0;
          moveCentreOnScapula(doc, h, -d * Vec3::UnitY());
          out.notes.push_back("acromiohumeral interval " + num(ahi0 * 1e3) + " -> " + num(*spec.ahi_mm) +
                              " mm: GH centre moved " + num(d * 1e3) + " mm inferiorly in the scapula frame");
        }
      }
      if (spec.rsa) out.reverse = applyReverseArthroplasty(doc, *spec.rsa, out.notes);
      if (head || spec.rsa) doc.replaceBodies(before_head, [](const std::string&) { return 1.0; });
    } catch (const VariantError&) {
      throw;
    } catch (const std::exception& e) {
      throw VariantError(keys, e.what());
    }
    const auto build = [&] {
      try {
        return doc.build();
      } catch (const ModelError& e) {
        throw VariantError(keys, std::string("the variant model is not valid: ") + e.what());
      }
    };
    MusculoskeletalModel edited = build();
    try {
      const auto n = keepObstaclesOffTheirPoints(doc, edited, original, out.model);
      out.notes.insert(out.notes.end(), n.begin(), n.end());
      if (!n.empty()) edited = build();
    } catch (const VariantError&) {
      throw;
    } catch (const std::exception& e) {
      throw VariantError(keys, e.what());
    }
    // Every path must be regular at the reference pose, as in the base model.
    {
      Workspace ws(edited.skeleton());
      setPositions(edited.skeleton(), ws, edited.skeleton().referencePositions());
      std::vector<PathState> states;
      evaluateMusclePaths(edited, ws.frames, states);
      for (int i = 0; i < edited.segmentCount(); ++i)
        if (!states[i].regular() || !std::isfinite(states[i].length))
          throw VariantError(keys, "the path of segment " + edited.segment(i).name +
                                       " is not regular at the reference pose (" +
                                       std::string(toString(states[i].worstStatus())) + ")");
    }
    if (scaled) edited = rescaleMuscleLengths(out.model, edited);
    out.model = std::move(edited);
  }
  if (!spec.weaken.empty() || !spec.remove.empty()) out.model = weakenSegments(out.model, spec.weaken, spec.remove);
  if (spec.height_m || spec.body_mass_kg || head || spec.rsa)
    out.notes.push_back("model built and checked by the model reader");
  return out;
}

void applyToAbduction(const VariantSpec& spec, motion::AbductionOptions& o) {
  if (spec.rhythm_scale) o.rhythm_scale = *spec.rhythm_scale;
  if (spec.hand_load_kg) o.load.mass_kg = *spec.hand_load_kg;
}

void applyToMotion(const VariantModel& v, motion::Motion& m) {
  if (v.spec.rhythm_scale)
    throw VariantError("rhythm_scale",
                       "applies to the built-in abduction only: a motion file's scapula is given, not generated");
  if (v.spec.hand_load_kg && *v.spec.hand_load_kg > 0.0) {
    motion::HandLoadOptions h;
    h.mass_kg = *v.spec.hand_load_kg;
    const auto loads = motion::handLoads(v.model.skeleton(), h);
    m.loads.insert(m.loads.end(), loads.begin(), loads.end());
  }
}

void applyToAnalysis(const VariantModel& v, AnalysisOptions& o) {
  for (const std::string& s : v.spec.removedSegments())
    if (std::find(o.disabled_segments.begin(), o.disabled_segments.end(), s) == o.disabled_segments.end())
      o.disabled_segments.push_back(s);
  o.body_mass_kg = v.body_mass_kg;
  if (v.reverse) o.reverse_stability = v.reverse->stability();
}

nlohmann::json variantSummary(const VariantModel& v) {
  nlohmann::json j;
  j["description"] = v.spec.describe();
  nlohmann::json a = nlohmann::json::object();
  for (const auto& [k, val] : v.spec.assignments) a[k] = val;
  j["assignments"] = a;
  j["body_mass_kg"] = v.body_mass_kg;
  j["removed_segments"] = v.spec.removedSegments();
  j["notes"] = v.notes;
  if (v.reverse) {
    const ReverseArthroplastySpec& r = v.reverse->spec;
    j["rsa"] = {{"medialise_mm", r.medialise_mm},
                {"distalise_mm", r.distalise_mm},
                {"glenosphere_radius_mm", r.glenosphere_radius_mm},
                {"cup_radius_mm", r.cup_radius_mm},
                {"cup_depth_mm", r.cup_depth_mm},
                {"neck_shaft_deg", r.neck_shaft_deg},
                {"cone_half_angle_deg", v.reverse->half_angle_rad * 180.0 / std::numbers::pi},
                {"cone_ratio_limit", std::tan(v.reverse->half_angle_rad)}};
  }
  return j;
}

}  // namespace girdle::variants
