#include "multibody/universal_joint.hpp"

#include "multibody/constraint_terms.hpp"

namespace girdle {

UniversalJoint::UniversalJoint(std::string name, int body_a, Vec3 s_A, Vec3 u_A, int body_b, Vec3 s_B, Vec3 u_B,
                               double cos_angle)
    : Constraint(std::move(name), body_a, body_b),
      s_A_(s_A),
      u_A_(u_A.normalized()),
      s_B_(s_B),
      u_B_(u_B.normalized()),
      cos_angle_(cos_angle) {}

void UniversalJoint::residual(const BodyFrame& a, const BodyFrame& b, double* out) const {
  terms::pointsCoincideResidual(a, s_A_, b, s_B_, out);
  out[3] = terms::perpendicularResidual(a, u_A_, b, u_B_) - cos_angle_;
}

void UniversalJoint::jacobian(const BodyFrame& a, const BodyFrame& b, RowBlock& ja, RowBlock& jb) const {
  terms::pointsCoincideJacobian(a, s_A_, b, s_B_, ja, jb, 0);
  terms::perpendicularJacobian(a, u_A_, b, u_B_, ja, jb, 3);  // a constant shift leaves the derivative
}

void UniversalJoint::gamma(const BodyFrame& a, const BodyFrame& b, const BodyTwist& va, const BodyTwist& vb,
                           double* out) const {
  terms::pointsCoincideGamma(a, s_A_, b, s_B_, va, vb, out);
  out[3] = terms::perpendicularGamma(a, u_A_, b, u_B_, va, vb);
}

}  // namespace girdle
