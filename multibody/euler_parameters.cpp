#include "multibody/euler_parameters.hpp"

#include <cmath>

namespace girdle {

Mat3 skew(const Vec3& a) {
  Mat3 m;
  m << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return m;
}

Vec4 quatMultiply(const Vec4& a, const Vec4& b) {
  const double a0 = a[0];
  const Vec3 av = a.tail<3>();
  const double b0 = b[0];
  const Vec3 bv = b.tail<3>();
  Vec4 out;
  out[0] = a0 * b0 - av.dot(bv);
  out.tail<3>() = a0 * bv + b0 * av + av.cross(bv);
  return out;
}

Vec4 quatConjugate(const Vec4& p) { return Vec4(p[0], -p[1], -p[2], -p[3]); }

Vec4 quatTimesPure(const Vec4& p, const Vec3& w) {
  const Vec3 e = p.tail<3>();
  Vec4 out;
  out[0] = -e.dot(w);
  out.tail<3>() = p[0] * w + e.cross(w);
  return out;
}

Vec4 pureTimesQuat(const Vec3& w, const Vec4& p) {
  const Vec3 e = p.tail<3>();
  Vec4 out;
  out[0] = -w.dot(e);
  out.tail<3>() = p[0] * w + w.cross(e);
  return out;
}

Mat3 rotationMatrix(const Vec4& p) {
  const double e0 = p[0];
  const Vec3 e = p.tail<3>();
  return (e0 * e0 - e.squaredNorm()) * Mat3::Identity() + 2.0 * e * e.transpose() + 2.0 * e0 * skew(e);
}

Mat34 matrixG(const Vec4& p) {
  Mat34 g;
  g.col(0) = -p.tail<3>();
  g.rightCols<3>() = p[0] * Mat3::Identity() + skew(p.tail<3>());
  return g;
}

Mat34 matrixL(const Vec4& p) {
  Mat34 l;
  l.col(0) = -p.tail<3>();
  l.rightCols<3>() = p[0] * Mat3::Identity() - skew(p.tail<3>());
  return l;
}

Vec4 eulerParametersFromMatrix(const Mat3& R) {
  const double tr = R.trace();
  Vec4 p;
  // Choose the largest of e0², e1², e2², e3² as pivot for accuracy.
  const double c0 = tr, c1 = R(0, 0), c2 = R(1, 1), c3 = R(2, 2);
  if (c0 >= c1 && c0 >= c2 && c0 >= c3) {
    const double e0 = 0.5 * std::sqrt(1.0 + tr);
    p << e0, (R(2, 1) - R(1, 2)) / (4 * e0), (R(0, 2) - R(2, 0)) / (4 * e0), (R(1, 0) - R(0, 1)) / (4 * e0);
  } else if (c1 >= c2 && c1 >= c3) {
    const double e1 = 0.5 * std::sqrt(1.0 + 2 * R(0, 0) - tr);
    p << (R(2, 1) - R(1, 2)) / (4 * e1), e1, (R(0, 1) + R(1, 0)) / (4 * e1), (R(0, 2) + R(2, 0)) / (4 * e1);
  } else if (c2 >= c3) {
    const double e2 = 0.5 * std::sqrt(1.0 + 2 * R(1, 1) - tr);
    p << (R(0, 2) - R(2, 0)) / (4 * e2), (R(0, 1) + R(1, 0)) / (4 * e2), e2, (R(1, 2) + R(2, 1)) / (4 * e2);
  } else {
    const double e3 = 0.5 * std::sqrt(1.0 + 2 * R(2, 2) - tr);
    p << (R(1, 0) - R(0, 1)) / (4 * e3), (R(0, 2) + R(2, 0)) / (4 * e3), (R(1, 2) + R(2, 1)) / (4 * e3), e3;
  }
  if (p[0] < 0) p = -p;
  return p.normalized();
}

Vec4 eulerParametersFromRotationVector(const Vec3& phi) {
  const double angle = phi.norm();
  Vec4 p;
  if (angle < 1e-8) {
    // Taylor series keeps the map smooth at zero.
    p[0] = 1.0 - angle * angle / 8.0;
    p.tail<3>() = 0.5 * phi * (1.0 - angle * angle / 24.0);
    return p.normalized();
  }
  p[0] = std::cos(0.5 * angle);
  p.tail<3>() = std::sin(0.5 * angle) / angle * phi;
  return p;
}

Vec3 rotationVectorFromEulerParameters(const Vec4& p_in) {
  const Vec4 p = p_in[0] < 0 ? Vec4(-p_in) : p_in;
  const double s = p.tail<3>().norm();
  if (s < 1e-12) return 2.0 * p.tail<3>();
  const double angle = 2.0 * std::atan2(s, p[0]);
  return angle / s * p.tail<3>();
}

Vec4 integrateRotation(const Vec4& p, const Vec3& delta_w_body) {
  return quatMultiply(p, eulerParametersFromRotationVector(delta_w_body));
}

bool isRotationMatrix(const Mat3& R, double tol) {
  return (R.transpose() * R - Mat3::Identity()).cwiseAbs().maxCoeff() <= tol &&
         std::abs(R.determinant() - 1.0) <= 3 * tol;
}

}  // namespace girdle
