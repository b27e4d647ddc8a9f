#include "multibody/scapulothoracic_joint.hpp"

namespace girdle {

ScapulothoracicJoint::ScapulothoracicJoint(std::string name, int body_a, Ellipsoid ellipsoid, int body_b, Vec3 s_B,
                                           Vec3 w_B)
    : Constraint(name, body_a, body_b),
      surface_(std::move(name), body_a, ellipsoid, body_b, s_B),
      N_(ellipsoid.axes_A * ellipsoid.semi_axes.cwiseInverse().asDiagonal() * ellipsoid.axes_A.transpose()),
      s_B_(s_B),
      w_B_(w_B.normalized()) {}

void ScapulothoracicJoint::residual(const BodyFrame& a, const BodyFrame& b, double* out) const {
  surface_.residual(a, b, out);
  const Vec3 d = a.R_GB.transpose() * (b.pointToGlobal(s_B_) - a.r_GB_G) - ellipsoid().centre_A;
  const Vec3 z = a.R_GB.transpose() * (b.R_GB * w_B_);
  out[1] = (N_ * d).dot(z);
}

void ScapulothoracicJoint::jacobian(const BodyFrame& a, const BodyFrame& b, RowBlock& ja, RowBlock& jb) const {
  RowBlock ra(1, 6), rb(1, 6);
  surface_.jacobian(a, b, ra, rb);
  ja.row(0) = ra.row(0);
  jb.row(0) = rb.row(0);
  const Vec3 u = a.R_GB.transpose() * (b.pointToGlobal(s_B_) - a.r_GB_G);
  const Vec3 d = u - ellipsoid().centre_A;
  const Vec3 z = a.R_GB.transpose() * (b.R_GB * w_B_);
  const Vec3 g = N_ * z, h = N_ * d;
  const Eigen::RowVector3d g_G = (a.R_GB * g).transpose();
  const Mat3 R_AB = a.R_GB.transpose() * b.R_GB;
  ja.block<1, 3>(1, 0) = -g_G;
  ja.block<1, 3>(1, 3) = g.transpose() * skew(u) + h.transpose() * skew(z);
  jb.block<1, 3>(1, 0) = g_G;
  jb.block<1, 3>(1, 3) = -g_G * b.R_GB * skew(s_B_) - h.transpose() * R_AB * skew(w_B_);
}

void ScapulothoracicJoint::gamma(const BodyFrame& a, const BodyFrame& b, const BodyTwist& va, const BodyTwist& vb,
                                 double* out) const {
  surface_.gamma(a, b, va, vb, out);
  const Vec3& wa = va.w_GB_B;
  const Vec3& wb = vb.w_GB_B;
  const Vec3 u = a.R_GB.transpose() * (b.pointToGlobal(s_B_) - a.r_GB_G);
  const Vec3 d = u - ellipsoid().centre_A;
  const Vec3 rel_vel_A = a.R_GB.transpose() * (vb.v_GB_G + b.R_GB * wb.cross(s_B_) - va.v_GB_G);
  const Vec3 d_rate = rel_vel_A - wa.cross(u);
  const Vec3 d_acc = -wa.cross(rel_vel_A) + a.R_GB.transpose() * (b.R_GB * wb.cross(wb.cross(s_B_))) - wa.cross(d_rate);
  const Vec3 z = a.R_GB.transpose() * (b.R_GB * w_B_);
  const Vec3 w_rate_A = a.R_GB.transpose() * (b.R_GB * wb.cross(w_B_));
  const Vec3 z_rate = w_rate_A - wa.cross(z);
  const Vec3 z_acc = a.R_GB.transpose() * (b.R_GB * wb.cross(wb.cross(w_B_))) - wa.cross(w_rate_A) - wa.cross(z_rate);
  out[1] = -((N_ * z).dot(d_acc) + 2.0 * d_rate.dot(N_ * z_rate) + (N_ * d).dot(z_acc));
}

}  // namespace girdle
