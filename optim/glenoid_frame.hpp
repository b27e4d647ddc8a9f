// The glenoid frame fixed in the scapula: the plane of the glenoid face and its in-plane axes,
// built once per model from the scapula's landmarks and the glenoid's version and inclination.
// The GH stability polygon (joint_stability.hpp) is written in this frame, and the head's load on
// the glenoid is reported in it (gh_stability: X anterior, Y superior, Z lateral, as the instrumented implants
// of Bergmann et al. / OrthoLoad report theirs).
//
// Theory (docs/sharing-problem.md §4, "Glenoid frame"). Landmarks in the scapula body frame B (m):
// AC (acromioclavicular joint centre), TS (trigonum spinae), AI (angulus inferior) and GH (the
// humeral head centre = the GH joint centre; the model has no landmark on the glenoid surface).
//
//   Scapular plane, through AC, TS, AI. Its unit normal, pointing ANTERIORLY:
//       p = s · unit((AC − TS) × (AI − TS)),   s = +1 for a right scapula, −1 for a left one
//   (the cross product points anteriorly for a right scapula; a left one is its mirror image).
//   Transverse axis of the scapula, a Friedman-like line from the medial border at the spine
//   towards the glenoid: TS → GH projected into the scapular plane, pointing laterally:
//       t = unit((I − p pᵀ)(GH − TS)).
//   Superior in-plane axis:  u = s · (t × p).   (p, u, t) is right-handed for a right shoulder.
//   Inclination ι (superior tilt of the glenoid face: a rotation about p that turns the normal
//   towards u):           n₁ = cos ι t + sin ι u,      e0 = cos ι u − sin ι t.
//   Version ψ (retroversion > 0: the face turned posteriorly, a rotation about e0 that turns
//   the normal towards −p):  n = cos ψ n₁ − sin ψ p,   a = cos ψ p + sin ψ n₁.
// So n is the glenoid normal from the glenoid towards the humeral head (laterally), e0 the 0°
// direction of the stability polygon (superior, in the glenoid plane) and a = e90 the 90°
// direction (anterior): GlenoidFrame's e90 = sense · (n × e0) with sense = sign((n × e0)·a),
// −1 for a right shoulder. With ι = ψ = 0, n = t.
//
// Published values (defaults): Churchill, Brems & Kotschi (2001), "Glenoid size, inclination,
// and version: an anatomic study", J Shoulder Elbow Surg 10:327–332; 344 dry scapulae (172
// pairs, aged 20–30): version 1.23° of retroversion, measured from the transverse axis of the
// scapula (their abstract: the same as measured perpendicular to the glenohumeral joint);
// inclination 4.2° superior (the figure commonly cited from that study; it was not in the
// abstract available to us, so check it against the paper before relying on it).
//
// Glenoid centre (reported only): the point GH − r n, one humeral-head radius r from the head
// centre along −n, where r is the radius of a wrapping sphere of the humerus centred at its GH
// point (Quental: BICl's sphere, 24.25 mm, which includes the tendon); without such a sphere
// r = 0 and the centre reported is GH itself.
//
// Units: m; angles in rad inside, _deg at the edges (the options).
#pragma once

#include <optional>
#include <string>

#include "muscles/musculoskeletal_model.hpp"
#include "optim/joint_stability.hpp"

namespace girdle {

/// Churchill et al. (2001): mean glenoid version of 344 scapulae, degrees of retroversion.
inline constexpr double kChurchillGlenoidRetroversion_deg = 1.23;
/// Churchill et al. (2001): mean glenoid inclination, degrees of superior tilt (see above).
inline constexpr double kChurchillGlenoidInclination_deg = 4.2;

/// How the glenoid frame is built from the scapula.
struct GlenoidFrameOptions {
  double version_deg = kChurchillGlenoidRetroversion_deg;     ///< > 0: retroversion (face turned posteriorly)
  double inclination_deg = kChurchillGlenoidInclination_deg;  ///< > 0: superior tilt of the face
  bool left_shoulder = false;  ///< the scapula is a left one (the plane normal flips to stay anterior)
  /// Landmark names on the scapula body.
  std::string acromioclavicular = "AC", trigonum_spinae = "TS", angulus_inferior = "AI", head_centre = "GH";
};

/// The glenoid frame in the scapula body frame B: constant in the body.
struct ScapularGlenoidFrame {
  Vec3 plane_normal_B = Vec3::UnitX();     ///< p: scapular-plane normal, anterior
  Vec3 transverse_axis_B = Vec3::UnitZ();  ///< t: TS → GH in the scapular plane (lateral); n when ι = ψ = 0
  Vec3 normal_B = Vec3::UnitZ();           ///< n: from the glenoid towards the humeral head
  Vec3 superior_B = Vec3::UnitY();         ///< e0: 0° of the polygon, superior in the glenoid plane
  Vec3 anterior_B = Vec3::UnitX();         ///< e90: 90°, anterior in the glenoid plane
  int sense = -1;                          ///< GlenoidFrame::sense that makes e90 = anterior_B
  Vec3 head_centre_B = Vec3::Zero();       ///< GH (m)
  Vec3 centre_B = Vec3::Zero();            ///< glenoid centre GH − r n (m); GH when r = 0
  double head_radius_m = 0.0;              ///< r; 0 when the model has no head sphere
  double version_deg = 0.0, inclination_deg = 0.0;

  /// The frame at a pose of the scapula (R_GB: scapula axes in global coordinates).
  GlenoidFrame inGlobal(const Mat3& R_GB) const;
  /// Columns anterior, superior, normal (X forward, Y up, Z lateral) in B: v_B = R_BF v_F.
  Mat3 R_BF() const;
};

/// The frame from landmark positions in B (m). Throws std::invalid_argument if AC, TS, AI are
/// (nearly) collinear, GH − TS is (nearly) normal to the scapular plane, an angle is not
/// finite or |angle| ≥ 90°, or the head radius is negative or not finite.
ScapularGlenoidFrame scapularGlenoidFrame(const Vec3& ac_B, const Vec3& ts_B, const Vec3& ai_B, const Vec3& gh_B,
                                          const GlenoidFrameOptions& options = {}, double head_radius_m = 0.0);

/// The radius of the humeral head: the largest wrapping sphere of `humerus` centred within
/// 1 mm of p_B (its GH point), or nothing.
std::optional<double> humeralHeadRadius(const MusculoskeletalModel& model, int humerus, const Vec3& p_B);

/// The frame of a model's scapula: the landmarks of options on `scapula_body`, the head radius
/// from the humerus of joint `gh_joint` (the other body of a spherical joint) when it has a head
/// sphere. Throws SharingProblemError naming a missing body, joint or landmark.
ScapularGlenoidFrame scapularGlenoidFrame(const MusculoskeletalModel& model, const std::string& scapula_body,
                                          const std::string& gh_joint, const GlenoidFrameOptions& options = {});

}  // namespace girdle
