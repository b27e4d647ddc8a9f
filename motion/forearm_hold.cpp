#include "motion/forearm_hold.hpp"

#include <cmath>

#include "multibody/workspace.hpp"

namespace girdle::motion {

HingeAngleHold::HingeAngleHold(std::shared_ptr<const ShoulderKinematics> kinematics, AngleIndex angle, double value,
                               double weight)
    : sk_(std::move(kinematics)), angle_(angle), value_(value), weight_(weight) {
  const ShoulderBodies& b = sk_->bodies();
  if (angle == kElbowFlexion) {
    parent_ = b.humerus;
    child_ = b.ulna;
    axis_P_ = sk_->elbowAxis_H();
  } else if (angle == kForearmRotation) {
    parent_ = b.ulna;
    child_ = b.radius;
    axis_P_ = sk_->forearmAxis_U();
  } else {
    throw MotionError("a hinge-angle hold is for the elbow flexion or the forearm rotation");
  }
}

double HingeAngleHold::residual(const Workspace& ws, const Eigen::VectorXd& q, Eigen::VectorXd& gradient) const {
  const Mat3& R_P = ws.frames[static_cast<std::size_t>(parent_)].R_GB;
  const Mat3& R_C = ws.frames[static_cast<std::size_t>(child_)].R_GB;
  const Vec3 n = R_P * axis_P_;
  gradient.setZero();
  gradient.segment<3>(6 * child_ + 3) = R_C.transpose() * n;
  gradient.segment<3>(6 * parent_ + 3) = -(R_P.transpose() * n);
  return std::remainder(sk_->angles(q)[angle_] - value_, 2.0 * M_PI);
}

std::vector<std::shared_ptr<const HingeAngleHold>> forearmHold(const Model& model, double elbow_flexion,
                                                               double forearm_rotation) {
  std::shared_ptr<const ShoulderKinematics> sk;
  try {
    sk = std::make_shared<const ShoulderKinematics>(model);
  } catch (const MotionError&) {
    return {};
  }
  const AngleVector& ref = sk->referenceAngles();
  return {std::make_shared<const HingeAngleHold>(sk, kElbowFlexion,
                                                 std::isnan(elbow_flexion) ? ref[kElbowFlexion] : elbow_flexion),
          std::make_shared<const HingeAngleHold>(
              sk, kForearmRotation, std::isnan(forearm_rotation) ? ref[kForearmRotation] : forearm_rotation)};
}

}  // namespace girdle::motion
