#include "multibody/revolute_joint.hpp"

#include "multibody/constraint_terms.hpp"

namespace girdle {

RevoluteJoint::RevoluteJoint(std::string name, int body_a, Vec3 s_A, Vec3 h_A, int body_b, Vec3 s_B, Vec3 h_B)
    : Constraint(std::move(name), body_a, body_b),
      s_A_(s_A),
      h_A_(h_A.normalized()),
      s_B_(s_B),
      h_B_(h_B.normalized()) {
  // Any unit vector not parallel to h_B seeds the perpendicular pair.
  const Vec3 seed = std::abs(h_B_.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  f_B_ = h_B_.cross(seed).normalized();
  g_B_ = h_B_.cross(f_B_);
}

void RevoluteJoint::residual(const BodyFrame& a, const BodyFrame& b, double* out) const {
  terms::pointsCoincideResidual(a, s_A_, b, s_B_, out);
  out[3] = terms::perpendicularResidual(a, h_A_, b, f_B_);
  out[4] = terms::perpendicularResidual(a, h_A_, b, g_B_);
}

void RevoluteJoint::jacobian(const BodyFrame& a, const BodyFrame& b, RowBlock& ja, RowBlock& jb) const {
  terms::pointsCoincideJacobian(a, s_A_, b, s_B_, ja, jb, 0);
  terms::perpendicularJacobian(a, h_A_, b, f_B_, ja, jb, 3);
  terms::perpendicularJacobian(a, h_A_, b, g_B_, ja, jb, 4);
}

void RevoluteJoint::gamma(const BodyFrame& a, const BodyFrame& b, const BodyTwist& va, const BodyTwist& vb,
                          double* out) const {
  terms::pointsCoincideGamma(a, s_A_, b, s_B_, va, vb, out);
  out[3] = terms::perpendicularGamma(a, h_A_, b, f_B_, va, vb);
  out[4] = terms::perpendicularGamma(a, h_A_, b, g_B_, va, vb);
}

}  // namespace girdle
