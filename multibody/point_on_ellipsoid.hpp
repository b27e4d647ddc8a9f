// A point of body B stays on an ellipsoid fixed to body A (1 row): the scapulothoracic
// contact of the scapula's TS and AI points (as projected) on the rib-cage ellipsoid.
//
// Theory. With u = R_Aᵀ (P − r_A) the point in A's frame, d = u − c its offset from the
// ellipsoid centre c, and M = R_E diag(1/a², 1/b², 1/c²) R_Eᵀ (R_E the ellipsoid's axes in A),
//     Φ = ½ ρ (dᵀ M d − 1),   ρ = (a b c)^(1/3).
// ρ makes Φ a length: to first order Φ = ρ |M d| · (distance outside the surface), and the
// factor ρ|Md| lies between ρ/a_max and ρ/a_min. The Jacobian row is ρ (Md)ᵀ ∂d/∂v, so
// the reaction on B is −λ ρ M d (global: −λ ρ R_A M d): along the outward normal for λ < 0,
// i.e. λ < 0 means the rib cage pushes the scapula outwards (compression).
#pragma once

#include "multibody/constraint.hpp"

namespace girdle {

struct Ellipsoid {
  Vec3 centre_A = Vec3::Zero();    // in the frame of the body that carries it (m)
  Mat3 axes_A = Mat3::Identity();  // columns: the ellipsoid's principal axes in that frame
  Vec3 semi_axes = Vec3::Ones();   // a, b, c along those axes (m)

  Mat3 shapeMatrix() const;    // M
  double lengthScale() const;  // ρ
  /// dᵀ M d − 1 for a point given in the carrying body's frame (0 on the surface).
  double implicitValue(const Vec3& u_A) const;
};

class PointOnEllipsoid final : public Constraint {
 public:
  PointOnEllipsoid(std::string name, int ellipsoid_body, Ellipsoid ellipsoid, int point_body, Vec3 s_B);

  std::string_view kind() const override { return "point_on_ellipsoid"; }
  int rows() const override { return 1; }
  void residual(const BodyFrame& a, const BodyFrame& b, double* out) const override;
  void jacobian(const BodyFrame& a, const BodyFrame& b, RowBlock& ja, RowBlock& jb) const override;
  void gamma(const BodyFrame& a, const BodyFrame& b, const BodyTwist& va, const BodyTwist& vb,
             double* out) const override;
  Vec3 reactionPoint_G(const BodyFrame&, const BodyFrame& b) const override { return b.pointToGlobal(s_B_); }

  const Ellipsoid& ellipsoid() const { return ellipsoid_; }
  const Vec3& point() const { return s_B_; }
  /// Outward unit normal of the ellipsoid at the contact point, global frame.
  Vec3 outwardNormal_G(const BodyFrame& a, const BodyFrame& b) const;

 private:
  Ellipsoid ellipsoid_;
  Mat3 M_;
  double rho_;
  Vec3 s_B_;
};

}  // namespace girdle
