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
// δᵀ(H + μD)δ ≤ decrement_tolerance + relative_decrement_tolerance · Σ w_m|e_m|² (the first
// can fail in directions no marker sees, where round-off keeps the step from vanishing; the
// second weighs those by their curvature, and relative to the objective because measured
// markers never fit exactly: with residuals of centimetres Gauss–Newton converges only
// linearly, and an absolute test would wait for steps far below any physical meaning). The dense KKT system (6n + rows)
// is solved by LU; it is small (75 for the Quental model).
//
// Default markers: the model's landmarks named as the ISB landmarks (Wu et al. 2005), each on
// the body that carries its ISB meaning (isbMarkerBodies: IJ, PX, C7, T8 on the Thorax; SC on
// the Clavicle; AC, AA, TS, AI, PC on the Scapula; GH, EL, EM on the Humerus; US on the Ulna;
// RS on the Radius; the elbow centre HUC for a measured "EJC"/"HUC" marker or the midpoint
// "EL_EM" of measured EL and EM), then every other landmark whose name one body alone carries
// (a personalised model's registered markers such as ACv, ACd).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "multibody/model.hpp"
#include "multibody/workspace.hpp"

namespace girdle::motion {

struct ModelMarker {
  std::string name;  // as in the measured data
  int body = 0;
  Vec3 p_B = Vec3::Zero();
  double weight = 1.0;
};

struct IsbMarkerBody {
  const char* marker;
  const char* body;
  const char* landmark;
};
const std::vector<IsbMarkerBody>& isbMarkerBodies();

/// A model marker a file may lack but give as the midpoint of other points (AC from the
/// ventral and dorsal acromioclavicular points ACv, ACd; the elbow centre EL_EM from EL and EM).
struct CompositeMarker {
  std::string target;
  std::vector<std::string> parts;
  std::string description;
};
const std::vector<CompositeMarker>& compositeMarkers();

/// The default markers above (those the model has landmarks for).
std::vector<ModelMarker> defaultModelMarkers(const Model& model);

/// A soft target on one scalar function r(q) of the pose, for a direction the markers cannot
/// see (motion/clavicle_rotation_prior.hpp): adds weight · r² to the objective, r linearised by
/// its gradient in the velocity coordinates.
class PoseTarget {
 public:
  virtual ~PoseTarget() = default;
  /// r at the pose `ws` holds (q), and dr/dv (velocityCoordinateCount() entries) in `gradient`.
  virtual double residual(const Workspace& ws, const Eigen::VectorXd& q, Eigen::VectorXd& gradient) const = 0;
  /// m² per unit² of r: the marker error (m, weight 1) that costs as much as r = 1.
  virtual double weight() const = 0;
};

struct MarkerFitOptions {
  std::vector<std::shared_ptr<const PoseTarget>> pose_targets;
  double damping = 1e-6;
  double step_tolerance = 1e-13;                // |δ|∞
  double decrement_tolerance = 1e-26;           // δᵀ(H + μD)δ (m², weighted): ~1e-13 m of marker motion
  double relative_decrement_tolerance = 1e-14;  // × the objective Σ w|e|² (m²)
  double constraint_tolerance_m = 1e-12;
  int max_iterations = 100;
};

struct MarkerFitResult {
  Eigen::VectorXd q;
  bool converged = false;
  int iterations = 0;
  double max_residual_m = 0.0;  // |Φ|∞
  double objective_m2 = 0.0;    // Σ w_m |e_m|² at q
  Eigen::VectorXd error_m;      // |marker error| per marker (NaN: not measured)
  std::string message;
};

/// Fits markers (targets: 3 per marker, NaN = missing in this frame) from q_start.
MarkerFitResult fitMarkers(const Model& model, Workspace& ws, const std::vector<ModelMarker>& markers,
                           const Eigen::VectorXd& targets, const Eigen::VectorXd& q_start,
                           const MarkerFitOptions& options = {});

}  // namespace girdle::motion
