// Measured motions: joint-angle or landmark trajectories turned into motions whose poses,
// velocities and accelerations satisfy the constraints at every frame.
//
// Both pipelines:
//   1. columns: the known ones are used, every other column gets one FrameIssue ("not a girdle
//      joint angle" / "no model landmark") and is ignored;
//   2. per used column: missing samples (NaN, empty, bad rows; see measured_input.hpp) are
//      filled by linear interpolation for filtering only; a zero-lag Butterworth low-pass
//      (signal.hpp; default cut-off 6 Hz, `cutoff_hz = 0` turns it off; it needs uniform
//      sampling, checked to 1 %) smooths the column; a not-a-knot cubic spline through the
//      filtered values at the valid samples interpolates it in time. A frame with a missing
//      value inside the valid range is `interpolated`; before the first or after the last
//      valid sample it is `extrapolated` (held at the nearest valid value, zero rates);
//   3. poses: per frame, the joint angles are turned into a pose and fitted onto the
//      constraints (consistent_kinematics.hpp, weights of abduction.hpp: humerus held), or the
//      markers are fitted by constrained weighted least squares (marker_fit.hpp); a frame that
//      cannot be assembled is `unassembled`, with an issue naming it;
//   4. velocities and accelerations: derivatives of the fitted pose path (the fit at t ± δ,
//      δ = 1 ms, central differences), projected so that Φ_v v = 0 and Φ_v v̇ = γ.
// Joint angles (shoulder_kinematics.hpp names, any case): humerus_plane and humerus_elevation
// are required; a missing clavicle or scapula angle comes from de Groot & Brand (2001) as in
// the abduction (reference + G(Hy, Hz) − G(0, Hz_ref)); a missing humerus_axial keeps the
// reference axial orientation ((Hy + Ha)_ref − Hy); a missing elbow or forearm angle is held
// at the reference pose's. Angle columns are unwrapped (jumps of more than 180° between
// samples are taken as ±360° wraps).
// Markers: positions in the model's global frame (the ISB thorax frame, origin IJ). If the
// table has IJ, PX, C7 and T8, each frame is first expressed in the ISB thorax frame built
// from them (Wu et al. 2005: origin IJ; Y from the PX–T8 midpoint to the IJ–C7 midpoint; Z
// normal to the plane IJ, C7, PX–T8 midpoint, pointing right; X = Y × Z); a frame missing
// one of them has all its markers missing. Without a fitted landmark on the Ulna or the Radius
// the elbow flexion and forearm rotation are held (motion/forearm_hold.hpp), with one issue.
#pragma once

#include <limits>
#include <map>
#include <string>

#include "motion/abduction.hpp"
#include "motion/clavicle_rotation_prior.hpp"
#include "motion/marker_fit.hpp"
#include "motion/measured_input.hpp"
#include "motion/motion.hpp"

namespace girdle::motion {

struct AngleMotionOptions {
  double cutoff_hz = 6.0;  // 0: no filtering
  ShoulderWeights weights;
  RhythmRest rest;
  KinematicsOptions kinematics;
};

Motion motionFromJointAngles(const Model& model, const SampledTable& table, const AngleMotionOptions& options = {});

struct MarkerMotionOptions {
  double cutoff_hz = 6.0;
  std::map<std::string, double> weights;   // per marker name (default 1)
  std::vector<ModelMarker> extra_markers;  // added to (or replacing, by name) the default markers
  bool thorax_from_markers = true;
  MarkerFitOptions fit;
  // The clavicle's axial rotation, which SC and AC cannot see (motion/clavicle_rotation_prior.hpp);
  // used when the model has the Quental shoulder's bodies and landmarks.
  ClavicleRotation clavicle_rotation = ClavicleRotation::kLudewig2009;
  // The elbow flexion and forearm rotation when no fitted landmark is on the Ulna or the Radius
  // (motion/forearm_hold.hpp): held at these (rad; NaN: the reference pose's angles).
  double elbow_hold = std::numeric_limits<double>::quiet_NaN();
  double forearm_hold = std::numeric_limits<double>::quiet_NaN();
  double step_s = 1e-3;  // δ of the derivatives
};

struct MarkerMotion {
  Motion motion;
  MarkerResiduals residuals;
};

MarkerMotion motionFromMarkers(const Model& model, const MarkerTable& table, const MarkerMotionOptions& options = {});

/// The table with every position in the ISB thorax frame its IJ, PX, C7 and T8 define (a frame
/// missing one of them: all its markers missing, one issue); `registered` false, the table
/// unchanged and one issue if it lacks one of them.
MarkerTable inThoraxFrame(const MarkerTable& table, bool& registered);

/// The ISB thorax frame of Wu et al. (2005) from IJ, PX, C7, T8 (lab frame): R (columns:
/// thorax axes in lab coordinates); the origin is IJ.
Mat3 isbThoraxFrame(const Vec3& IJ, const Vec3& PX, const Vec3& C7, const Vec3& T8);

}  // namespace girdle::motion
