#include "multibody/weld_joint.hpp"

#include "multibody/constraint_terms.hpp"

namespace girdle {

void WeldJoint::residual(const BodyFrame& a, const BodyFrame& b, double* out) const {
  terms::pointsCoincideResidual(a, s_A_, b, s_B_, out);
  terms::orientationResidual(a, c_AB_, b, out + 3);
}

void WeldJoint::jacobian(const BodyFrame& a, const BodyFrame& b, RowBlock& ja, RowBlock& jb) const {
  terms::pointsCoincideJacobian(a, s_A_, b, s_B_, ja, jb, 0);
  terms::orientationJacobian(a, c_AB_, b, ja, jb, 3);
}

void WeldJoint::gamma(const BodyFrame& a, const BodyFrame& b, const BodyTwist& va, const BodyTwist& vb,
                      double* out) const {
  terms::pointsCoincideGamma(a, s_A_, b, s_B_, va, vb, out);
  terms::orientationGamma(a, c_AB_, b, va, vb, out + 3);
}

}  // namespace girdle
