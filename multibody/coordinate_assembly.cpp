#include "multibody/coordinate_assembly.hpp"

#include <Eigen/QR>

namespace girdle {

namespace {

std::vector<BodyFrame> framesAt(const Model& model, const JointCoordinates& joints, const Eigen::VectorXd& x) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(x.size());
  const Eigen::VectorXd q = composeState(model, joints, x, zero, zero).q;
  std::vector<BodyFrame> frames;
  for (int i = 0; i < model.bodyCount(); ++i)
    frames.push_back(BodyFrame::fromPose(q.segment<3>(7 * i), q.segment<4>(7 * i + 3)));
  return frames;
}

const BodyFrame& frameOf(const std::vector<BodyFrame>& frames, int body) {
  static const BodyFrame ground{};
  return body == kGround ? ground : frames[static_cast<std::size_t>(body)];
}

Eigen::VectorXd residualsAt(const std::vector<BodyFrame>& frames,
                            const std::vector<std::shared_ptr<const Constraint>>& constraints) {
  int m = 0;
  for (const auto& c : constraints) m += c->rows();
  Eigen::VectorXd phi(m);
  int row = 0;
  for (const auto& c : constraints) {
    c->residual(frameOf(frames, c->bodyA()), frameOf(frames, c->bodyB()), phi.data() + row);
    row += c->rows();
  }
  return phi;
}

}  // namespace

double constraintResidualAt(const Model& model, const JointCoordinates& joints,
                            const std::vector<std::shared_ptr<const Constraint>>& constraints,
                            const Eigen::VectorXd& x) {
  const Eigen::VectorXd phi = residualsAt(framesAt(model, joints, x), constraints);
  return phi.size() == 0 ? 0.0 : phi.cwiseAbs().maxCoeff();
}

CoordinateAssembly assembleCoordinates(const Model& model, const JointCoordinates& joints,
                                       const std::vector<std::shared_ptr<const Constraint>>& constraints,
                                       const Eigen::VectorXd& start, double tolerance) {
  const int nc = static_cast<int>(start.size());
  std::vector<int> movable;
  for (int c = 0; c < nc; ++c)
    if (!joints.coordinates[static_cast<std::size_t>(c)].locked) movable.push_back(c);
  CoordinateAssembly out{start, 0.0, 0};
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(nc);
  for (; out.iterations < 100; ++out.iterations) {
    const std::vector<BodyFrame> frames = framesAt(model, joints, out.values);
    const Eigen::VectorXd phi = residualsAt(frames, constraints);
    out.residual = phi.size() == 0 ? 0.0 : phi.cwiseAbs().maxCoeff();
    if (out.residual <= tolerance || movable.empty()) break;
    // J = Φ_v T over the movable coordinates.
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(phi.size(), static_cast<Eigen::Index>(movable.size()));
    for (std::size_t k = 0; k < movable.size(); ++k) {
      const Eigen::VectorXd t = composeState(model, joints, out.values, Eigen::VectorXd::Unit(nc, movable[k]), zero).v;
      int row = 0;
      for (const auto& c : constraints) {
        RowBlock ja = RowBlock::Zero(c->rows(), 6), jb = RowBlock::Zero(c->rows(), 6);
        c->jacobian(frameOf(frames, c->bodyA()), frameOf(frames, c->bodyB()), ja, jb);
        Eigen::VectorXd col = Eigen::VectorXd::Zero(c->rows());
        if (c->bodyA() != kGround) col += ja * t.segment<6>(6 * c->bodyA());
        if (c->bodyB() != kGround) col += jb * t.segment<6>(6 * c->bodyB());
        J.block(row, static_cast<Eigen::Index>(k), c->rows(), 1) = col;
        row += c->rows();
      }
    }
    const Eigen::VectorXd step = J.completeOrthogonalDecomposition().solve(phi);
    for (std::size_t k = 0; k < movable.size(); ++k) out.values[movable[k]] -= step[static_cast<Eigen::Index>(k)];
    if (step.lpNorm<Eigen::Infinity>() < 1e-14) break;
  }
  out.residual = constraintResidualAt(model, joints, constraints, out.values);
  return out;
}

}  // namespace girdle
