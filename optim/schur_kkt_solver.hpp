// A direct solver for the symmetric indefinite KKT matrices Ipopt factorises, made for the
// sharing NLP: it eliminates the primal block, which is diagonal there, and factorises the
// dual Schur complement S = A H⁻¹ Aᵀ + D, which is positive definite and banded, with
// LAPACK's band Cholesky (dpbtrf) after a reverse Cuthill–McKee ordering.
//
//     K = [ H   Aᵀ ]     H diagonal > 0 (primal: x and slacks; curvature + barrier + δ_w)
//         [ A  −D  ]     D diagonal ≥ 0 (duals: −δ_c)
//
// By Sylvester's law of inertia K has exactly |P| positive and |D| negative eigenvalues when
// S is positive definite, so the inertia Ipopt needs comes from the Cholesky's success.
// Why it pays: in the sharing NLP the frames are linked only through activation rows, so S
// is block tridiagonal by frame (≈ 57 rows per frame at 100 Hz: a half-bandwidth ≈ 110), and
// a band Cholesky runs at BLAS-3 speed where a general multifrontal LDLᵀ spends most of its
// time in small fronts and pivoting (docs/sharing-problem.md §8).
//
// The split is read from the values: an index is primal if its diagonal entry is > 0.
// The matrix must then have no entry between two primal indices nor between two duals;
// otherwise (a coupled Hessian, a free variable without curvature) the solver says
// `NotApplicable` and the caller uses a general solver.
#pragma once

#include <span>
#include <string>
#include <vector>

namespace girdle {

class SchurKktSolver {
 public:
  enum class Status {
    kOk,             ///< factorised; inertia (|P| positive, |D| negative)
    kSingular,       ///< S is not numerically positive definite (e.g. dependent constraint rows)
    kNotApplicable,  ///< the matrix does not have the structure above (see the header)
  };

  /// The pattern of a symmetric n × n matrix as triplets (0-based; either triangle; duplicate
  /// entries are summed). `max_band_doubles` caps the band storage (n_D × (bandwidth + 1)).
  SchurKktSolver(int n, std::span<const int> rows, std::span<const int> cols, double max_band_doubles = 6e7);

  /// Factorises the matrix whose triplet values (same order as the pattern) are `values`.
  Status factorize(std::span<const double> values);
  /// Solves K x = b in place with the last successful factorisation.
  void solve(std::span<double> b) const;

  int dimension() const { return n_; }
  int primalCount() const { return static_cast<int>(primal_.size()); }
  int dualCount() const { return static_cast<int>(dual_.size()); }
  int negativeEigenvalues() const { return dualCount(); }  ///< valid after Status::kOk
  int bandwidth() const { return kd_; }                    ///< half-bandwidth of the ordered S
  /// Why the last factorisation was NotApplicable ("" otherwise).
  const std::string& reason() const { return reason_; }

 private:
  bool analyse(const std::vector<char>& is_primal);

  int n_;
  double max_band_doubles_;
  std::vector<int> rows_, cols_;  // the triplet pattern

  // Analysis for one primal/dual split.
  std::vector<char> is_primal_;
  std::vector<int> primal_, dual_;  // global indices
  std::vector<int> local_;          // global index → position in primal_ or dual_
  std::vector<int> band_pos_;       // dual local → position in the RCM order
  // Per primal column: its entries (band position of the dual row, triplet index), CSC-like.
  std::vector<int> col_start_, col_dual_, col_triplet_;
  std::vector<int> diag_triplets_;  // triplets on the diagonal
  int kd_ = 0;
  bool analysed_ = false;
  std::string reason_;

  // Factorisation.
  std::vector<double> diag_;          // diagonal of K
  std::vector<char> split_;           // diag_ > 0
  std::vector<double> h_;             // primal diagonal
  std::vector<double> a_;             // A entries, CSC by primal column (same layout as col_dual_)
  mutable std::vector<double> band_;  // Cholesky factor of S in LAPACK lower band storage
  std::vector<double> pivot_scale_;   // S_jj before the factorisation
  mutable std::vector<double> work_;
  bool factorised_ = false;
};

}  // namespace girdle
