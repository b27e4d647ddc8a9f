// Base model → variant model: applies a VariantSpec (variant_spec.hpp) to a model file or
// built-in model, and the motion keys (rhythm_scale, hand_load_kg) to the motion and the
// analysis options. One file per kind of edit:
//   anthropometric_scaling.hpp   height_m, body_mass_kg
//   humeral_head.hpp             head_radius_mm, head_offset_mm, ahi_mm
//   reverse_arthroplasty.hpp     rsa, rsa.*
//   muscle_strength.hpp          weaken.SEG, remove
// Order: scaling first (it defines the subject), then the humeral head or the reverse
// prosthesis (in the scaled bones), then the muscle strength. The geometric edits change the
// model document and the model reader checks the result; the parameter edits then change the
// muscle parameters of the built model.
//
// A variant that cannot be built (joints that do not meet, a path with an end point inside an
// obstacle at the reference pose, ...) throws VariantError naming the variant keys involved
// and the reader's or the path's message.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "motion/abduction.hpp"
#include "motion/motion.hpp"
#include "muscles/musculoskeletal_model.hpp"
#include "optim/sharing_analysis.hpp"
#include "variants/reverse_arthroplasty.hpp"
#include "variants/variant_spec.hpp"

namespace girdle::variants {

struct VariantModel {
  MusculoskeletalModel model;
  VariantSpec spec;
  double body_mass_kg = AnalysisOptions{}.body_mass_kg;  ///< the subject's mass, for % BW
  std::optional<ReverseJoint> reverse;                   ///< set by rsa
  std::vector<std::string> notes;                        ///< what each edit did, for summary.json
};

/// Applies every model key of `spec` (check(spec) first). `base_body_mass_kg` is the mass the
/// base model stands for (AnalysisOptions' default for the built-in model).
VariantModel applyVariant(const std::string& model_path_or_name, const VariantSpec& spec,
                          double base_body_mass_kg = AnalysisOptions{}.body_mass_kg);

/// rhythm_scale and hand_load_kg into the built-in abduction's options.
void applyToAbduction(const VariantSpec& spec, motion::AbductionOptions& options);
/// hand_load_kg onto a motion read from a file (rhythm_scale is a VariantError there: the
/// motion's scapula is measured, not generated).
void applyToMotion(const VariantModel& variant, motion::Motion& motion);
/// Removed segments, the body mass and the reverse stability cone into the analysis.
void applyToAnalysis(const VariantModel& variant, AnalysisOptions& options);

/// The variant and its edits as JSON (summary.json's "variant").
nlohmann::json variantSummary(const VariantModel& variant);

}  // namespace girdle::variants
