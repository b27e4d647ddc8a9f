// Inverse dynamics in joint coordinates: the generalised forces that make the model follow a
// prescribed coordinate motion (what OpenSim's InverseDynamicsTool reports), and the joint
// reactions that go with them.
//
// The Cartesian equations of motion with one driver row per coordinate
// (joint_coordinates.hpp) appended to the joint constraints,
//     M v̇ + Φ_vᵀ λ + Dᵀ μ = g(q, v),
// are solved for (λ, μ) at the composed state; for a tree with every coordinate driven
// [Φ_v; D] is square and the solution unique. τ = −μ: the generalised force the actuators
// of the coordinate apply (a moment about the joint axis for a revolute coordinate).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "multibody/dynamics.hpp"
#include "multibody/joint_coordinates.hpp"
#include "multibody/workspace.hpp"

namespace girdle {

struct InverseDynamicsResult {
  Eigen::VectorXd generalised_forces;  // τ, one per coordinate (N m or N)
  Eigen::VectorXd multipliers;         // λ of the joint constraints (for reactionOnBody)
  double residual = 0.0;               // max |M v̇ + Φ_vᵀ λ + Dᵀ μ − g|: not zero when
                                       // [Φ_v; D] does not span the motion's forces
};

/// Sets the workspace to the composed state and solves the equations above.
InverseDynamicsResult inverseDynamics(const Model& model, Workspace& ws, const JointCoordinates& joints,
                                      const Eigen::VectorXd& coordinate, const Eigen::VectorXd& rate,
                                      const Eigen::VectorXd& acceleration, const std::vector<PointLoad>& loads = {});

}  // namespace girdle
