// Joint coordinates over girdle's Cartesian model: the relative (OpenSim-style) description
// of a tree of joints, used to prescribe a motion by joint coordinates and to read
// generalised forces back.
//
// Each tree joint connects a parent frame F (fixed to the parent body, or ground) to a child
// frame M (fixed to the child body). X_FM, the pose of M in F, is a chain of elementary steps
// applied in order, each in the frame the earlier steps produced:
//   rotation     by θ about a unit axis a:          R ← R Rot(a, θ)
//   translation  by τ along a unit axis a:          p ← p + R a τ
//   ellipsoid    origin on an ellipsoid of semi-axes (A, B, C) along F's axes, at the
//                point D n with n the current z axis in F (D = diag(A, B, C)):  p ← D R ẑ
// where θ and τ are slope · x_c + offset of one coordinate c (or the constant offset). An
// OpenSim CustomJoint is its three translations (in F's axes, so first) followed by its three
// rotations; a ScapulothoracicJoint is three rotations, the ellipsoid step, a fixed quarter
// turn and the winging rotation (docs/osim-import.md). The joint is also a girdle
// constraint of the Model (weld, revolute, universal, spherical, scapulothoracic, or none
// for a free joint), so the Cartesian model holds the same mechanism.
//
// Velocities and accelerations follow the chain step by step: a rotation adds θ̇ n to the
// angular velocity ω (n its axis in F, turning with the earlier steps: ṅ = ω × n), a
// translation moves p with the rotating frame (ṗ += ω × d + R a τ̇ for d = R a τ), and the
// ellipsoid step gives ṗ = D (ω × n), p̈ = D (ω̇ × n + ω × (ω × n)).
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

/// One step of a joint's chain (see the top of this file). Its value (angle in rad or
/// length in m) is slope · x[coordinate] + offset, or the constant `offset` when
/// coordinate < 0.
struct JointStep {
  enum class Kind { kRotation, kTranslation, kEllipsoidOrigin };
  Kind kind = Kind::kRotation;
  Vec3 axis = Vec3::UnitZ();  // unit, in the frame the earlier steps produced; semi-axes for kEllipsoidOrigin
  int coordinate = -1;
  double slope = 1.0;
  double offset = 0.0;

  bool driven() const { return coordinate >= 0 && slope != 0.0 && kind != Kind::kEllipsoidOrigin; }
};

struct TreeJoint {
  std::string name;
  std::string kind;      // the Model constraint's kind ("weld", "revolute", "spherical", ...), or "free"
  int constraint = -1;   // index of the joint's constraint in the Model; -1 for a free joint
  int parent = kGround;  // body indices
  int child = 0;
  Vec3 s_PF = Vec3::Zero();  // F's origin in the parent's (centre-of-mass) frame
  Mat3 R_PF = Mat3::Identity();
  Vec3 s_CM = Vec3::Zero();  // M's origin in the child's (centre-of-mass) frame
  Mat3 R_CM = Mat3::Identity();
  std::vector<JointStep> steps;
};

struct JointCoordinate {
  std::string name;
  int joint = 0;               // index into JointCoordinates::joints
  double default_value = 0.0;  // rad, or m for a translation
  double range_min = -1e300, range_max = 1e300;
  bool locked = false;
  bool rotational = true;  // false: a translation (metres in motion files, never converted from degrees)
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

/// The motion of M relative to F, all in F: pose, velocity and acceleration (p, ṗ, p̈ are
/// M's origin and its derivatives as seen in F).
struct RelativeMotion {
  Mat3 R = Mat3::Identity();
  Vec3 p = Vec3::Zero(), p_rate = Vec3::Zero(), p_acc = Vec3::Zero();
  Vec3 w = Vec3::Zero(), w_rate = Vec3::Zero();
};

/// X_FM and its first two time derivatives for coordinate values, rates and accelerations.
RelativeMotion jointMotion(const TreeJoint& joint, const Eigen::VectorXd& coordinate, const Eigen::VectorXd& rate,
                           const Eigen::VectorXd& acceleration);

/// X_FM at the given coordinate values.
RelativeMotion jointPose(const TreeJoint& joint, const Eigen::VectorXd& coordinate);

/// The driver rows of some coordinates of one joint (one row each) at coordinate values x
/// (all coordinates), as blocks on the velocity coordinates of the joint's child (columns
/// 0–5) and parent (6–11; zero when the parent is ground), from the bodies' frames (e.g.
/// Workspace::frames): D_c J_c' = δ_cc' over the joint's coordinates.
using JointDriverRows = Eigen::Matrix<double, Eigen::Dynamic, 12>;
JointDriverRows jointDriverRows(const TreeJoint& joint, const std::vector<int>& coordinates, const Eigen::VectorXd& x,
                                const std::vector<BodyFrame>& frames);

/// The driver rows D (one per coordinate, 6n columns) at the cached positions
/// (setPositions), with D_c J_c' = δ_cc' (see the top of this file).
Eigen::MatrixXd coordinateDriverRows(const Model& model, const Workspace& ws, const JointCoordinates& joints,
                                     const Eigen::VectorXd& coordinate);

}  // namespace girdle
