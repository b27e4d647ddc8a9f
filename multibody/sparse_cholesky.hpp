// Sparse Cholesky factorisation of a symmetric positive definite matrix with CHOLMOD.
//
// Only CHOLMOD's Core and Cholesky modules (LGPL-2.1+) are used, in simplicial mode with
// AMD ordering (BSD); the GPL Supernodal module is never called (docs/licences.md).
// The symbolic analysis is kept and reused while the sparsity pattern stays the same.
#pragma once

#include <Eigen/SparseCore>
#include <memory>

namespace girdle {

class SparseCholesky {
 public:
  SparseCholesky();
  ~SparseCholesky();
  SparseCholesky(const SparseCholesky&) = delete;
  SparseCholesky& operator=(const SparseCholesky&) = delete;

  /// Factorises the symmetric matrix K (both triangles or the upper one may be stored).
  /// Returns false when K is not numerically positive definite.
  bool factorize(const Eigen::SparseMatrix<double>& K);
  /// Solves K x = b with the last successful factorisation.
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace girdle
