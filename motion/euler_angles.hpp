// Joint-angle conventions of the shoulder: the DSEM (Delft) thorax frame, the Euler sequences
// of the de Groot & Brand (2001) regressions, and their angular velocities and accelerations.
//
// Frames. girdle's global frame is the ISB thorax frame (X anterior, Y superior, Z right,
// origin at IJ). The Delft Shoulder and Elbow Model (DSEM, van der Helm), in which the
// de Groot & Brand regressions are written, uses X right (lateral), Y superior, Z posterior.
// A vector's DSEM coordinates are v_D = P v_I with
//     P = [ 0 0 1 ;  0 1 0 ; −1 0 0 ]       (x_D = z_I, y_D = y_I, z_D = −x_I; det P = +1).
// A bone's DSEM rotation matrix (columns: the DSEM bone axes in DSEM thorax coordinates) is
//     R_D = P R_GB P_boneᵀ,
// where P_bone maps the model's body axes to the DSEM bone axes: P_bone = P for the clavicle
// and the humerus (ISB bone frames: z along the clavicle, y along the humerus) and
// P_bone = I for the scapula (the model's scapula frame is van der Helm's: x from TS towards
// the acromion, y up, z dorsal). See docs/motions.md §2.
//
// Sequences (all angles in radians here; degrees only at the edges):
//   * Y-Z-X (clavicle, scapula): R_D = R_y(a) R_z(b) R_x(c): a = protraction (+ forward),
//     b = elevation (clavicle) / lateral ("upward") rotation (scapula), c = axial rotation
//     (clavicle) / tilt (scapula). Singular at b = ±90°.
//   * Y-Z-Y (humerus): R_D = R_y(a) R_z(b) R_y(c): a = plane of elevation (0 = coronal
//     abduction, +90° = forward flexion), b = elevation (the angle between the humerus and
//     the thorax's −Y axis), c = axial rotation. Singular at b = 0 and 180°.
//   * Y-X-Z and Y-X-Y: the ISB sequences (Wu et al. 2005; isb_angles.hpp), on ISB axes.
//     Y-X-Z: R = R_y(a) R_x(b) R_z(c), b in [−π/2, π/2]; singular at b = ±90°, where only
//     a − c (b = +90°) or a + c (b = −90°) is defined: that is kept in a, and c = 0.
//     Y-X-Y: R = R_y(a) R_x(b) R_y(c), b in [−π, 0] (the ISB's elevation is negative: a = 0 is
//     then abduction towards +Z, a = +90° forward flexion towards +X, for the humerus's y axis
//     pointing from the elbow to the shoulder); singular at b = 0 (only a + c defined) and
//     b = −180° (only a − c): kept in a, and c = 0 — a branch taken when |sin b| < 1e-12.
//
// Rates. For R = R₁(a) R₂(b) R₃(c) about the unit axes u₁, u₂, u₃ of the successive frames,
//     ω = ȧ u₁ + ḃ R₁u₂ + ċ R₁R₂u₃                                  (fixed frame)
//     α = ω̇ = ä u₁ + b̈ R₁u₂ + ḃ (ȧu₁ × R₁u₂) + c̈ R₁R₂u₃ + ċ ((ȧu₁ + ḃR₁u₂) × R₁R₂u₃)
// and the rotating-frame vectors are ω' = Rᵀω, α' = Rᵀα (because ω × ω = 0).
#pragma once

#include <string>

#include "multibody/euler_parameters.hpp"

namespace girdle::motion {

enum class EulerSequence { kYZX, kYZY, kYXZ, kYXY };

/// P: ISB (girdle global) coordinates → DSEM coordinates.
const Mat3& isbToDsem();

/// Rotation about a coordinate axis (0 = x, 1 = y, 2 = z) by `angle` (rad).
Mat3 axisRotation(int axis, double angle);
/// Rotation by `angle` about the unit vector `axis`.
Mat3 rotationAbout(const Vec3& axis, double angle);

/// R = R₁(a) R₂(b) R₃(c) for the sequence.
Mat3 eulerMatrix(EulerSequence seq, const Vec3& abc);
/// The angles of R (a, c in (−π, π]; for YZX and YXZ b in [−π/2, π/2]; for YZY b in [0, π];
/// for YXY b in [−π, 0]). Near a singularity (YZY b ≈ 0; YXZ and YXY as above) the defined
/// sum or difference is kept in a and c is set to 0.
Vec3 eulerAngles(EulerSequence seq, const Mat3& R);

/// The ISB sequences by name (the rhythm generator and isb_angles.hpp use them).
inline Mat3 rotationYXZ(const Vec3& abc) { return eulerMatrix(EulerSequence::kYXZ, abc); }
inline Vec3 anglesYXZ(const Mat3& R) { return eulerAngles(EulerSequence::kYXZ, R); }
inline Mat3 rotationYXY(const Vec3& abc) { return eulerMatrix(EulerSequence::kYXY, abc); }
inline Vec3 anglesYXY(const Mat3& R) { return eulerAngles(EulerSequence::kYXY, R); }

struct AngularKinematics {
  Vec3 w_B = Vec3::Zero();   // angular velocity, rotating-frame axes (rad/s)
  Vec3 dw_B = Vec3::Zero();  // angular acceleration, rotating-frame axes (rad/s²)
};

/// ω' and α' of R(a(t), b(t), c(t)) from the angles, their rates and accelerations.
AngularKinematics eulerAngularKinematics(EulerSequence seq, const Vec3& angles, const Vec3& rates,
                                         const Vec3& accelerations);

/// Signed angle (rad) from u to w about the unit axis n, both projected on the plane ⟂ n.
double signedAngleAbout(const Vec3& n, const Vec3& u, const Vec3& w);

/// Rotation vector of a unit quaternion relative to another, in the first one's frame:
/// log(p_from* ⊗ p_to) (rad).
Vec3 relativeRotationVector(const Vec4& p_from, const Vec4& p_to);

inline double degrees(double rad) { return rad * 57.29577951308232; }
inline double radians(double deg) { return deg * 0.017453292519943295; }

}  // namespace girdle::motion
