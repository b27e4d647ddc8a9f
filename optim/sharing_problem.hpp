// The muscle-force-sharing problem over all frames of a motion, as numbers: independent of
// the multibody model, of the muscle paths and of the optimiser (the Ipopt adapter reads it;
// a model builder writes it; tests write small ones by hand).
//
// Theory (Quental et al. 2012 §2.5, eq. (6); DESIGN §2.4; docs/sharing-problem.md).
// Frame t has n_v velocity coordinates (6 per body), k constraint multipliers λ (the rows of
// Φ_v), m muscle segments and r reserve actuators. The velocity-space equations of motion
//     M v̇ + Φ_vᵀ λ = g + Σ_i (a_i C_i + P_i) Q_i + Σ_j u_j S_j d_j
// are linear in the variables x_t = [a (m) | λ (k) | u (r)]:
//     Φ_vᵀ λ − Σ_i a_i C_i Q_i − Σ_j u_j S_j d_j  =  g − M v̇ + Σ_i P_i Q_i            (n_v rows)
//   Q_i  generalised force of a unit tension of segment i, −(∂L_i/∂v)ᵀ (6 per body: force in
//        N per N, global; moment in N·m per N, body frame), mostly zero;
//   C_i  active tendon-force coefficient F0 f_L f_V cos α (N per unit activation);
//   P_i  passive tendon force F0 f_PE cos α (N);
//   K_i  active fibre coefficient F0 f_L f_V (N per unit a): F_CE = K a (energy, stress);
//   d_j  reserve direction (unit generalised force), S_j its strength (N or N·m per unit u).
// The rows are in N (force rows) and N·m (moment rows). The generalised force constraint k
// applies to body X is −Φ_{k,X}ᵀ λ_k (docs/conventions.md §4).
//
// Bounds: a_min ≤ a ≤ a_max per muscle; λ free unless a frame bounds it (the ST contact:
// λ_ST ≤ −N_min/s); |u| ≤ u_max. Linear inequality rows G_t [a; λ] ≤ h_t per frame
// (the GH stability polygon and any user rows: stability_constraints.hpp).
//
// Coupling between consecutive frames t, t+1 (Δt = t_{t+1} − t_t), per muscle:
//   activation   a_{t+1} ≤ a_t + α (a_max − a_t)      α = Δt/τ_act          (forward Euler)
//   deactivation a_{t+1} ≥ a_t − β' (a_t − a_min)     β' = Δt/τ_deact       (forward Euler)
// i.e. the DESIGN bounds a_{t+1} ≤ a_t + Δt(1 − a_t)/τ_act, a_{t+1} ≥ a_t(1 − Δt/τ_deact)
// for the excitation range [0, 1]; with ActivationDiscretisation::kExponential,
// α = 1 − exp(−Δt/τ_act), β' = 1 − exp(−Δt/τ_deact): the exact reachable set of
// τ ȧ = u − a under a constant extreme excitation. Forward Euler gives no constraint when
// Δt ≥ τ (e.g. Δt = 50 ms against τ_act = 15 ms, τ_deact = 50 ms); the exponential form
// always does. Optional smoothness penalty w_s Σ_t Σ_i (a_{t+1,i} − a_{t,i})²/Δt (J).
//
// Objectives (per frame, summed over frames; all convex, see docs/sharing-problem.md §6):
//   Energy (default)     Σ_i c1 V_i K_i a_i/PCSA_i + c2 V_i a_i + c3 a_i²    (J)
//   ActivationPower      Σ_i |a_i|^p                  (p = 2: OpenSim static optimisation)
//   StressPower          Σ_i (K_i a_i/PCSA_i)^p       (Pa^p; contractile stress)
//   MinMaxActivation     z_t + ε Σ_i a_i²  with a_i ≤ z_t  (one bound variable per frame)
// plus Σ_j w_j u_j² for reserves (w_j |u_j|^p for an activation-like reserve under
// ActivationPower: an OpenSim CoordinateActuator) and ε_λ Σ λ² if a multiplier regularisation is set.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <algorithm>
#include <limits>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "multibody/error.hpp"
#include "muscles/energy_cost.hpp"
#include "muscles/muscle_parameters.hpp"
#include "optim/joint_stability.hpp"
#include "optim/objective_kind.hpp"

