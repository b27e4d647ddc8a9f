#include "multibody/joint_coordinate_set.hpp"

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <stdexcept>
#include <utility>

#include "multibody/euler_parameters.hpp"
#include "multibody/joint_coordinate_inverse.hpp"

namespace girdle {

JointCoordinateSet::JointCoordinateSet(const Model& model, JointCoordinates joints)
    : model_(&model), joints_(std::move(joints)) {
  for (const JointCoordinate& c : joints_.coordinates) names_.push_back(c.name);
}

Eigen::MatrixXd JointCoordinateSet::tangentsAt(const Eigen::VectorXd& x) const {
  const int nc = count();
  Eigen::MatrixXd T(model_->velocityCoordinateCount(), nc);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(nc);
  for (int c = 0; c < nc; ++c) T.col(c) = composeState(*model_, joints_, x, Eigen::VectorXd::Unit(nc, c), zero).v;
  return T;
}

Eigen::VectorXd JointCoordinateSet::valuesFrom(const Eigen::VectorXd& q, const Eigen::VectorXd& start) const {
  const int n = model_->bodyCount(), nc = count();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(nc);
  Eigen::VectorXd x = start;
  // The residual in velocity coordinates: position difference (global) and rotation vector
  // of R_target R_xᵀ expressed in the body frame, the units of the tangents' columns.
  auto residual = [&](const Eigen::VectorXd& qx) {
    Eigen::VectorXd e(6 * n);
    for (int i = 0; i < n; ++i) {
      const Mat3 R = rotationMatrix(q.segment<4>(7 * i + 3).normalized());
      const Mat3 Rx = rotationMatrix(qx.segment<4>(7 * i + 3).normalized());
      const Eigen::AngleAxisd d(R * Rx.transpose());
      e.segment<3>(6 * i) = q.segment<3>(7 * i) - qx.segment<3>(7 * i);
      e.segment<3>(6 * i + 3) = Rx.transpose() * (d.angle() * d.axis());
    }
    return e;
  };
  for (int it = 0; it < 50; ++it) {
    const Eigen::VectorXd e = residual(composeState(*model_, joints_, x, zero, zero).q);
    const Eigen::VectorXd step = tangentsAt(x).colPivHouseholderQr().solve(e);
    x += step;
    if (step.lpNorm<Eigen::Infinity>() < 1e-13) break;
  }
  const double left = residual(composeState(*model_, joints_, x, zero, zero).q).lpNorm<Eigen::Infinity>();
  if (!(left < 1e-9))
    throw std::runtime_error("model " + model_->name() + ": the pose is not one its joint tree reaches (residual " +
                             std::to_string(left) + ")");
  return x;
}

Eigen::VectorXd JointCoordinateSet::values(const Eigen::VectorXd& q) const {
  // The start: each joint's coordinates from its two bodies (joint_coordinate_inverse.hpp,
  // whose branch choice follows the ranges), so that the tree's Gauss–Newton starts at the
  // solution and does not wander to another branch or stall (a GlenoHumeral elevation of 100°
  // from the defaults does).
  std::vector<BodyFrame> frames(static_cast<std::size_t>(model_->bodyCount()));
  for (int i = 0; i < model_->bodyCount(); ++i)
    frames[static_cast<std::size_t>(i)] =
        BodyFrame::fromPose(q.segment<3>(7 * i), q.segment<4>(7 * i + 3).normalized());
  Eigen::VectorXd start = joints_.defaultValues();
  for (std::size_t j = 0; j < joints_.joints.size(); ++j) {
    const JointCoordinateInverse inverse = jointCoordinateInverse(joints_, static_cast<int>(j));
    const JointCoordinateFit fit = fitJointCoordinates(inverse, frames);
    for (const int c : inverse.coordinates) start[c] = fit.x[c];
  }
  return valuesFrom(q, start);
}

Eigen::MatrixXd JointCoordinateSet::tangents(const Eigen::VectorXd& q) const { return tangentsAt(values(q)); }

Eigen::VectorXd JointCoordinateSet::displaced(const Eigen::VectorXd& q, int coordinate, double delta) const {
  Eigen::VectorXd x = values(q);
  x[coordinate] += delta;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(count());
  return composeState(*model_, joints_, x, zero, zero).q;
}

}  // namespace girdle
