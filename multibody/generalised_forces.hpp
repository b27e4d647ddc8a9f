// Generalised forces about a set of generalised coordinates: what OpenSim's inverse dynamics
// reports, for any coordinates that can be written as GeneralisedCoordinates.
//
// With M v̇ + Φ_vᵀ λ = g + f (f the generalised force of the actuators, here the unknown), the
// power of f along the tangent T_c of coordinate c is, since Φ_v T_c = 0,
//     τ_c = T_cᵀ f = T_cᵀ (M v̇ − g),
// the force (N) or moment (N m) the actuators of x_c must supply: the dual of ẋ_c, as OpenSim's
// inverse dynamics defines it. For a joint tree with every coordinate in the set this is the
// driver-row solution of inverse_dynamics.hpp; for a subset (the arm's coordinates of the
// Quental model) each τ_c is still the generalised force of x_c, because it depends on T_c
// alone. g holds gravity, gyroscopic terms and the given point loads, no muscle forces.
// Consistency with the muscles: a segment of tension F contributes F r_ic (moment_arms.hpp) to
// τ_c, so a solve that balances the motion with muscles alone has Σ_i F_i r_ic = τ_c.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "multibody/dynamics.hpp"
#include "multibody/generalised_coordinates.hpp"
#include "multibody/workspace.hpp"

namespace girdle {

/// τ (one per coordinate) at the state (q, v, v̇); sets the workspace's positions and velocities.
Eigen::VectorXd generalisedForces(const Model& model, Workspace& ws, const GeneralisedCoordinates& coordinates,
                                  const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& vdot,
                                  const std::vector<PointLoad>& loads = {});

}  // namespace girdle
