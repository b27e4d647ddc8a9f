#include "motion/euler_angles.hpp"

#include <algorithm>
#include <cmath>

namespace girdle::motion {

namespace {

struct Axes {
  int first, second, third;
};

Axes axesOf(EulerSequence seq) {
  switch (seq) {
    case EulerSequence::kYZX: return {1, 2, 0};
    case EulerSequence::kYZY: return {1, 2, 1};
    case EulerSequence::kYXZ: return {1, 0, 2};
    case EulerSequence::kYXY: return {1, 0, 1};
  }
  return {1, 2, 0};
}

// |cos b| (Y-X-Z) or |sin b| (Y-X-Y) below which the first and third axes are taken as aligned.
constexpr double kGimbalTolerance = 1e-12;

Vec3 unit(int axis) { return Vec3::Unit(axis); }

}  // namespace

const Mat3& isbToDsem() {
  static const Mat3 P = (Mat3() << 0, 0, 1, 0, 1, 0, -1, 0, 0).finished();
  return P;
}

Mat3 axisRotation(int axis, double angle) { return Eigen::AngleAxisd(angle, Vec3::Unit(axis)).toRotationMatrix(); }

Mat3 rotationAbout(const Vec3& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

Mat3 eulerMatrix(EulerSequence seq, const Vec3& abc) {
  const Axes ax = axesOf(seq);
  return axisRotation(ax.first, abc[0]) * axisRotation(ax.second, abc[1]) * axisRotation(ax.third, abc[2]);
}

Vec3 eulerAngles(EulerSequence seq, const Mat3& R) {
  Vec3 out;
  if (seq == EulerSequence::kYZX) {
    // R = Ry(a) Rz(b) Rx(c): R10 = sin b, R00 = cos a cos b, R20 = −sin a cos b,
    // R11 = cos b cos c, R12 = −cos b sin c.
    out[1] = std::asin(std::clamp(R(1, 0), -1.0, 1.0));
    out[0] = std::atan2(-R(2, 0), R(0, 0));
    out[2] = std::atan2(-R(1, 2), R(1, 1));
  } else if (seq == EulerSequence::kYXZ) {
    // R = Ry(a) Rx(b) Rz(c): R12 = −sin b, R02 = sin a cos b, R22 = cos a cos b,
    // R10 = cos b sin c, R11 = cos b cos c.
    out[1] = std::asin(std::clamp(-R(1, 2), -1.0, 1.0));
    if (std::hypot(R(1, 0), R(1, 1)) < kGimbalTolerance) {
      // b = ±90°: R00 = cos(a ∓ c), R01 = ±sin(a ∓ c); the defined combination goes into a.
      out[0] = R(1, 2) < 0.0 ? std::atan2(R(0, 1), R(0, 0)) : std::atan2(-R(0, 1), R(0, 0));
      out[2] = 0.0;
    } else {
      out[0] = std::atan2(R(0, 2), R(2, 2));
      out[2] = std::atan2(R(1, 0), R(1, 1));
    }
  } else if (seq == EulerSequence::kYXY) {
    // R = Ry(a) Rx(b) Ry(c): R11 = cos b, R01 = sin a sin b, R21 = cos a sin b,
    // R10 = sin b sin c, R12 = −sin b cos c; with b in [−π, 0], sin b ≤ 0.
    out[1] = -std::acos(std::clamp(R(1, 1), -1.0, 1.0));
    if (std::hypot(R(0, 1), R(2, 1)) < kGimbalTolerance) {
      // b = 0: R = Ry(a + c); b = −180°: R = Ry(a − c) diag(1, −1, −1).
      out[0] = R(1, 1) > 0.0 ? std::atan2(R(0, 2), R(0, 0)) : std::atan2(-R(0, 2), R(0, 0));
      out[2] = 0.0;
    } else {
      out[0] = std::atan2(-R(0, 1), -R(2, 1));
      out[2] = std::atan2(-R(1, 0), R(1, 2));
    }
  } else {
    // R = Ry(a) Rz(b) Ry(c): R11 = cos b, R21 = sin a sin b, R01 = −cos a sin b,
    // R12 = sin b sin c, R10 = sin b cos c.
    out[1] = std::acos(std::clamp(R(1, 1), -1.0, 1.0));
    const double s = std::sqrt(R(2, 1) * R(2, 1) + R(0, 1) * R(0, 1));
    if (s < 1e-12) {
      // b ≈ 0: only a + c is defined; R ≈ Ry(a + c).
      out[0] = std::atan2(R(0, 2), R(0, 0));
      out[2] = 0.0;
    } else {
      out[0] = std::atan2(R(2, 1), -R(0, 1));
      out[2] = std::atan2(R(1, 2), R(1, 0));
    }
  }
  return out;
}

AngularKinematics eulerAngularKinematics(EulerSequence seq, const Vec3& q, const Vec3& dq, const Vec3& ddq) {
  const Axes ax = axesOf(seq);
  const Mat3 R1 = axisRotation(ax.first, q[0]);
  const Mat3 R12 = R1 * axisRotation(ax.second, q[1]);
  const Mat3 R = R12 * axisRotation(ax.third, q[2]);
  const Vec3 u1 = unit(ax.first);
  const Vec3 u2 = R1 * unit(ax.second);
  const Vec3 u3 = R12 * unit(ax.third);
  const Vec3 w12 = dq[0] * u1 + dq[1] * u2;
  const Vec3 w = w12 + dq[2] * u3;
  const Vec3 alpha = ddq[0] * u1 + ddq[1] * u2 + dq[1] * (dq[0] * u1).cross(u2) + ddq[2] * u3 + dq[2] * w12.cross(u3);
  return {R.transpose() * w, R.transpose() * alpha};
}

double signedAngleAbout(const Vec3& n_in, const Vec3& u, const Vec3& w) {
  const Vec3 n = n_in.normalized();
  const Vec3 up = u - n.dot(u) * n;
  const Vec3 wp = w - n.dot(w) * n;
  return std::atan2(n.dot(up.cross(wp)), up.dot(wp));
}

Vec3 relativeRotationVector(const Vec4& p_from, const Vec4& p_to) {
  return rotationVectorFromEulerParameters(quatMultiply(quatConjugate(p_from), p_to));
}

}  // namespace girdle::motion
