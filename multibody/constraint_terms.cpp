#include "multibody/constraint_terms.hpp"

namespace girdle::terms {

void pointsCoincideResidual(const BodyFrame& a, const Vec3& s_A, const BodyFrame& b, const Vec3& s_B, double* out) {
  Eigen::Map<Vec3>{out} = a.pointToGlobal(s_A) - b.pointToGlobal(s_B);
}

void pointsCoincideJacobian(const BodyFrame& a, const Vec3& s_A, const BodyFrame& b, const Vec3& s_B, RowBlock& ja,
                            RowBlock& jb, int row) {
  // d/dt (R s') = R (ω' × s') = −R s̃' ω'.
  ja.block<3, 3>(row, 0) = Mat3::Identity();
  ja.block<3, 3>(row, 3) = -a.R_GB * skew(s_A);
  jb.block<3, 3>(row, 0) = -Mat3::Identity();
  jb.block<3, 3>(row, 3) = b.R_GB * skew(s_B);
}

void pointsCoincideGamma(const BodyFrame& a, const Vec3& s_A, const BodyFrame& b, const Vec3& s_B, const BodyTwist& va,
                         const BodyTwist& vb, double* out) {
  const Vec3& wa = va.w_GB_B;
  const Vec3& wb = vb.w_GB_B;
  Eigen::Map<Vec3>{out} = -a.R_GB * wa.cross(wa.cross(s_A)) + b.R_GB * wb.cross(wb.cross(s_B));
}

double perpendicularResidual(const BodyFrame& a, const Vec3& u_A, const BodyFrame& b, const Vec3& u_B) {
  return (a.R_GB * u_A).dot(b.R_GB * u_B);
}

void perpendicularJacobian(const BodyFrame& a, const Vec3& u_A, const BodyFrame& b, const Vec3& u_B, RowBlock& ja,
                           RowBlock& jb, int row) {
  // (ω × u)·x = ω·(u × x), with x the other vector in this body's frame.
  const Vec3 other_in_A = a.R_GB.transpose() * (b.R_GB * u_B);
  const Vec3 other_in_B = b.R_GB.transpose() * (a.R_GB * u_A);
  ja.block<1, 3>(row, 0).setZero();
  ja.block<1, 3>(row, 3) = u_A.cross(other_in_A).transpose();
  jb.block<1, 3>(row, 0).setZero();
  jb.block<1, 3>(row, 3) = u_B.cross(other_in_B).transpose();
}

double perpendicularGamma(const BodyFrame& a, const Vec3& u_A, const BodyFrame& b, const Vec3& u_B, const BodyTwist& va,
                          const BodyTwist& vb) {
  const Vec3& wa = va.w_GB_B;
  const Vec3& wb = vb.w_GB_B;
  const Vec3 ua_G = a.R_GB * u_A;
  const Vec3 ub_G = b.R_GB * u_B;
  const Vec3 ua_rate_G = a.R_GB * wa.cross(u_A);
  const Vec3 ub_rate_G = b.R_GB * wb.cross(u_B);
  const Vec3 ua_acc_G = a.R_GB * wa.cross(wa.cross(u_A));
  const Vec3 ub_acc_G = b.R_GB * wb.cross(wb.cross(u_B));
  return -(ua_acc_G.dot(ub_G) + ua_G.dot(ub_acc_G) + 2.0 * ua_rate_G.dot(ub_rate_G));
}

namespace {
Vec4 orientationError(const BodyFrame& a, const Vec4& c_AB, const BodyFrame& b) {
  return quatMultiply(quatConjugate(quatMultiply(a.p_GB, c_AB)), b.p_GB);
}
}  // namespace

void orientationResidual(const BodyFrame& a, const Vec4& c_AB, const BodyFrame& b, double* out) {
  Eigen::Map<Vec3>{out} = 2.0 * orientationError(a, c_AB, b).tail<3>();
}

void orientationJacobian(const BodyFrame& a, const Vec4& c_AB, const BodyFrame& b, RowBlock& ja, RowBlock& jb,
                         int row) {
  // q = (p_A ⊗ c)* ⊗ p_B;  q̇ = (0, −Cᵀω'_A/2) ⊗ q + q ⊗ (0, ω'_B/2).
  // vec((0,x) ⊗ q) = (q0 I − q̃) x,   vec(q ⊗ (0,y)) = (q0 I + q̃) y.
  const Vec4 q = orientationError(a, c_AB, b);
  const Mat3 q_skew = skew(q.tail<3>());
  const Mat3 C = rotationMatrix(c_AB);
  ja.block<3, 3>(row, 0).setZero();
  ja.block<3, 3>(row, 3) = -(q[0] * Mat3::Identity() - q_skew) * C.transpose();
  jb.block<3, 3>(row, 0).setZero();
  jb.block<3, 3>(row, 3) = q[0] * Mat3::Identity() + q_skew;
}

void orientationGamma(const BodyFrame& a, const Vec4& c_AB, const BodyFrame& b, const BodyTwist& va,
                      const BodyTwist& vb, double* out) {
  const Vec4 q = orientationError(a, c_AB, b);
  const Vec3 x = -0.5 * rotationMatrix(c_AB).transpose() * va.w_GB_B;
  const Vec3 y = 0.5 * vb.w_GB_B;
  const Vec4 q_rate = pureTimesQuat(x, q) + quatTimesPure(q, y);
  const Vec4 q_acc = pureTimesQuat(x, q_rate) + quatTimesPure(q_rate, y);
  Eigen::Map<Vec3>{out} = -2.0 * q_acc.tail<3>();
}

}  // namespace girdle::terms