namespace girdle {

inline constexpr double kUnbounded = std::numeric_limits<double>::infinity();

/// Invalid sharing-problem data; the message names the frame, the element and the field.
class SharingProblemError : public Error {
 public:
  explicit SharingProblemError(const std::string& message) : Error(message) {}
};

/// The per-muscle constants the sharing problem needs.
struct SharingMuscle {
  std::string name;
  double min_activation = 0.0;
  double max_activation = 1.0;
  double pcsa = 0.0;                          ///< m² (energy and stress objectives)
  double volume = 0.0;                        ///< m³ (energy objective)
  double activation_time_constant = 0.015;    ///< τ_act (s)
  double deactivation_time_constant = 0.050;  ///< τ_deact (s)
};

/// The sharing constants of muscle p (bounds, PCSA, volume, time constants).
SharingMuscle sharingMuscle(const MuscleParameters& p);

/// A reserve actuator: a generalised force u · S · d added to the equations of motion.
struct ReserveActuator {
  std::string name;
  int coordinate = -1;  ///< d = unit vector of this velocity coordinate; −1: d from SharingFrame::reserve_directions
  double strength = 1.0;              ///< S (N or N·m per unit u)
  double weight = 1.0;                ///< cost w u² (J)
  double max_magnitude = kUnbounded;  ///< |u| ≤ this
  /// One-sided bounds besides |u| ≤ max_magnitude (an OpenSim actuator's min_control and
  /// max_control): min_value ≤ u ≤ max_value.
  double min_value = -kUnbounded;
  double max_value = kUnbounded;
  /// The objective term of u: false, weight · u² (a reserve); true, the muscles' own term
  /// weight · |u|^p under the ActivationPower objective (p its exponent; OpenSim's static
  /// optimisation counts its actuators' controls so), weight · u² under the other objectives.
  bool activation_like = false;

  double lower() const { return std::max(-max_magnitude, min_value); }
  double upper() const { return std::min(max_magnitude, max_value); }
};

/// Which kind of requirement an inequality row expresses (for reports).
enum class InequalityKind { kGlenohumeralStability, kGlenohumeralCompression, kUser };

/// Linear rows G [a; λ] ≤ h on one frame's activations (columns 0…m−1) and multipliers
/// (columns m…m+k−1). Stored row by row (sorted, unique columns per row).
class FrameInequalities {
 public:
  /// Adds the row Σ values[j] x[columns[j]] ≤ upper; returns its index. Repeated columns
  /// are summed. Throws SharingProblemError on a negative column or a non-finite value.
  int addRow(std::span<const int> columns, std::span<const double> values, double upper, InequalityKind kind,
             std::string label);

  int rows() const { return static_cast<int>(upper_.size()); }
  std::span<const int> columns(int row) const;
  std::span<const double> values(int row) const;
  double upper(int row) const { return upper_.at(row); }
  InequalityKind kind(int row) const { return kinds_.at(row); }
  const std::string& label(int row) const { return labels_.at(row); }
  int nonZeros() const { return static_cast<int>(cols_.size()); }

