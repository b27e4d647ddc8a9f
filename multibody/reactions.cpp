#include "multibody/reactions.hpp"

#include <stdexcept>

namespace girdle {

ReactionWrench ReactionWrench::expressedIn(const BodyFrame& F) const {
  return {F.R_GB.transpose() * force_G, F.R_GB.transpose() * moment_G, F.R_GB.transpose() * (point_G - F.r_GB_G)};
}

ReactionWrench ReactionWrench::about(const Vec3& p_G) const {
  return {force_G, moment_G + (point_G - p_G).cross(force_G), p_G};
}

ReactionWrench reactionOnBody(const Model& model, const Workspace& ws, int k, int body,
                              const Eigen::VectorXd& multipliers) {
  const Constraint& c = model.constraint(k);
  const Eigen::VectorXd lambda = multipliers.segment(model.rowOffset(k), c.rows());
  const BodyFrame ground{};
  const BodyFrame& fa = c.bodyA() == kGround ? ground : ws.frames[c.bodyA()];
  const BodyFrame& fb = c.bodyB() == kGround ? ground : ws.frames[c.bodyB()];
  const Vec3 p_G = c.reactionPoint_G(fa, fb);

  const auto wrenchFromBlock = [&](const RowBlock& block, const BodyFrame& frame) {
    const Eigen::Matrix<double, 6, 1> q = -block.transpose() * lambda;
    const Vec3 f = q.head<3>();
    const Vec3 moment_origin_G = frame.R_GB * q.tail<3>();
    return ReactionWrench{f, moment_origin_G, frame.r_GB_G}.about(p_G);
  };
  // The ground side's block is written too (with ground's identity frame), so both sides
  // are handled alike.
  if (body == c.bodyA()) return wrenchFromBlock(ws.block_a[k], fa);
  if (body == c.bodyB()) return wrenchFromBlock(ws.block_b[k], fb);
  throw std::invalid_argument("constraint '" + c.name() + "' does not act on body index " + std::to_string(body));
}

}  // namespace girdle
