#include "multibody/spherical_joint.hpp"

#include "multibody/constraint_terms.hpp"

namespace girdle {

void SphericalJoint::residual(const BodyFrame& a, const BodyFrame& b, double* out) const {
  terms::pointsCoincideResidual(a, s_A_, b, s_B_, out);
}

void SphericalJoint::jacobian(const BodyFrame& a, const BodyFrame& b, RowBlock& ja, RowBlock& jb) const {
  terms::pointsCoincideJacobian(a, s_A_, b, s_B_, ja, jb, 0);
}

void SphericalJoint::gamma(const BodyFrame& a, const BodyFrame& b, const BodyTwist& va, const BodyTwist& vb,
                           double* out) const {
  terms::pointsCoincideGamma(a, s_A_, b, s_B_, va, vb, out);
}

}  // namespace girdle