 private:
  std::vector<int> start_{0};
  std::vector<int> cols_;
  std::vector<double> vals_;
  std::vector<double> upper_;
  std::vector<InequalityKind> kinds_;
  std::vector<std::string> labels_;
};

/// All the numbers of one frame.
struct SharingFrame {
  double time_s = 0.0;
  Eigen::SparseMatrix<double> constraint_jacobian;  ///< Φ_v (k × n_v)
  Eigen::VectorXd inertial_force;                   ///< M v̇ (n_v)
  Eigen::VectorXd applied_force;                    ///< g (n_v): gravity, gyroscopic terms, external loads
  Eigen::SparseMatrix<double> unit_tension_force;   ///< n_v × m, column i = Q_i
  Eigen::VectorXd active_tendon_coefficient;        ///< C (m), N per unit a, ≥ 0
  Eigen::VectorXd passive_tendon_force;             ///< P (m), N
  Eigen::VectorXd active_fibre_coefficient;         ///< K (m), N per unit a; empty: K = C
  Eigen::SparseMatrix<double>
      reserve_directions;  ///< n_v × r: column j = d_j for reserves with coordinate −1 (else ignored; may be empty)
  Eigen::VectorXd multiplier_lower;  ///< k, or empty (free)
  Eigen::VectorXd multiplier_upper;  ///< k, or empty (free)
  /// r, or empty: this frame's bounds on the reserves u, within each actuator's own
  /// (ReserveActuator::lower/upper); the lexicographic refinement of solveSharing sets them.
  Eigen::VectorXd reserve_lower, reserve_upper;
  FrameInequalities inequalities;
  std::vector<GlenohumeralStabilitySpec> glenohumeral;      ///< recorded by addGlenohumeralStability
  std::vector<ScapulothoracicContactSpec> scapulothoracic;  ///< recorded by addScapulothoracicCompression
};

struct SharingObjective {
  ObjectiveKind kind = ObjectiveKind::kEnergy;
  /// Energy weights; unset: decidedEnergyCostWeights(mean muscle volume).
  std::optional<EnergyCostWeights> energy_weights;
  double exponent = 2.0;  ///< p ≥ 1 (ActivationPower, StressPower)
  /// StressPower: the NLP minimises Σ (F/(PCSA σ_ref))^p (same optimum, objective of order
  /// one for Ipopt's tolerances); reported objectives are in Pa^p.
  double stress_reference_Pa = kDefaultSpecificTension_Pa;
  double minmax_regularisation = 1e-3;     ///< ε of the min–max objective (per unit a²)
  double multiplier_regularisation = 0.0;  ///< ε_λ (J per λ²): makes λ unique if Φ_v is rank-deficient
};

enum class ActivationDiscretisation { kForwardEuler, kExponential };

struct CouplingOptions {
  /// Activation-dynamics bounds between consecutive frames. Unset: on in global mode, off
  /// in per-frame mode (where, when on, they bound a_t by the solved a_{t−1}).
  std::optional<bool> activation_dynamics;
  ActivationDiscretisation discretisation = ActivationDiscretisation::kForwardEuler;
  double smoothness_weight = 0.0;  ///< w_s (J·s)
};

struct SharingProblem {
  std::vector<SharingMuscle> muscles;
  std::vector<ReserveActuator> reserves;
  std::vector<SharingFrame> frames;            ///< strictly increasing time_s
  std::vector<std::string> coordinate_labels;  ///< n_v labels of the equation rows (optional)
  std::vector<std::string> multiplier_labels;  ///< k labels (optional)
  SharingObjective objective;
  CouplingOptions coupling;

  int frameCount() const { return static_cast<int>(frames.size()); }
  int muscleCount() const { return static_cast<int>(muscles.size()); }
  int reserveCount() const { return static_cast<int>(reserves.size()); }
  /// n_v and k (of frame 0; 0 without frames).
  int coordinateCount() const;
  int multiplierCount() const;
};

/// Throws SharingProblemError at the first inconsistency (sizes, signs, times, bounds,
/// objective parameters), naming the frame and the field.
void validate(const SharingProblem& problem);

/// The energy weights the problem uses (its own, or the decided default).
EnergyCostWeights effectiveEnergyWeights(const SharingProblem& problem);

/// coordinate_labels[c], or "q<c>" without labels.
std::string coordinateLabel(const SharingProblem& problem, int coordinate);

/// The bounds of reserve j in frame f: the actuator's own, narrowed by the frame's.
double reserveLower(const SharingProblem& problem, const SharingFrame& frame, int reserve);
double reserveUpper(const SharingProblem& problem, const SharingFrame& frame, int reserve);

/// Right-hand side e_t = g − M v̇ + Σ P_i Q_i of frame t (n_v).
Eigen::VectorXd equationRightHandSide(const SharingFrame& frame);
/// Φ_vᵀ λ − Σ a_i C_i Q_i − Σ u_j S_j d_j − e_t (n_v): zero when the equations hold.
Eigen::VectorXd equationResidual(const SharingProblem& problem, int frame, const Eigen::Ref<const Eigen::VectorXd>& a,
                                 const Eigen::Ref<const Eigen::VectorXd>& lambda,
                                 const Eigen::Ref<const Eigen::VectorXd>& u);

/// Coefficients of the activation-dynamics bounds of one muscle over an interval Δt:
///   a_{t+1} ≤ (1 − activation) a_t + activation · a_max,
///   a_{t+1} ≥ (1 − deactivation) a_t + deactivation · a_min.
struct ActivationStep {
  double activation = 0.0;    ///< α = Δt/τ_act (Euler) or 1 − exp(−Δt/τ_act)
  double deactivation = 0.0;  ///< β' = Δt/τ_deact (Euler) or 1 − exp(−Δt/τ_deact)
};
ActivationStep activationStep(const SharingMuscle& muscle, double dt_s, ActivationDiscretisation d);

/// Reserves on the given velocity coordinates (all when empty), strength S, weight w,
/// named "<label or q#>_reserve".
void addCoordinateReserves(SharingProblem& problem, double strength, double weight,
                           const std::vector<int>& coordinates = {});

}  // namespace girdle
