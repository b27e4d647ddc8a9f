// ISB joint angles of the shoulder (Wu et al. 2005, J Biomech 38:981–992), for models with
// the bodies and landmarks of Quental et al. (2012), beside the DSEM angles of
// shoulder_kinematics.hpp. They are what bone-pin and lab studies report, so a motion can be
// set beside them without conversion (reference data: Ludewig et al. 2009,
// shared/reference/bonepin-ludewig2009/). docs/motions.md "ISB angles" has the tables.
//
// Bone frames (axes as the columns of R_GF, in the global frame; each is fixed in its body):
//   thorax    the Thorax body's axes (girdle's global frame is the ISB thorax frame:
//             X anterior, Y superior, Z right).
//   clavicle  Z = unit(AC − SC), X = unit(Y_thorax × Z) (forward), Y = Z × X, taken at the
//             model's assembled reference pose (ShoulderKinematics::referencePose()) and then
//             fixed in the Clavicle body. The clavicle's spin about SC–AC moves no landmark, so,
//             as in bone-pin studies, the frame is defined at a reference posture and moves with
//             the bone (at other poses X is no longer ⟂ Y_thorax: that is the axial rotation).
//   scapula   ScapulaFrame::kAC (default; the frame of Ludewig et al. 2009): origin AC,
//             Z = unit(AC − TS), X = unit((TS − AI) × (AC − AI)) (normal of the plane AI, TS,
//             AC, pointing forward), Y = Z × X, from the Scapula landmarks AC, TS, AI.
//             ScapulaFrame::kAA (the ISB's own choice): the same with a Scapula landmark AA in
//             place of AC; the Quental model has none (MotionError naming it).
//   humerus   origin GH, Y = unit(GH − HUC) (the elbow centre to GH); the model has no
//             epicondyles, so X = the part of the Humerus body's x axis ⟂ Y (normalised) and
//             Z = X × Y. (ISB: X normal to the plane GH, EL, EM, forward.)
//
// Angles (radians in memory; column names for files in isbAngleNames()):
//   SC = thorax → clavicle, AC = clavicle → scapula, ST = thorax → scapula: Y-X-Z Euler angles
//   (rotations about the moving axes) of R = R_parentᵀ R_child = R_y(a) R_x(b) R_z(c), b in
//   [−90°, 90°].
//   HT = thorax → humerus, GH = scapula → humerus: Y-X-Y, R = R_y(a) R_x(b) R_y(c), b in
//   [−180°, 0]: a = plane of elevation (0 abduction, +90° forward flexion), b = elevation
//   (negative, as the ISB has it), c = axial rotation (+ internal).
//   Singularities (euler_angles.hpp): Y-X-Y at b = 0 (the arm along the parent's y axis, e.g.
//   hanging) keeps a + c in a and sets c = 0 (when |sin b| < 1e-12; b = −180°: a − c); Y-X-Z at
//   b = ±90° likewise.
// Signs (right shoulder) as in the reference data: SC a = protraction (+) / retraction (−),
// b = depression (+) / elevation (−), c = posterior axial rotation (+); ST a = internal
// rotation (protraction +), b = downward (+) / upward (−) rotation, c = posterior (+) /
// anterior (−) tilt; AC the same for the scapula relative to the clavicle.
// At the assembled reference pose of the paper's model (quental2012-paper): SC = (−19.08°,
// −27.37°, 0.00°), ST = (46.18°, −13.96°, −16.53°) (tests/test_isb_angles.cpp); the default
// quental2012 seats the scapula on its fitted rib cage: ST = (40.22°, −19.01°, −15.67°).
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>

#include "motion/shoulder_kinematics.hpp"
#include "multibody/model.hpp"

namespace girdle::motion {

/// Which scapula landmark is the frame's origin and lateral point: AC (Ludewig 2009, the
/// default) or AA (the ISB's acromial angle).
enum class ScapulaFrame { kAC, kAA };
/// "AC" or "AA".
const char* toString(ScapulaFrame f);
/// "AC"/"ac" or "AA"/"aa"; MotionError otherwise.
ScapulaFrame parseScapulaFrame(const std::string& s);

/// The five ISB joint rotations (rad): sc, ac, st in Y-X-Z order (a, b, c); ht, gh in Y-X-Y.
struct IsbAngles {
  Vec3 sc = Vec3::Zero(), ac = Vec3::Zero(), st = Vec3::Zero(), ht = Vec3::Zero(), gh = Vec3::Zero();
};

inline constexpr int kIsbAngleCount = 15;
using IsbAngleVector = Eigen::Matrix<double, kIsbAngleCount, 1>;

/// Column names, in the order of toVector: isb_sc_y isb_sc_x isb_sc_z, isb_ac_y isb_ac_x
/// isb_ac_z, isb_st_y isb_st_x isb_st_z (Y-X-Z: first, second, third angle), isb_ht_y1 isb_ht_x
/// isb_ht_y2, isb_gh_y1 isb_gh_x isb_gh_y2 (Y-X-Y: plane, elevation, axial rotation).
const std::array<std::string, kIsbAngleCount>& isbAngleNames();
/// sc, ac, st, ht, gh, three each.
IsbAngleVector toVector(const IsbAngles& a);

/// The ISB bones, in the order their frames are resolved.
enum class IsbBone { kThorax, kClavicle, kScapula, kHumerus };

class IsbKinematics {
 public:
  /// Resolves the bodies and landmarks and the clavicle frame at the assembled reference pose;
  /// throws MotionError naming the first thing missing (e.g. Scapula/AA for ScapulaFrame::kAA).
  explicit IsbKinematics(const Model& model, ScapulaFrame scapula = ScapulaFrame::kAC);
  /// The same, with the reference pose of an existing ShoulderKinematics (no second assembly).
  IsbKinematics(const ShoulderKinematics& sk, ScapulaFrame scapula = ScapulaFrame::kAC);

  /// The ISB frame's axes (columns) in the body's axes: R_GF = R_GB · frameInBody(bone).
  const Mat3& frameInBody(IsbBone bone) const { return R_BF_[static_cast<int>(bone)]; }
  /// R_GF of a bone's ISB frame at pose q.
  Mat3 frame(const Eigen::VectorXd& q, IsbBone bone) const;
  /// The model body that carries a bone's frame.
  int body(IsbBone bone) const { return body_[static_cast<std::size_t>(bone)]; }

  IsbAngles angles(const Eigen::VectorXd& q) const;

 private:
  void resolve(const Model& model, const ShoulderKinematics& sk);

  ScapulaFrame scapula_;
  std::array<int, 4> body_{};
  std::array<Mat3, 4> R_BF_;
};

/// ISB angles of every column of q (kIsbAngleCount × columns, isbAngleNames() order).
Eigen::MatrixXd isbAngleMatrix(const IsbKinematics& isb, const Eigen::MatrixXd& q);
/// The same for a model, or an empty matrix when the model has not the bodies and landmarks
/// (not a shoulder model, or no AA for ScapulaFrame::kAA).
Eigen::MatrixXd isbAngleMatrixIfShoulder(const Model& model, const Eigen::MatrixXd& q,
                                         ScapulaFrame scapula = ScapulaFrame::kAC);

/// Removes the ±360° steps between consecutive frames (columns) of each row, so that each
/// angle's range is that of its continuous path.
void unwrapAlongFrames(Eigen::MatrixXd& angles);

}  // namespace girdle::motion
