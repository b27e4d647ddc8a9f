#include "multibody/ligament_constraint.hpp"

#include "multibody/constraint_terms.hpp"

namespace girdle {

namespace {
Vec3 span(const BodyFrame& a, const Vec3& s_A, const BodyFrame& b, const Vec3& s_B) {
  return b.pointToGlobal(s_B) - a.pointToGlobal(s_A);
}
Vec3 pointVelocity(const BodyFrame& f, const BodyTwist& v, const Vec3& s) {
  return v.v_GB_G + f.R_GB * v.w_GB_B.cross(s);
}
}  // namespace

void LigamentConstraint::residual(const BodyFrame& a, const BodyFrame& b, double* out) const {
  const Vec3 d = span(a, s_A_, b, s_B_);
  out[0] = (d.squaredNorm() - length_ * length_) / (2.0 * length_);
}

void LigamentConstraint::jacobian(const BodyFrame& a, const BodyFrame& b, RowBlock& ja, RowBlock& jb) const {
  // Φ̇ = dᵀḋ / L, and ḋ = −(the velocity Jacobian of "A's point minus B's point") v.
  RowBlock ca(3, 6), cb(3, 6);
  terms::pointsCoincideJacobian(a, s_A_, b, s_B_, ca, cb, 0);
  const Eigen::RowVector3d w = -span(a, s_A_, b, s_B_).transpose() / length_;
  ja.row(0) = w * ca;
  jb.row(0) = w * cb;
}

void LigamentConstraint::gamma(const BodyFrame& a, const BodyFrame& b, const BodyTwist& va, const BodyTwist& vb,
                               double* out) const {
  // Φ̈ = (ḋᵀḋ + dᵀd̈) / L; the part of d̈ not linear in v̇ is the negated γ of the
  // coincidence term (whose difference is A's point minus B's).
  const Vec3 d = span(a, s_A_, b, s_B_);
  const Vec3 d_rate = pointVelocity(b, vb, s_B_) - pointVelocity(a, va, s_A_);
  Vec3 g_coincide;
  terms::pointsCoincideGamma(a, s_A_, b, s_B_, va, vb, g_coincide.data());
  out[0] = -(d_rate.squaredNorm() + d.dot(g_coincide)) / length_;
}

}  // namespace girdle
