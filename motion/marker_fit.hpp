// Inverse kinematics from landmarks: the pose that best fits measured marker positions while
// satisfying every constraint.
//
// Problem. Model markers m (a body b_m and a point s_m in its frame, a weight w_m ≥ 0) and
// measured positions x_m (global frame = the model's ground; m):
//     minimise  ½ Σ_m w_m |r_b + R_b s_m − x_m|²    subject to   Φ(q) = 0.
// Method: Gauss–Newton sequential quadratic programming in velocity space. At q, with the
// marker Jacobian J_m = [I, −R_b s̃_m] (columns of body b: δp = δr + R(δθ' × s)),
//     [ H + μD   Φ_vᵀ ] [δ]   [ −Σ w_m J_mᵀ e_m ]
//     [ Φ_v      0    ] [λ] = [ −Φ(q)            ],     H = Σ w_m J_mᵀ J_m,
// e_m the marker errors, D = defaultKinematicWeights (a small damping μD keeps directions the
// markers cannot see — the clavicle's axial rotation — where they are, like the
// Levenberg–Marquardt term); δ is applied by integratePositions (Euler parameters by the
// exponential map). Steps longer than 0.2 rad or 0.05 m are scaled down. Stops when
// |Φ|∞ ≤ constraint_tolerance_m and either |δ|∞ ≤ step_tolerance or the Newton decrement
// δᵀ(H + μD)δ ≤ decrement_tolerance (the first can fail in directions no marker sees, where
// round-off keeps the step from vanishing; the second weighs those by their curvature). The dense KKT system (6n + rows) is
// solved by LU; it is small (75 for the Quental model).
//
// Default markers: the model's landmarks named as the ISB landmarks, with the body that
// carries the ISB meaning: IJ (Thorax), SC (Clavicle), AC (Scapula), TS, AI (Scapula),
// GH (Humerus), US (Ulna), RS (Radius), and the elbow centre HUC (Humerus) for a measured
// "EJC"/"EL_EM" marker or the midpoint of measured EL and EM (the model has no epicondyles).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "multibody/model.hpp"
#include "multibody/workspace.hpp"

namespace girdle::motion {

struct ModelMarker {
  std::string name;   // as in the measured data
  int body = 0;
  Vec3 p_B = Vec3::Zero();
  double weight = 1.0;
};

/// The default markers above (those the model has landmarks for).
std::vector<ModelMarker> defaultModelMarkers(const Model& model);

struct MarkerFitOptions {
  double damping = 1e-6;
  double step_tolerance = 1e-13;        // |δ|∞
  double decrement_tolerance = 1e-26;   // δᵀ(H + μD)δ (m², weighted): ~1e-13 m of marker motion
  double constraint_tolerance_m = 1e-12;
  int max_iterations = 100;
};

struct MarkerFitResult {
  Eigen::VectorXd q;
  bool converged = false;
  int iterations = 0;
  double max_residual_m = 0.0;   // |Φ|∞
  Eigen::VectorXd error_m;       // |marker error| per marker (NaN: not measured)
  std::string message;
};

/// Fits markers (targets: 3 per marker, NaN = missing in this frame) from q_start.
MarkerFitResult fitMarkers(const Model& model, Workspace& ws, const std::vector<ModelMarker>& markers,
                           const Eigen::VectorXd& targets, const Eigen::VectorXd& q_start,
                           const MarkerFitOptions& options = {});

}  // namespace girdle::motion
