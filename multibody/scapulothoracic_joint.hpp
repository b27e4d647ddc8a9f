// OpenSim's ScapulothoracicJoint as a girdle constraint (2 rows): the scapula's joint frame
// C glides with its origin on an ellipsoid fixed to the thorax, and its winging axis w (fixed
// in C) stays tangent to the ellipsoid's level set through that origin.
//
// Theory. OpenSim composes X_FC from an ellipsoid mobilizer (R_FM = Rx(q1) Ry(q2) Rz(q3),
// origin D n with n = R_FM ẑ and D = diag(a, b, c)), a quarter turn about z and a pin about w
// through M's origin (docs/osim-import.md). So C's origin is p = D n: on the ellipsoid, and
// n = D⁻¹ p is M's z axis, which the pin axis w is perpendicular to. Conversely a pose of C
// with D⁻¹ p of unit length and perpendicular to w has exactly one M (z = D⁻¹ p, the axis
// along w) and one winging angle, so the two rows
//     Φ₀ = ½ ρ (dᵀ M d − 1)       (the PointOnEllipsoid row, d = p in the ellipsoid frame)
//     Φ₁ = (N d) · z,  N = E diag(1/a, 1/b, 1/c) Eᵀ,  z = R_Aᵀ R_B w_B
// hold the four coordinates' manifold (6 − 4 = 2). Φ₁ is dimensionless (a cosine).
// Jacobian of Φ₁ with g = N z and h = N d (thorax frame):
//     ḋ = R_Aᵀ(ṙ_B − R_B s̃_B ω'_B − ṙ_A) + ũ ω'_A,   ż = −R_Aᵀ R_B w̃_B ω'_B + z̃ ω'_A,
//     Φ̇₁ = gᵀ ḋ + hᵀ ż,   γ₁ = −(gᵀ d̈₀ + 2 ḋᵀ N ż + hᵀ z̈₀)  (d̈₀, z̈₀: v̇ = 0).
// Only a winging axis through M's origin is represented (OpenSim's default and the
// thoracoscapular models'); the reader refuses others.
#pragma once

#include "multibody/constraint.hpp"
#include "multibody/point_on_ellipsoid.hpp"

namespace girdle {

class ScapulothoracicJoint final : public Constraint {
 public:
  /// `ellipsoid` is fixed to body_a (the thorax); s_B is C's origin and w_B the winging
  /// axis (normalised here), both in body_b's frame.
  ScapulothoracicJoint(std::string name, int body_a, Ellipsoid ellipsoid, int body_b, Vec3 s_B, Vec3 w_B);

  std::string_view kind() const override { return "scapulothoracic"; }
  int rows() const override { return 2; }
  void residual(const BodyFrame& a, const BodyFrame& b, double* out) const override;
  void jacobian(const BodyFrame& a, const BodyFrame& b, RowBlock& ja, RowBlock& jb) const override;
  void gamma(const BodyFrame& a, const BodyFrame& b, const BodyTwist& va, const BodyTwist& vb,
             double* out) const override;
  Vec3 reactionPoint_G(const BodyFrame&, const BodyFrame& b) const override { return b.pointToGlobal(s_B_); }

  const Ellipsoid& ellipsoid() const { return surface_.ellipsoid(); }

 private:
  PointOnEllipsoid surface_;  // row 0
  Mat3 N_;
  Vec3 s_B_, w_B_;
};

}  // namespace girdle
