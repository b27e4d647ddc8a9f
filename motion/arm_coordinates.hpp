// The arm's degrees of freedom of a Quental-type shoulder model, as GeneralisedCoordinates
// (multibody/generalised_coordinates.hpp): the coordinates moment arms and generalised forces
// of the Quental model are given about.
//
//   gh_plane_of_elevation  a   of the ISB GH rotation (scapula → humerus, Y-X-Y, isb_angles.hpp):
//   gh_elevation          −b   R_SH = R_y(a) R_x(b) R_y(c) between the ISB scapula and humerus
//   gh_axial_rotation      c   frames; elevation is −b so that it is positive as the arm rises
//                              (the ISB's b is negative); a: 0 abduction, + towards flexion;
//                              c: + internal rotation
//   elbow_flexion              the HU hinge angle of shoulder_kinematics.hpp (+ flexion)
//   forearm_rotation           the RU hinge angle of shoulder_kinematics.hpp (+ pronation)
//
// Each is a rotation at one joint with the others held: the shoulder girdle (thorax, clavicle,
// scapula) never moves, so the scapulothoracic contacts and the SC and AC joints are untouched.
// A GH coordinate turns humerus, ulna and radius rigidly about the GH centre about its Euler
// axis (a: the scapula frame's y; b: x after the first rotation; c: y after the first two),
// the elbow turns ulna and radius about the HU axis through HUC, the forearm the radius about
// the RU axis through RUC (HUC→PHUC, RUC→PRUC: the senses in which the hinge angles grow). These are motions the
// spherical and hinge joints allow, so each tangent satisfies Φ_v T = 0 and each displaced pose is on the constraints
// exactly. Where b = 0 (the humerus along the scapula's y axis) a and c turn about the same axis; the tangents stay
// defined, only the angles of a pose lose their split (euler_angles.hpp).
#pragma once

#include <array>

#include "motion/isb_angles.hpp"
#include "motion/shoulder_kinematics.hpp"
#include "multibody/generalised_coordinates.hpp"

namespace girdle::motion {

class ArmCoordinates : public GeneralisedCoordinates {
 public:
  enum Index : int { kGhPlane = 0, kGhElevation, kGhAxialRotation, kElbowFlexion, kForearmRotation };

  /// Throws MotionError when the model lacks the Quental bodies or landmarks.
  explicit ArmCoordinates(const Model& model);

  const std::vector<std::string>& names() const override;
  bool isRotation(int) const override { return true; }
  Eigen::VectorXd values(const Eigen::VectorXd& q) const override;
  Eigen::MatrixXd tangents(const Eigen::VectorXd& q) const override;
  Eigen::VectorXd displaced(const Eigen::VectorXd& q, int coordinate, double delta) const override;

 private:
  /// For coordinate c at pose q: the rotation axis (global, unit), the centre (global) and
  /// the bodies it turns.
  struct Turn {
    Vec3 axis_G, centre_G;
    std::vector<int> bodies;
  };
  Turn turnOf(const Eigen::VectorXd& q, int coordinate) const;

  const Model* model_;
  ShoulderKinematics shoulder_;
  IsbKinematics isb_;
  int scapula_, humerus_, ulna_, radius_;
  Vec3 gh_S_, huc_H_, ruc_U_;
};

}  // namespace girdle::motion
