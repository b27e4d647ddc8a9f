// Anthropometric scaling by height and body mass (seed 002, Table I: segment lengths linear
// in the height H, segment masses a fixed fraction of the body mass).
//
// Table I: upper arm length 0.211 H − 0.0642 m and mass 2.8 % BW; lower arm length
// 0.1203 H − 0.0646 m and mass 1.6 % BW; scapula mass 1.3 % BW (length N/A). The base
// model's height H0 is not given by Quental et al.; it follows from its humerus length
// |Humerus/GH − Humerus/HUC| = 0.3043 m through the upper-arm rule: H0 = (L + 0.0642)/0.211
// = 1.747 m. Length factors, per body:
//   Humerus         s = (0.211 H − 0.0642) / (0.211 H0 − 0.0642)
//   Ulna, Radius    s = (0.1203 H − 0.0646) / (0.1203 H0 − 0.0646)
//   every other body (thorax, rib cage, clavicle, scapula: N/A in Table I)  s = H / H0
// Mass factor (every body) k = M / M0, M0 the base model's body mass (77.5 kg, AnalysisOptions):
// Table I's percentages do not depend on the subject, so every segment mass scales with M.
// Then, per body: mass × k; inertia × k s²; every point fixed to it (landmarks, muscle points,
// obstacle centres, the rib-cage ellipsoid's centre and semi-axes) × s; obstacle radii × s;
// the bodies are re-placed so that the joints meet (the trunk, all scaled by H/H0 about the
// thorax origin IJ, keeps its scapulothoracic contacts on the scaled ellipsoid exactly).
// Muscles (after the model is built): L0 and LTs × L_ref'/L_ref (path length at the reference
// pose, wrap included), so that both keep their ratio to the path length; volume × the same
// (V = PCSA·L0); F0 and PCSA are not changed (Table I does not scale strength).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "muscles/musculoskeletal_model.hpp"
#include "variants/model_document.hpp"

namespace girdle::variants {

struct BodyScaleFactors {
  double reference_height_m = 0.0;                       ///< H0
  double height_m = 0.0;                                 ///< H
  double mass_factor = 1.0;                              ///< k = M/M0
  double trunk = 1.0, upper_arm = 1.0, lower_arm = 1.0;  ///< length factors
  std::map<std::string, double> per_body;                ///< overrides by body name (a subject's measured factors)
  double lengthFactor(const std::string& body) const;
};

/// H0 from the humerus length by Table I's upper-arm rule (throws if the landmarks are missing).
double referenceHeight(const ModelDocument& doc);
BodyScaleFactors scaleFactors(const ModelDocument& doc, double height_m, double mass_factor);

/// Scales the document's bodies and points (not yet re-placed: the caller re-places them).
void scaleDocument(ModelDocument& doc, const BodyScaleFactors& f);

/// L0, LTs and volume × L_ref(scaled)/L_ref(base) per segment.
MusculoskeletalModel rescaleMuscleLengths(const MusculoskeletalModel& base, const MusculoskeletalModel& scaled);

/// Path length of every segment at the model's reference pose (m).
std::vector<double> referencePathLengths(const MusculoskeletalModel& model);

}  // namespace girdle::variants
