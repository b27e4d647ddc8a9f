// The sharing problem over a range of frames written as a standard-form NLP
//     min f(x)   s.t.   g_l ≤ J x ≤ g_u,   x_l ≤ x ≤ x_u
// (all constraints are linear: g(x) = J x with a constant sparse J), with its sparsity
// declared once and its values written on demand. This is what the Ipopt adapter
// (ipopt_adapter.hpp) hands to Ipopt; it does not know Ipopt.
//
// Two exact formulations of the same problem:
//
// Full (the paper's): frame s of the range (global frame t = first + s) owns the variables
//     x_s = [a (m) | λ (k) | u (r) | z (1, min–max only)]
// and the rows [equations of motion (n_v) | its inequality rows | min–max rows a_i − z ≤ 0].
// Multiplier bounds (ST compression) are variable bounds.
//
// Reduced: λ is eliminated frame by frame. With Φ_vᵀ P = Q [R; 0] (column-pivoted QR,
// Q = [Q1 Q2], Q1 n_v × k) and B = [C∘Q | S∘d] the equations Φ_vᵀ λ = e + B [a; u] are
// equivalent, when Φ_v has full row rank k, to
//     Q2ᵀ B [a; u] = −Q2ᵀ e                       (n_v − k rows: the equilibrium of the free
//                                                  degrees of freedom)
//     λ = Λ0 + Λ1 [a; u],  Λ0 = P R⁻¹ Q1ᵀ e,  Λ1 = P R⁻¹ Q1ᵀ B   (explicit).
// The inequality rows on λ and the multiplier bounds become rows on [a; u]. The variables
// are x_s = [a | u | z] and λ is recovered from Λ0, Λ1. The per-frame block of the KKT
// matrix shrinks from m + k + n_v + rows to m + (n_v − k) + rows, which is what makes
// the all-frames solve fast with a dense-block sparse factorisation (MUMPS). It needs full
// row rank of every frame's Φ_v and no multiplier regularisation.
//
// The activation-dynamics rows of the interval (s−1, s) follow all frame rows, per muscle:
//     a_{s,i} − (1 − α_i) a_{s−1,i} ≤ α_i a_max,i          (activation)
//     a_{s,i} − (1 − β_i) a_{s−1,i} ≥ β_i a_min,i          (deactivation)
// A row is left out when the variable bounds already imply it (α ≥ 1, or β ≥ 1: forward
// Euler with Δt ≥ τ), since it can never be active. For a range that starts after frame 0
// with fixed previous activations a⁻ (per-frame mode with coupling), the bounds apply to
// a_0 as variable bounds, and the smoothness term to a⁻ is a fixed quadratic.
//
// The objective is separable per frame except the smoothness term; its Hessian is
// diagonal plus the smoothness off-diagonals (a_{s,i}, a_{s−1,i}), lower triangle.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "optim/coupling_mask.hpp"
#include "optim/sharing_problem.hpp"

namespace girdle {

enum class SharingFormulation {
  kAuto,     ///< kReduced when possible (full row rank of every Φ_v, no multiplier regularisation), else kFull
  kFull,     ///< λ as variables (the paper's formulation)
  kReduced,  ///< λ eliminated per frame (exact when Φ_v has full row rank)
};
const char* toString(SharingFormulation f);

/// Whether the reduced formulation applies to frames [first, first + count): every Φ_v has
/// full row rank (relative tolerance `rank_tolerance` on the pivots of its QR) and no
/// multiplier regularisation is set. `reason` (optional) says why not.
bool reducedFormulationApplies(const SharingProblem& problem, int first, int count, std::string* reason = nullptr,
                               double rank_tolerance = 1e-10);

class SharingNlp {
 public:
  /// Frames [first, first + count) of the problem (validated by the caller).
  /// `activation_dynamics`: coupling rows inside the range, and bounds from
  /// `previous_activations` (size m, the solved frame first − 1) if given.
  /// `formulation` must be Full or Reduced (resolve Auto with reducedFormulationApplies);
  /// Reduced throws SharingProblemError if a frame's Φ_v is rank-deficient.
  /// `coupling_mask` (optional, over the `count` frames of the range): which
  /// activation-dynamics rows to include; null: all (that bounds do not imply). Used by the
  /// active-set strategy of the solver.
  SharingNlp(const SharingProblem& problem, int first, int count, bool activation_dynamics,
             const Eigen::VectorXd* previous_activations = nullptr,
             SharingFormulation formulation = SharingFormulation::kFull, const CouplingMask* coupling_mask = nullptr);

  /// Whether an activation-dynamics row with coefficient c (α or β') can ever be active:
  /// false when the bounds imply it to within 1e-12 (c ≥ 1 − 1e-12).
  static bool couplingRowNeeded(double coefficient) { return coefficient < 1.0 - 1e-12; }

  SharingFormulation formulation() const { return formulation_; }
  int variableCount() const { return static_cast<int>(x_l_.size()); }
  int constraintCount() const { return static_cast<int>(g_l_.size()); }
  int equalityCount() const { return equality_count_; }
  int inequalityCount() const { return constraintCount() - equality_count_; }
  /// Activation-dynamics rows in this NLP (the others are left out or implied by bounds).
  int couplingRowCount() const { return coupling_row_count_; }
  /// Constraint row of the activation-dynamics row at `position` (CouplingMask::position),
  /// or −1 if it is not in this NLP.
  int couplingRow(std::size_t position) const {
    return position < coupling_row_of_.size() ? coupling_row_of_[position] : -1;
  }
  /// Rows before the activation-dynamics rows (the frames' own rows).
  int frameRowCount() const { return frame_rows_; }
  int firstFrame() const { return first_; }
  int frameCount() const { return count_; }
  int variablesPerFrame() const { return nx_; }
  /// Offsets inside a frame block (λ only in the full formulation).
  int activationOffset() const { return 0; }
  int multiplierOffset() const { return m_; }
  int reserveOffset() const { return m_ + kv_; }
  int boundOffset() const { return m_ + kv_ + r_; }  ///< z (min–max)
  bool hasBoundVariable() const { return has_z_; }

