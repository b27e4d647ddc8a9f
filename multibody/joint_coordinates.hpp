// Joint coordinates over girdle's Cartesian model: the relative (OpenSim-style) description
// of a tree of joints, used to prescribe a motion by joint angles and to read generalised
// forces back.
//
// Each tree joint connects a parent frame F (fixed to the parent body, or ground) to a child
// frame M (fixed to the child body). M's orientation in F is a sequence of rotations about
// axes given in the successively rotated frames, R_FM = Rot(a_1, θ_1) Rot(a_2, θ_2) …, where
// each angle is θ_i = slope_i · q_c + offset_i of one coordinate c (or a constant); the
// origins of F and M coincide. The joint itself is also a girdle constraint of the Model
// (weld, revolute or spherical), so the Cartesian model holds the same mechanism.
//
// Driver rows. Each coordinate c adds one velocity-space row D_c with D_c J_c' = δ_cc' for
// the motion J_c' of a unit coordinate rate (see inverse_dynamics.hpp). Its multiplier μ_c,
// with the joint constraints' λ, balances M v̇ − g; the generalised force of the coordinate
// (what OpenSim's inverse dynamics reports) is τ_c = −μ_c (the constraint applies −D_cᵀ μ_c).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "multibody/model.hpp"
#include "multibody/workspace.hpp"

namespace girdle {

/// One rotation of a joint's sequence: angle = slope · q[coordinate] + offset (rad), or the
/// constant `offset` when coordinate < 0.
struct JointRotation {
  Vec3 axis = Vec3::UnitZ();  // unit, in the frame rotated by the earlier rotations
  int coordinate = -1;
  double slope = 1.0;
  double offset = 0.0;
};

struct TreeJoint {
  std::string name;
  std::string kind;           // "weld", "revolute", "ball"
  int constraint = -1;        // index of the joint's constraint in the Model
  int parent = kGround;       // body indices
  int child = 0;
  Vec3 s_PF = Vec3::Zero();   // F's origin in the parent's (centre-of-mass) frame
  Mat3 R_PF = Mat3::Identity();
  Vec3 s_CM = Vec3::Zero();   // M's origin in the child's (centre-of-mass) frame
  Mat3 R_CM = Mat3::Identity();
  std::vector<JointRotation> rotations;
};

struct JointCoordinate {
  std::string name;
  int joint = 0;              // index into JointCoordinates::joints
  double default_value = 0.0; // rad
  double range_min = -1e300, range_max = 1e300;
  bool locked = false;
};

/// The joints in parent-before-child order and their coordinates.
struct JointCoordinates {
  std::vector<TreeJoint> joints;
  std::vector<JointCoordinate> coordinates;

  std::optional<int> findCoordinate(const std::string& name) const;
  std::optional<int> findJoint(const std::string& name) const;
  Eigen::VectorXd defaultValues() const;
};

/// Cartesian q (7n), v (6n) and v̇ (6n) of the motion given by coordinate values, rates and
/// second derivatives (one entry per coordinate).
struct CartesianState {
  Eigen::VectorXd q, v, vdot;
};

/// Composes the Cartesian state down the tree. Bodies not reached by any joint keep their
/// reference pose at rest.
CartesianState composeState(const Model& model, const JointCoordinates& joints, const Eigen::VectorXd& coordinate,
                            const Eigen::VectorXd& rate, const Eigen::VectorXd& acceleration);

/// Orientation of M in F for the given coordinate values.
Mat3 jointRotation(const TreeJoint& joint, const Eigen::VectorXd& coordinate);

/// The driver rows D (one per coordinate, 6n columns) at the cached positions
/// (setPositions), with D_c J_c' = δ_cc' (see the top of this file).
Eigen::MatrixXd coordinateDriverRows(const Model& model, const Workspace& ws, const JointCoordinates& joints,
                                     const Eigen::VectorXd& coordinate);

}  // namespace girdle
