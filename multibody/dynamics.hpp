// Newton–Euler equations of the constrained multibody system in velocity space:
//     M v̇ + Φ_vᵀ λ = g(q, v),     Φ_v v̇ = γ,
// with, per body i (origin at its centre of mass),
//     M_i = diag(m_i I₃, J'_i)                        (constant: ω' is in the body frame)
//     g_i = ( m_i g + Σ F ,  Σ s' × (Rᵀ F) − ω' × J'_i ω' )
// (force in the global frame, moment in the body frame). External loads are point forces
// fixed to a body. Reactions are −Φ_vᵀ λ (see reactions.hpp and docs/conventions.md).
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

#include "multibody/model.hpp"
#include "multibody/workspace.hpp"

namespace girdle {

/// A force applied at a point fixed to a body (e.g. a hand-held mass at the hand).
struct PointLoad {
  int body = 0;
  Vec3 p_BP_B = Vec3::Zero();   // point of application in the body frame (m)
  Vec3 force_G = Vec3::Zero();  // N, global frame
};

/// The constant block-diagonal mass matrix (6n × 6n).
Eigen::SparseMatrix<double> massMatrix(const Model& model);
/// g(q, v): gravity, gyroscopic terms and point loads, at the cached positions and velocities.
void appliedForces(const Model& model, const Workspace& ws, const std::vector<PointLoad>& loads, Eigen::VectorXd& g);

struct ForwardDynamicsResult {
  Eigen::VectorXd acceleration;  // v̇ (6n)
  Eigen::VectorXd multipliers;   // λ (one per Φ_v row)
};

/// Accelerations and multipliers under the applied forces alone (no actuators): what a
/// passive mechanism does. Needs every body to have positive mass and inertia; throws
/// std::invalid_argument naming the body otherwise. Requires setPositions/setVelocities.
ForwardDynamicsResult forwardDynamics(const Model& model, Workspace& ws, const std::vector<PointLoad>& loads);

struct MultiplierFit {
  Eigen::VectorXd multipliers;  // λ minimising |M v̇ + Φ_vᵀ λ − g|
  Eigen::VectorXd residual;     // M v̇ + Φ_vᵀ λ − g: the generalised force the joints cannot
                                // supply (zero when the motion is passive-consistent)
};

/// Least-squares multipliers for a given consistent acceleration (inverse dynamics
/// without actuators). Works with massless bodies. Requires setPositions/setVelocities.
MultiplierFit fitMultipliers(const Model& model, Workspace& ws, const Eigen::VectorXd& acceleration,
                             const std::vector<PointLoad>& loads);

}  // namespace girdle
