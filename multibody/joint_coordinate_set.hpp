// The coordinates of a joint tree (joint_coordinates.hpp: an OpenSim model's own
// coordinates) as GeneralisedCoordinates.
//
// Tangent of coordinate c: the velocity composeState gives for the rate e_c at the current
// values, i.e. ∂q/∂x_c mapped to girdle's velocity coordinates. Displacement: composeState at
// x + δ e_c. Values of a pose: Gauss–Newton on the tree's forward kinematics, from the
// coordinates' default values (or a given start), with the bodies' position and rotation
// differences as the residual (the rotation as the axis-angle of R_target R_xᵀ); it stops at a
// step below 1e-13 and throws std::runtime_error when the pose is not one the tree reaches
// (residual above 1e-9). values() starts it from each joint's coordinates recovered from its
// bodies (joint_coordinate_inverse.hpp: the branch the ranges allow), not from the defaults.
#pragma once

#include "multibody/generalised_coordinates.hpp"
#include "multibody/joint_coordinates.hpp"
#include "multibody/model.hpp"

namespace girdle {

class JointCoordinateSet : public GeneralisedCoordinates {
 public:
  /// Keeps a reference to `model` (it must outlive the set) and a copy of `joints`.
  JointCoordinateSet(const Model& model, JointCoordinates joints);

  const std::vector<std::string>& names() const override { return names_; }
  bool isRotation(int coordinate) const override {
    return joints_.coordinates.at(static_cast<std::size_t>(coordinate)).rotational;
  }
  Eigen::VectorXd values(const Eigen::VectorXd& q) const override;
  Eigen::MatrixXd tangents(const Eigen::VectorXd& q) const override;
  Eigen::VectorXd displaced(const Eigen::VectorXd& q, int coordinate, double delta) const override;

  /// The values of pose q by Gauss–Newton from `start`.
  Eigen::VectorXd valuesFrom(const Eigen::VectorXd& q, const Eigen::VectorXd& start) const;
  /// Tangents at coordinate values x (no pose needed).
  Eigen::MatrixXd tangentsAt(const Eigen::VectorXd& x) const;

 private:
  const Model* model_;
  JointCoordinates joints_;
  std::vector<std::string> names_;
};

}  // namespace girdle
