// Poses, velocities and accelerations that satisfy the constraints, from a prescribed motion.
//
// A prescribed motion is a function of time t ↦ (q_d(t), v_d(t), v̇_d(t)): a desired pose
// that need not satisfy Φ = 0 (joint angles from a regression or a file, markers) and, where
// known, its exact rates. Per frame:
//
// 1. Pose. q(t) = fit(q_d(t)): the core's projectPositions, a weighted least-norm Newton
//    iteration onto Φ(q) = 0 from q_d, with per-component weights W (6 per body, velocity
//    order); +∞ holds a component at its prescribed value (e.g. the humerus orientation).
//    The iteration is deterministic and smooth in q_d, so t ↦ q(t) is a smooth path.
// 2. Velocity and acceleration. Two methods:
//    * fitted_path (default): the derivatives of the delivered path itself, by central
//      differences of the fit on the manifold with a step δ (default 1 ms):
//          v ≈ [d(q, q⁺) − d(q, q⁻)] / 2δ,     v̇ ≈ [d(q, q⁺) + d(q, q⁻)] / δ²,
//      with d(q, q') = (r' − r, log(p* ⊗ p')) per body (exact to O(δ²); for the rotation part
//      the body-frame rotation vector φ(s) = s ω' + s²/2 ω̇' + O(s³)), held components replaced
//      by their exact prescribed rates; then projectVelocities and projectAccelerations make
//      Φ_v v = 0 and Φ_v v̇ = γ hold to round-off (the corrections are of the size of the
//      differencing error).
//    * projected_prescribed: v = projectVelocities(v_d), v̇ = projectAccelerations(v̇_d):
//      consistent with the constraints, but not the derivative of the fitted path when q_d
//      is off the manifold (the error grows with the distance from q_d to q and the
//      curvature of the manifold); cheaper (one fit per frame instead of three).
//    The first is what a user expects (v = dq/dt of the poses delivered); docs/motions.md §4
//    gives the numbers for the default abduction.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>

#include "motion/motion.hpp"
#include "multibody/kinematic_analysis.hpp"
#include "multibody/model.hpp"
#include "multibody/workspace.hpp"

namespace girdle::motion {

struct PrescribedFrame {
  Eigen::VectorXd q;     // desired pose (7 per body)
  Eigen::VectorXd v;     // its velocity (6 per body): exact where known, else zeros
  Eigen::VectorXd vdot;  // its acceleration (6 per body)
};
using PrescribedPath = std::function<PrescribedFrame(double t)>;

enum class DerivativeMethod { kFittedPath, kProjectedPrescribed };

struct KinematicsOptions {
  double tolerance_m = 1e-13;  // assembly tolerance on |Φ|∞
  int max_iterations = 50;
  DerivativeMethod derivatives = DerivativeMethod::kFittedPath;
  double step_s = 1e-3;  // δ of the central differences (fitted_path)
};

struct FrameKinematics {
  Eigen::VectorXd q, v, vdot;
  bool assembled = false;
  double max_residual_m = 0.0;
  int iterations = 0;
  std::string message;  // why not assembled, or why the derivatives fell back
};

/// d(q, q') per body: (r' − r, log(p* ⊗ p')), 6 per body.
Eigen::VectorXd poseDifference(const Model& model, const Eigen::VectorXd& q_from, const Eigen::VectorXd& q_to);

/// The fitted pose of a prescribed frame (step 1).
ProjectionResult fitPose(const Model& model, Workspace& ws, const Eigen::VectorXd& q_desired,
                         const Eigen::VectorXd& weights, const KinematicsOptions& options);

/// Step 2 from fitted poses at t − h, t, t + h: the central differences, with the components
/// whose weight is +∞ taken from v_held / vdot_held, then projected so that Φ_v v = 0 and
/// Φ_v v̇ = γ at q.
void consistentRates(const Model& model, Workspace& ws, const Eigen::VectorXd& q, const Eigen::VectorXd& q_minus,
                     const Eigen::VectorXd& q_plus, double h, const Eigen::VectorXd& weights,
                     const Eigen::VectorXd& v_held, const Eigen::VectorXd& vdot_held, Eigen::VectorXd& v,
                     Eigen::VectorXd& vdot);

/// Steps 1 and 2 at time t.
FrameKinematics frameKinematics(const Model& model, Workspace& ws, const PrescribedPath& path, double t,
                                const Eigen::VectorXd& weights, const KinematicsOptions& options);

/// Every frame of `times` into `motion` (q, v, vdot, status, max_residual_m, issues).
void computeMotion(const Model& model, const PrescribedPath& path, const Eigen::VectorXd& times,
                   const Eigen::VectorXd& weights, const KinematicsOptions& options, Motion& motion);

/// Largest |Φ_v v| and |Φ_v v̇ − γ| of frame k (for checks and reports).
struct ConsistencyCheck {
  double position_m = 0.0, velocity = 0.0, acceleration = 0.0;
};
ConsistencyCheck checkFrame(const Model& model, Workspace& ws, const Motion& motion, int k);

}  // namespace girdle::motion
