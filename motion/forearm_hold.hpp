// The elbow and the forearm where no landmark sees them.
//
// A landmark file without a forearm landmark (US, RS, or a landmark a subject fit registered on
// the Ulna or the Radius) gives the marker fit nothing that depends on the elbow flexion or the
// forearm rotation: only its small damping (marker_fit.hpp) acts on them, and the constraint
// corrections of each Gauss–Newton step move them freely, so they drift along a trial (the
// thoracoscapular trials, landmarks of the thorax, clavicle, scapula and humerus only: elbow
// flexion from −36° to 122° over ABD01). Their rates then enter the motion's velocities and
// accelerations as if measured.
//
// The hold: two PoseTargets of the marker fit drawing elbow_flexion and forearm_rotation
// (motion/shoulder_kinematics.hpp: signed hinge angles) to fixed values, by default the
// model's reference pose's. r = θ − θ_hold (wrapped to ±π); with n the hinge axis in ground and
// the rotation increments of the parent P and the child C in their own axes (as the velocity
// coordinates hold them), δθ = n · (R_C δθ'_C − R_P δθ'_P), so dr/dv is R_Cᵀ n on the child's
// rotation columns and −R_Pᵀ n on the parent's (exact on the hinge). Weight 1e-2 m²/rad² (10°
// costs as much as a 17 mm marker error): nothing else in the fit sees these angles, so they are
// held to round-off, and a model whose markers do see them is not given the hold
// (motion/measured_motion.cpp applies it only without a fitted landmark on the Ulna or Radius).
#pragma once

#include <memory>
#include <vector>

#include "motion/marker_fit.hpp"
#include "motion/shoulder_kinematics.hpp"

namespace girdle::motion {

/// One hinge angle of the Quental arm held at a value.
class HingeAngleHold final : public PoseTarget {
 public:
  static constexpr double kDefaultWeight = 1e-2;  // m² per rad²
  /// `angle`: kElbowFlexion or kForearmRotation; `value` in rad.
  HingeAngleHold(std::shared_ptr<const ShoulderKinematics> kinematics, AngleIndex angle, double value,
                 double weight = kDefaultWeight);

  double residual(const Workspace& ws, const Eigen::VectorXd& q, Eigen::VectorXd& gradient) const override;
  double weight() const override { return weight_; }
  double value() const { return value_; }

 private:
  std::shared_ptr<const ShoulderKinematics> sk_;
  AngleIndex angle_;
  int parent_ = -1, child_ = -1;
  Vec3 axis_P_ = Vec3::Zero();  // the hinge axis in the parent body
  double value_, weight_;
};

/// The elbow-flexion and forearm-rotation holds of a model with the Quental arm (rad; NaN: the
/// reference pose's angle); empty for a model without the Quental shoulder's bodies and landmarks.
std::vector<std::shared_ptr<const HingeAngleHold>> forearmHold(const Model& model, double elbow_flexion,
                                                               double forearm_rotation);

}  // namespace girdle::motion
