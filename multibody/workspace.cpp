#include "multibody/workspace.hpp"

namespace girdle {

Workspace::Workspace(const Model& model) : frames(model.bodyCount()), twists(model.bodyCount()) {
  const int nc = static_cast<int>(model.constraints().size());
  block_a.resize(nc);
  block_b.resize(nc);
  value_index_a.resize(nc);
  value_index_b.resize(nc);

  // Declare the pattern once: each entry's triplet value is its own id, so that after
  // compression valuePtr()[k] tells which block entry lands at k.
  std::vector<Eigen::Triplet<double>> triplets;
  std::vector<std::pair<int, int>> owners;  // id -> (constraint, side*1000 + local index)
  for (int k = 0; k < nc; ++k) {
    const Constraint& c = model.constraint(k);
    const int m = c.rows();
    block_a[k] = RowBlock::Zero(m, 6);
    block_b[k] = RowBlock::Zero(m, 6);
    for (int side = 0; side < 2; ++side) {
      const int body = side == 0 ? c.bodyA() : c.bodyB();
      if (body == kGround) continue;
      for (int r = 0; r < m; ++r)
        for (int j = 0; j < 6; ++j) {
          triplets.emplace_back(model.rowOffset(k) + r, 6 * body + j, static_cast<double>(owners.size()));
          owners.emplace_back(k, side * 1000 + r * 6 + j);
        }
    }
  }
  jacobian.resize(model.velocityConstraintCount(), model.velocityCoordinateCount());
  jacobian.setFromTriplets(triplets.begin(), triplets.end());
  jacobian.makeCompressed();
  for (int k = 0; k < nc; ++k) {
    const int m = model.constraint(k).rows();
    if (model.constraint(k).bodyA() != kGround) value_index_a[k].assign(6 * m, -1);
    if (model.constraint(k).bodyB() != kGround) value_index_b[k].assign(6 * m, -1);
  }
  for (int pos = 0; pos < jacobian.nonZeros(); ++pos) {
    const auto [k, code] = owners[static_cast<int>(jacobian.valuePtr()[pos])];
    (code >= 1000 ? value_index_b[k][code - 1000] : value_index_a[k][code]) = pos;
  }
}

}  // namespace girdle
