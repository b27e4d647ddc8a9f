// Mutable buffers for the kinematic and dynamic algorithms of one model, sized once.
// One workspace per thread; the Model itself is never modified.
#pragma once

#include <Eigen/SparseCore>
#include <memory>
#include <vector>

#include "multibody/model.hpp"
#include "multibody/sparse_cholesky.hpp"

namespace girdle {

class Workspace {
 public:
  explicit Workspace(const Model& model);

  std::vector<BodyFrame> frames;  // from the last setPositions
  std::vector<BodyTwist> twists;  // from the last setVelocities
  /// Φ_v (velocity-space constraint Jacobian): pattern fixed at construction, values
  /// written by constraintJacobian.
  Eigen::SparseMatrix<double> jacobian;

  /// Factorisation reused by the kinematic analyses (its symbolic analysis is kept while
  /// the pattern of Φ_v W⁻¹ Φ_vᵀ stays the same).
  std::unique_ptr<SparseCholesky> cholesky = std::make_unique<SparseCholesky>();

  // Internal: per-constraint dense blocks and where their entries go in jacobian.valuePtr().
  std::vector<RowBlock> block_a, block_b;
  std::vector<std::vector<int>> value_index_a, value_index_b;
};

}  // namespace girdle
