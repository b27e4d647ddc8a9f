// Generalised coordinates over girdle's Cartesian model: a few named scalars x_c (joint
// angles) with, at a pose q on the constraints, the motion of a unit rate of each one while
// the others are held. They are how moment arms (muscles/moment_arms.hpp) and generalised
// forces (multibody/generalised_forces.hpp) are expressed in the terms a biomechanist uses,
// although girdle's own coordinates are Cartesian.
//
// Tangent. T_c (6 per body: ṙ global, ω' body frame) is the velocity of every body when
// ẋ_c = 1 and every other coordinate of the set is held; the bodies the set does not move
// (e.g. the shoulder girdle for the arm's coordinates) are held too. T_c is a motion the
// joints allow (Φ_v T_c = 0), so constraint reactions do no work along it.
//
// Displacement. displaced(q, c, δ) is the pose with x_c moved by δ and the rest held, exactly
// on the constraints (a rigid rotation of the bodies beyond the joint), so that a central
// difference of any function of the pose along it is a derivative on the constraint manifold.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace girdle {

class GeneralisedCoordinates {
 public:
  virtual ~GeneralisedCoordinates() = default;
  /// The coordinates' names, in the order of every vector and column below.
  virtual const std::vector<std::string>& names() const = 0;
  /// True for an angle (its generalised force is a moment, N m), false for a length (N).
  virtual bool isRotation(int coordinate) const = 0;
  /// x at pose q (rad or m).
  virtual Eigen::VectorXd values(const Eigen::VectorXd& q) const = 0;
  /// 6n × coordinates: column c is T_c at pose q (see above).
  virtual Eigen::MatrixXd tangents(const Eigen::VectorXd& q) const = 0;
  /// The pose with coordinate c moved by delta and the others held (see above).
  virtual Eigen::VectorXd displaced(const Eigen::VectorXd& q, int coordinate, double delta) const = 0;

  int count() const { return static_cast<int>(names().size()); }
};

}  // namespace girdle
