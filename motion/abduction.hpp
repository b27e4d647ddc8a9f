// The built-in motions: arm abduction (the default job of Quental et al. 2012) and a shrug.
//
// Abduction. The humerus is prescribed: DSEM Y-Z-Y angles (plane Hy, elevation Hz, axial
// rotation Ha) with Hz(t) = Hz₀ + (Hz₁ − Hz₀) s(t/T), s the minimum-jerk ramp (zero velocity
// and acceleration at both ends), Hy constant (coronal 0°, scapular 35°, forward flexion 90°)
// and Ha = (Hy + Ha)_ref − Hy + offset: the humerus keeps the axial orientation it has in the
// model's reference pose (where only Hy + Ha is defined, the arm hanging), so a coronal
// abduction is a rotation about the thorax's antero-posterior axis and the forearm (flexed
// 86° in the reference pose) keeps pointing forward (HumerusAxial::kReference, the default;
// HumerusAxial::kBonepin prescribes the bone pins' ISB axial rotation instead, plus the offset).
// The clavicle and scapula follow one of two rhythms (`AbductionOptions::rhythm`).
//
// ludewig2009 (bonepin_rhythm.hpp): the bone-pin means of Ludewig et al. (2009), absolute ISB
// angles of SC and ST as functions of the humeral plane and elevation, turned into body
// orientations through the ISB frames of the model (isb_angles.hpp: the clavicle frame of
// the reference pose, the scapula frame from AC, TS, AI). All six angles are prescribed, the
// clavicle's spin included; rhythm_scale k scales their change from the arm-hanging
// reference elevation: girdle(Hz) = L(Hz_ref) + k (L(Hz) − L(Hz_ref)). Projection weights
// (ShoulderWeights::forBonePins): clavicle (10, 10, 1), scapula (10, 10, 10): the data
// are meant to be followed as a whole; what the rib-cage contacts do not allow is shared.
//
// degroot2001: de Groot & Brand (2001), applied as changes from the model's reference pose:
//     girdle(t) = girdle_ref + G(Hy, Hz(t)) − G(0, Hz_ref)
// with G the regression (scapulohumeral_rhythm.hpp) and Hz_ref the humeral elevation of the
// reference pose (4.8°, arm hanging; its plane of elevation is undefined and taken as 0).
// The model's own reference girdle is kept as the subject's rest posture (it is 16° more
// elevated and 14° more protracted than the DSEM average, see docs/motions.md §3), because
// the rib-cage ellipsoid and the bone lengths of the model fix where the scapula can be.
// Elbow and forearm are held at the given angles (default: the reference pose's).
//
// Projection weights (consistent_kinematics.hpp, 6 per body, body axes; only their ratios
// matter): translations 0.01 (they follow from the rotations through the joints, so they are
// nearly free); clavicle rotations (10, 10, 0.01): its two regressed angles are kept, its axial
// rotation (z, along the bone) is not regressed and is left to the constraints; scapula
// (0.1, 0.1, 10): its rotation about the scapular-plane normal (z), the lateral rotation, is
// kept, while its protraction and tilt are what the rib-cage contact then allows (the girdle
// has 4 degrees of freedom for 5 regressed angles; docs/motions.md §3 gives the deviations);
// humerus +∞ (held); ulna and radius 10⁶ (held to ~10⁻⁸ rad; +∞ on both sides of a hinge would
// empty the hinge's two orientation rows and make Φ_v W⁻¹ Φ_vᵀ singular).
//
// Shrug. The arm is still (humerus, elbow, forearm held at the reference or given angles);
// the clavicle elevation rises by `elevation_deg`, holds, and returns, with minimum-jerk
// ramps; the clavicle's long axis is held (its spin is left to the conoid ligament) and the
// scapula follows it on the rib cage.
//
// Load. hand_mass_kg > 0 adds a point mass on the Radius at the hand (default: 70 mm distal of
// the radial styloid RS along the radius's long axis, p_B = RS + (0, −0.07, 0) m).
#pragma once

#include <optional>

#include "motion/bonepin_rhythm.hpp"
#include "motion/consistent_kinematics.hpp"
#include "motion/motion.hpp"
#include "motion/scapulohumeral_rhythm.hpp"
#include "motion/shoulder_kinematics.hpp"

namespace girdle::motion {

enum class ElevationPlane { kCoronal, kScapular, kFlexion };
/// Plane of elevation Hy (rad): coronal 0, scapular 35°, flexion 90°.
double planeOfElevation(ElevationPlane plane);
ElevationPlane parseElevationPlane(const std::string& text);  // throws MotionError

struct ShoulderWeights {
  double translation = 0.01;
  Vec3 clavicle{10.0, 10.0, 0.01};
  Vec3 scapula{0.1, 0.1, 10.0};
  double forearm = 1e6;
  bool hold_clavicle = false;  // +∞ on the clavicle's x and y rotations: its long axis (the shrug)