  const std::vector<double>& variableLower() const { return x_l_; }
  const std::vector<double>& variableUpper() const { return x_u_; }
  const std::vector<double>& constraintLower() const { return g_l_; }
  const std::vector<double>& constraintUpper() const { return g_u_; }
  const std::vector<int>& jacobianRows() const { return jac_row_; }
  const std::vector<int>& jacobianCols() const { return jac_col_; }
  const std::vector<double>& jacobianValues() const { return jac_val_; }
  const std::vector<int>& hessianRows() const { return hess_row_; }
  const std::vector<int>& hessianCols() const { return hess_col_; }
  /// The Hessian of f does not depend on x (every objective term is at most quadratic).
  bool hessianConstant() const { return hessian_constant_; }
  /// The Hessian is diagonal and every variable has curvature or a bound, so that the primal
  /// block of Ipopt's KKT matrix is diagonal and positive (what SchurKktSolver needs). False
  /// with smoothness (off-diagonal Hessian) and in the full formulation (λ free and linear).
  bool diagonalPositivePrimalBlock() const;

  /// The objective as Ipopt sees it: objectiveScale() × Σ frameObjective.
  double objective(const double* x) const;
  /// The factor between the NLP objective and the problem's (1/σ_ref^p for the stress
  /// objective, whose terms are of order σ^p ≈ 10^11 Pa² otherwise; 1 for the others).
  double objectiveScale() const { return objective_scale_; }
  /// Objective terms of frame s only, in the problem's units (smoothness of (s−1, s)
  /// counted at s).
  double frameObjective(const double* x, int s) const;
  void gradient(const double* x, double* grad) const;
  void constraints(const double* x, double* g) const;
  /// Gradient and obj_factor · Hessian of objective() (scaled), Hessian in the order of
  /// hessianRows/Cols.
  void hessian(const double* x, double obj_factor, double* values) const;

  /// a, λ, u of frame s from x (λ recovered in the reduced formulation).
  void recover(const double* x, int s, Eigen::Ref<Eigen::VectorXd> a, Eigen::Ref<Eigen::VectorXd> lambda,
               Eigen::Ref<Eigen::VectorXd> u) const;
  /// The default starting point (a at 5 % of its range, λ = u = 0, z = max a), or the
  /// given matrices' columns (m × n, k × n, r × n of the whole problem) where non-empty.
  std::vector<double> startingPoint(const Eigen::MatrixXd* activations, const Eigen::MatrixXd* multipliers,
                                    const Eigen::MatrixXd* reserves) const;
  /// x of frame s set from a, λ, u (λ ignored in the reduced formulation), clamped to bounds.
  void setFrame(std::vector<double>& x, int s, const Eigen::Ref<const Eigen::VectorXd>& a,
                const Eigen::Ref<const Eigen::VectorXd>& lambda, const Eigen::Ref<const Eigen::VectorXd>& u) const;

 private:
  // The construction steps, in the constructor's order; `row` is the next constraint row.
  void allocate();
  void setVariableBounds(int s, const Eigen::VectorXd* previous_activations);
  void addFrameFull(int s, const SharingFrame& f, int& row);
  void addFrameReduced(int s, const SharingFrame& f, int& row);
  void addMinMaxRows(int s, int& row);
  void setObjectiveTerms(int s, const EnergyCostWeights& weights);
  void setSmoothness(int s, const Eigen::VectorXd* previous_activations);
  void addCouplingRows(const CouplingMask* mask, int& row);
  void setHessianPattern();
  void addJac(int row, int col, double val) {
    jac_row_.push_back(row);
    jac_col_.push_back(col);
    jac_val_.push_back(val);
  }

  const SharingProblem& p_;
  SharingFormulation formulation_;
  int first_, count_;
  int m_, k_, kv_, r_, nv_, nx_;
  bool has_z_;
  int equality_count_ = 0;
  int coupling_row_count_ = 0;
  int frame_rows_ = 0;
  std::vector<int> coupling_row_of_;
  std::vector<double> x_l_, x_u_, g_l_, g_u_;
  std::vector<int> jac_row_, jac_col_;
  std::vector<double> jac_val_;
  std::vector<int> hess_row_, hess_col_;
  bool hessian_constant_ = true;

  // Objective, per variable: q x² + l x (+ w |x|^p); a constant per frame.
  std::vector<double> quad_, lin_, pow_w_;
  std::vector<double> frame_const_;
  double exponent_ = 2.0;
  bool has_power_ = false;
  double objective_scale_ = 1.0;
  // Smoothness weights w_s/Δt of the interval (s−1, s), s ≥ 1 (0 for s = 0).
  std::vector<double> smooth_;
  std::vector<int> hess_diag_index_, hess_off_index_;
  // Reduced formulation: λ = Λ0 + Λ1 [a; u] per frame.
  std::vector<Eigen::VectorXd> lambda0_;
  std::vector<Eigen::MatrixXd> lambda1_;
};

}  // namespace girdle
