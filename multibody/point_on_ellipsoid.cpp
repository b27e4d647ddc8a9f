#include "multibody/point_on_ellipsoid.hpp"

#include <cmath>

namespace girdle {

Mat3 Ellipsoid::shapeMatrix() const {
  const Vec3 inv_sq = semi_axes.cwiseProduct(semi_axes).cwiseInverse();
  return axes_A * inv_sq.asDiagonal() * axes_A.transpose();
}

double Ellipsoid::lengthScale() const { return std::cbrt(semi_axes.prod()); }

double Ellipsoid::implicitValue(const Vec3& u_A) const {
  const Vec3 d = u_A - centre_A;
  return d.dot(shapeMatrix() * d) - 1.0;
}

PointOnEllipsoid::PointOnEllipsoid(std::string name, int ellipsoid_body, Ellipsoid ellipsoid, int point_body, Vec3 s_B)
    : Constraint(std::move(name), ellipsoid_body, point_body),
      ellipsoid_(ellipsoid),
      M_(ellipsoid.shapeMatrix()),
      rho_(ellipsoid.lengthScale()),
      s_B_(s_B) {}

void PointOnEllipsoid::residual(const BodyFrame& a, const BodyFrame& b, double* out) const {
  const Vec3 d = a.R_GB.transpose() * (b.pointToGlobal(s_B_) - a.r_GB_G) - ellipsoid_.centre_A;
  out[0] = 0.5 * rho_ * (d.dot(M_ * d) - 1.0);
}

void PointOnEllipsoid::jacobian(const BodyFrame& a, const BodyFrame& b, RowBlock& ja, RowBlock& jb) const {
  // ḋ = R_Aᵀ(ṙ_B − R_B s̃_B ω'_B − ṙ_A) + ũ ω'_A.
  const Vec3 u = a.R_GB.transpose() * (b.pointToGlobal(s_B_) - a.r_GB_G);
  const Vec3 g = rho_ * M_ * (u - ellipsoid_.centre_A);
  const Eigen::RowVector3d g_G = (a.R_GB * g).transpose();
  ja.block<1, 3>(0, 0) = -g_G;
  ja.block<1, 3>(0, 3) = g.transpose() * skew(u);
  jb.block<1, 3>(0, 0) = g_G;
  jb.block<1, 3>(0, 3) = -g_G * b.R_GB * skew(s_B_);
}

void PointOnEllipsoid::gamma(const BodyFrame& a, const BodyFrame& b, const BodyTwist& va, const BodyTwist& vb,
                             double* out) const {
  const Vec3& wa = va.w_GB_B;
  const Vec3& wb = vb.w_GB_B;
  const Vec3 u = a.R_GB.transpose() * (b.pointToGlobal(s_B_) - a.r_GB_G);
  const Vec3 d = u - ellipsoid_.centre_A;
  const Vec3 rel_vel_G = vb.v_GB_G + b.R_GB * wb.cross(s_B_) - va.v_GB_G;  // Ṗ − ṙ_A
  const Vec3 rel_vel_A = a.R_GB.transpose() * rel_vel_G;
  const Vec3 d_rate = rel_vel_A - wa.cross(u);
  // d̈ with v̇ = 0: the velocity-product terms only.
  const Vec3 d_acc = -wa.cross(rel_vel_A) + a.R_GB.transpose() * (b.R_GB * wb.cross(wb.cross(s_B_))) - wa.cross(d_rate);
  out[0] = -rho_ * (d_rate.dot(M_ * d_rate) + (M_ * d).dot(d_acc));
}

Vec3 PointOnEllipsoid::outwardNormal_G(const BodyFrame& a, const BodyFrame& b) const {
  const Vec3 d = a.R_GB.transpose() * (b.pointToGlobal(s_B_) - a.r_GB_G) - ellipsoid_.centre_A;
  return (a.R_GB * (M_ * d)).normalized();
}

}  // namespace girdle
