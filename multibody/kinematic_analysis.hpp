// Position, velocity and acceleration analysis on the constraint manifold.
//
// All three solve the same weighted least-norm problem in velocity space,
//     minimise ½ Σ_j w_j x_j²   subject to   Φ_v x = r,   x_j = 0 where w_j = +∞,
// whose solution is x = W⁻¹ Φ_vᵀ (Φ_v W⁻¹ Φ_vᵀ)⁻¹ r, factorised with CHOLMOD:
//   * projectPositions: Newton steps with r = −Φ(q), each integrated onto q (Euler
//     parameters by the exponential map) until |Φ|∞ ≤ tolerance;
//   * projectVelocities: the consistent velocity closest to a desired one, r = −Φ_v v_d;
//   * projectAccelerations: r = γ − Φ_v v̇_d.
// Weights (6 per body, same order as v) say how reluctant each component is to move; +∞
// holds it at the given value, which is how an independent (driven) motion is prescribed.
// Default weights: 1 for translations (m²) and ℓ² = (0.1 m)² for rotations (rad²), so a
// rotation of one radian costs like a translation of 0.1 m.
#pragma once

#include <Eigen/Core>
#include <string>

#include "multibody/model.hpp"
#include "multibody/workspace.hpp"

namespace girdle {

/// Default weights (see above).
Eigen::VectorXd defaultKinematicWeights(const Model& model);

struct ProjectionOptions {
  double tolerance_m = 1e-12;  // on max |Φ| (metres; orientation rows in radians)
  int max_iterations = 50;
};

struct ProjectionResult {
  Eigen::VectorXd q;  // projected positions (unit Euler parameters)
  bool converged = false;
  int iterations = 0;
  double max_residual = 0.0;    // max |Φ| at q
  bool rank_deficient = false;  // Φ_v W⁻¹ Φ_vᵀ was singular: redundant or unreachable constraints
  std::string message;
};

ProjectionResult projectPositions(const Model& model, Workspace& ws, const Eigen::VectorXd& q_guess,
                                  const Eigen::VectorXd& weights, const ProjectionOptions& options = {});
ProjectionResult projectPositions(const Model& model, Workspace& ws, const Eigen::VectorXd& q_guess);

/// Requires setPositions; returns v with Φ_v v = 0.
Eigen::VectorXd projectVelocities(const Model& model, Workspace& ws, const Eigen::VectorXd& v_desired,
                                  const Eigen::VectorXd& weights);
/// Requires setPositions and setVelocities; returns v̇ with Φ_v v̇ = γ.
Eigen::VectorXd projectAccelerations(const Model& model, Workspace& ws, const Eigen::VectorXd& a_desired,
                                     const Eigen::VectorXd& weights);

/// Numerical rank of Φ_v at the cached positions: dense column-pivoting QR (threshold
/// relative_tolerance) up to kDenseRankColumns velocity coordinates; beyond, so that large
/// models stay within memory and seconds, the pivots of a shifted LDLᵀ of the row-normalised
/// Gram matrix, which tell a dependent row at a singular-value ratio of 1e-6 (the cpp says why).
inline constexpr int kDenseRankColumns = 600;
int constraintJacobianRank(const Model& model, Workspace& ws, double relative_tolerance = 1e-10);

}  // namespace girdle