  /// The weights for a rhythm that prescribes every girdle angle (bone pins).
  static ShoulderWeights forBonePins() {
    ShoulderWeights w;
    w.clavicle = Vec3(10.0, 10.0, 1.0);
    w.scapula = Vec3(10.0, 10.0, 10.0);
    return w;
  }
};

/// Where the clavicle and scapula come from in the built-in abduction.
enum class ShoulderRhythm { kLudewig2009, kDegroot2001 };
ShoulderRhythm parseShoulderRhythm(const std::string& text);  // throws MotionError
std::string rhythmName(ShoulderRhythm rhythm);
/// The 6-per-body weight vector described above.
Eigen::VectorXd shoulderWeights(const ShoulderKinematics& sk, const ShoulderWeights& w);

struct HandLoadOptions {
  double mass_kg = 0.0;
  std::optional<Vec3> point_B;  // on the Radius; default RS + (0, −0.07, 0)
};
/// The point mass of the options (none if mass_kg == 0).
std::vector<PointMass> handLoads(const Model& model, const HandLoadOptions& options);

struct AbductionOptions {
  double start_deg = 13.0;
  double end_deg = 109.0;
  double duration_s = 7.0;
  double rate_hz = 20.0;
  ElevationPlane plane = ElevationPlane::kCoronal;
  std::optional<double> plane_deg;  // overrides `plane`
  std::optional<double> elbow_deg;  // default: the reference pose's
  std::optional<double> forearm_deg;
  double humerus_axial_offset_deg = 0.0;
  /// The humerus's axial rotation: `reference` keeps the reference pose's (plus the offset);
  /// `bonepin` takes the ISB axial rotation of the bone pins (Ludewig2009Rhythm::humerusAxial,
  /// plus the offset) at the prescribed plane and elevation.
  enum class HumerusAxial { kReference, kBonepin } humerus_axial = HumerusAxial::kReference;
  ShoulderRhythm rhythm = ShoulderRhythm::kLudewig2009;
  RhythmRest rest;  // de Groot & Brand only
  /// Scales the girdle's (clavicle and scapula) change from the reference elevation: 1 = the
  /// rhythm as published, 0 = no girdle motion (all elevation at the GH joint; seed 002's range).
  double rhythm_scale = 1.0;
  HandLoadOptions load;
  /// Projection weights; default: ShoulderWeights{} for de Groot & Brand, forBonePins() for
  /// Ludewig.
  std::optional<ShoulderWeights> weights;
  KinematicsOptions kinematics;
};

/// The projection weights of an abduction: `weights` if given, else the rhythm's default.
ShoulderWeights abductionWeights(const AbductionOptions& options);

/// Frame times 0, 1/rate, ..., duration (round(duration·rate) + 1 frames).
Eigen::VectorXd frameTimes(double duration_s, double rate_hz);

/// The prescribed abduction as a function of time.
class AbductionPath {
 public:
  AbductionPath(const ShoulderKinematics& sk, const AbductionOptions& options);
  /// Prescribed angles, rates and accelerations at t (rad, rad/s, rad/s²).
  void angles(double t, AngleVector& a, AngleVector& da, AngleVector& dda) const;
  /// The desired pose and its exact rates (ShoulderKinematics::pose and bodyRates).
  PrescribedFrame operator()(double t) const;
  /// The clavicle and scapula angles (DSEM, the AngleVector slots) at elevation Hz; the other
  /// entries are zero.
  AngleVector girdleAngles(double elevation_rad) const;

 private:
  /// Every angle that changes with the elevation (girdle and humerus), the others zero.
  AngleVector elevationDependent(double elevation_rad) const;
  AngleVector deGrootGirdle(double elevation_rad) const;
  AngleVector bonePinGirdle(double elevation_rad) const;

  const ShoulderKinematics* sk_;
  AbductionOptions o_;
  double plane_, axial_, elbow_, forearm_, hz_ref_;
  GirdleAngles g_rest_;
  Ludewig2009Rhythm ludewig_;
  IsbGirdleAngles ludewig_ref_;                                // the bone-pin girdle at the reference elevation
  Mat3 R_clavicle_isb_B_, R_scapula_isb_B_, R_humerus_isb_B_;  // ISB frames in the bodies
};

Motion generateAbduction(const Model& model, const AbductionOptions& options);

struct ShrugOptions {
  double elevation_deg = 20.0;  // rise of the clavicle elevation (deg)
  double duration_s = 4.0;
  double rate_hz = 20.0;
  double rise_fraction = 0.4;               // of the duration; the return takes as long, the rest is a hold
  std::optional<double> arm_elevation_deg;  // coronal plane; default: the reference humerus
  std::optional<double> elbow_deg;
  std::optional<double> forearm_deg;
  HandLoadOptions load;
  ShoulderWeights weights{0.01, {10.0, 10.0, 0.01}, {0.1, 0.1, 10.0}, 1e6, true};
  KinematicsOptions kinematics;
};

class ShrugPath {
 public:
  ShrugPath(const ShoulderKinematics& sk, const ShrugOptions& options);
  void angles(double t, AngleVector& a, AngleVector& da, AngleVector& dda) const;
  PrescribedFrame operator()(double t) const;

 private:
  const ShoulderKinematics* sk_;
  ShrugOptions o_;
  AngleVector base_;
  double rise_s_;
};

Motion generateShrug(const Model& model, const ShrugOptions& options);

}  // namespace girdle::motion
