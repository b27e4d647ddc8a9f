// Joint angles of the shoulder and arm and the poses they describe, for models with the
// bodies and landmarks of Quental et al. (2012).
//
// Angles (radians; degrees only in files, with the same names ending in nothing — see
// docs/motions.md §2 for the table):
//   clavicle_protraction, clavicle_elevation, clavicle_axial   DSEM Y-Z-X of the clavicle
//   scapula_protraction, scapula_lateral_rotation, scapula_tilt DSEM Y-Z-X of the scapula
//   humerus_plane, humerus_elevation, humerus_axial            DSEM Y-Z-Y of the humerus
//   elbow_flexion      signed angle from the humerus's y axis to the ulna's y axis about the
//                      HU axis (HUC→PHUC): 0 with the arm straight, + flexion
//   forearm_rotation   signed angle from the ulna's x axis to the radius's x axis about the RU
//                      axis (RUC→PRUC, pointing proximally): + pronation for a right arm
// The clavicle, scapula and humerus angles are those of the bone frames of the model mapped to
// DSEM axes, relative to the thorax (euler_angles.hpp): R_D = P R_GTᵀ R_GB P_boneᵀ.
//
// Poses. pose(angles) gives every orientation exactly as the angles say and places each
// body by the joint chain (thorax SC → clavicle SC; clavicle AC → scapula AC; scapula GH →
// humerus GH; humerus HUC → ulna EJC; ulna RUC → radius RUC), starting from the assembled
// reference pose (the model's reference projected onto Φ = 0). Only the scapulothoracic
// contacts (and the print-precision gaps of the model's tables) are left for the projection.
// The ulna and radius are rotated about the model's hinge axes from their assembled
// reference orientation, so the revolute constraints hold exactly.
//
// Rates. bodyRates gives the velocities and accelerations (6 per body, girdle's velocity
// coordinates) of pose(angles(t)) from the angle rates, exactly (chain rule, no differencing).
#pragma once

#include <Eigen/Core>
#include <array>
#include <stdexcept>
#include <string>

#include "multibody/error.hpp"
#include "multibody/model.hpp"

namespace girdle::motion {

/// A problem with a motion (input, model or generation), naming what and where.
class MotionError : public Error {
 public:
  explicit MotionError(const std::string& message) : Error(message) {}
};

inline constexpr int kJointAngleCount = 11;
using AngleVector = Eigen::Matrix<double, kJointAngleCount, 1>;

enum AngleIndex : int {
  kClavicleProtraction = 0,
  kClavicleElevation,
  kClavicleAxial,
  kScapulaProtraction,
  kScapulaLateralRotation,
  kScapulaTilt,
  kHumerusPlane,
  kHumerusElevation,
  kHumerusAxial,
  kElbowFlexion,
  kForearmRotation,
};

/// The names above, in AngleIndex order.
const std::array<std::string, kJointAngleCount>& jointAngleNames();

/// Indices of the bodies the shoulder needs.
struct ShoulderBodies {
  int thorax = -1, rib_cage = -1, clavicle = -1, scapula = -1, humerus = -1, ulna = -1, radius = -1;
};

class ShoulderKinematics {
 public:
  /// Resolves the bodies and landmarks by name and assembles the reference pose; throws
  /// MotionError naming the first thing missing (or a reference that cannot be assembled).
  explicit ShoulderKinematics(const Model& model);

  const Model& model() const { return *model_; }
  const ShoulderBodies& bodies() const { return b_; }
  /// The model's reference pose projected onto Φ = 0 (default weights).
  const Eigen::VectorXd& referencePose() const { return q_ref_; }
  /// angles(referencePose()).
  const AngleVector& referenceAngles() const { return a_ref_; }

  /// Angles of a pose.
  AngleVector angles(const Eigen::VectorXd& q) const;
  /// The pose with these angles (see above). Its Φ is zero except for the scapulothoracic
  /// contacts and print-precision gaps.
  Eigen::VectorXd pose(const AngleVector& angles) const;
  /// v and v̇ (6 per body) of pose(angles(t)) from the angle rates and accelerations.
  void bodyRates(const AngleVector& angles, const AngleVector& rates, const AngleVector& accelerations,
                 Eigen::VectorXd& v, Eigen::VectorXd& vdot) const;

  /// Unit hinge axes in the parent body frames: HU in the humerus, RU in the ulna.
  const Vec3& elbowAxis_H() const { return hu_axis_H_; }
  const Vec3& forearmAxis_U() const { return ru_axis_U_; }

 private:
  const Model* model_;
  ShoulderBodies b_;
  Vec3 sc_T_, sc_C_, ac_C_, ac_S_, gh_S_, gh_H_, huc_H_, ejc_U_, ruc_U_, ruc_R_;
  Vec3 hu_axis_H_, ru_axis_U_;
  Eigen::VectorXd q_ref_;
  AngleVector a_ref_;
  Mat3 R_HU_ref_, R_UR_ref_;  // ulna in humerus, radius in ulna, at the assembled reference
};

/// The angles of every column of q (kJointAngleCount × columns), or an empty matrix when the
/// model is not a shoulder model (ShoulderKinematics throws).
Eigen::MatrixXd jointAngleMatrixIfShoulder(const Model& model, const Eigen::MatrixXd& q);

}  // namespace girdle::motion
