// Shared helpers of the muscle-path tests: building frames and definitions from global
// positions, central differences of the path length along manifold directions, and sweeps.
#pragma once

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "geometry/path_evaluation.hpp"
#include "test_support.hpp"

namespace girdle::test {

inline Vec3 toBody(const BodyFrame& f, const Vec3& p_G) {
  const Mat3 R = f.R_GB / f.p_GB.squaredNorm();
  return R.transpose() * (p_G - f.r_GB_G);
}
inline Mat3 axesToBody(const BodyFrame& f, const Mat3& R_GO) {
  const Mat3 R = f.R_GB / f.p_GB.squaredNorm();
  return R.transpose() * R_GO;
}

inline FixedPoint fixedAt(const std::vector<BodyFrame>& frames, int body, const Vec3& p_G) {
  return {body, body == kGround ? p_G : toBody(frames[body], p_G)};
}
inline CylinderObstacle cylinderAt(const std::vector<BodyFrame>& frames, int body, const Vec3& c_G, const Mat3& R_GO,
                                   double diameter) {
  CylinderObstacle c;
  c.body = body;
  c.p_BO_B = body == kGround ? c_G : toBody(frames[body], c_G);
  c.R_BO = body == kGround ? R_GO : axesToBody(frames[body], R_GO);
  c.diameter = diameter;
  return c;
}
inline StubObstacle stubAt(const std::vector<BodyFrame>& frames, int body, const Vec3& c_G, const Mat3& R_GO,
                           double diameter) {
  const CylinderObstacle c = cylinderAt(frames, body, c_G, R_GO, diameter);
  return {c.body, c.p_BO_B, c.R_BO, c.diameter};
}
inline SphereObstacle sphereAt(const std::vector<BodyFrame>& frames, int body, const Vec3& c_G, double diameter) {
  return {body, body == kGround ? c_G : toBody(frames[body], c_G), diameter};
}

inline std::vector<BodyFrame> randomFrames(std::mt19937& rng, int n, double norm = 1.0) {
  std::vector<BodyFrame> f;
  for (int i = 0; i < n; ++i) f.push_back(randomFrame(rng, norm));
  return f;
}

inline std::vector<BodyFrame> movedFrames(const std::vector<BodyFrame>& frames, const Eigen::VectorXd& dv, double h) {
  std::vector<BodyFrame> out = frames;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const BodyTwist t{dv.segment<3>(6 * i), dv.segment<3>(6 * i + 3)};
    out[i] = moved(frames[i], t, h);
  }
  return out;
}

/// Every obstacle's status (and stub contact) the same in both states.
inline bool sameStatuses(const PathState& a, const PathState& b) {
  if (a.obstacles.size() != b.obstacles.size()) return false;
  for (std::size_t k = 0; k < a.obstacles.size(); ++k) {
    if (a.obstacles[k].part_status != b.obstacles[k].part_status) return false;
    if (a.obstacles[k].stub_contact != b.obstacles[k].stub_contact) return false;
  }
  return true;
}

struct FdResult {
  bool comparable = false;  // no status change within ±h
  double analytic = 0.0, numeric = 0.0;
};

/// (∂L/∂v)·dv against central differences of L along dv (manifold chart), Richardson-
/// extrapolated from steps h and h/2 (error O(h⁴)); not comparable when a status changes.
inline FdResult lengthDerivativeCheck(const PathDefinition& path, const std::vector<BodyFrame>& frames,
                                      const Eigen::VectorXd& dv, double h = 2e-6) {
  FdResult r;
  const PathState s0 = evaluatePath(path, frames);
  r.comparable = true;
  double L[4];
  const double steps[4] = {h, -h, 0.5 * h, -0.5 * h};
  for (int k = 0; k < 4; ++k) {
    const PathState s = evaluatePath(path, movedFrames(frames, dv, steps[k]));
    r.comparable = r.comparable && sameStatuses(s0, s);
    L[k] = s.length;
  }
  const double d1 = (L[0] - L[1]) / (2.0 * h), d2 = (L[2] - L[3]) / h;
  r.analytic = lengthGradient(s0, static_cast<int>(frames.size())).dot(dv);
  r.numeric = (4.0 * d2 - d1) / 3.0;
  return r;
}

inline Eigen::VectorXd randomDirection(std::mt19937& rng, int bodies) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::VectorXd dv(6 * bodies);
  for (int j = 0; j < dv.size(); ++j) dv[j] = n(rng);
  return dv;
}

/// A rotation of body frames about a fixed global axis k through c by angle theta; its
/// velocity per unit dθ/dt as a 6n twist vector (only `body` moves).
struct RotatingBody {
  int body = 0;
  Vec3 axis_G = Vec3::UnitZ();
  Vec3 centre_G = Vec3::Zero();
  BodyFrame start;

  BodyFrame at(double theta) const {
    const Mat3 Rk = Eigen::AngleAxisd(theta, axis_G.normalized()).toRotationMatrix();
    const Vec3 r = centre_G + Rk * (start.r_GB_G - centre_G);
    const Mat3 R = Rk * start.R_GB;
    return BodyFrame::fromPose(r, eulerParametersFromMatrix(R));
  }
  Eigen::VectorXd rate(const BodyFrame& f, int bodies) const {
    Eigen::VectorXd v = Eigen::VectorXd::Zero(6 * bodies);
    const Vec3 k = axis_G.normalized();
    v.segment<3>(6 * body) = k.cross(f.r_GB_G - centre_G);
    v.segment<3>(6 * body + 3) = f.R_GB.transpose() * k;
    return v;
  }
};

struct SweepSample {
  double theta = 0.0, length = 0.0, rate = 0.0;  // rate = dL/dθ (analytic)
  PathState state;
};

inline std::vector<SweepSample> sweep(const PathDefinition& path, std::vector<BodyFrame> frames,
                                      const RotatingBody& motion, double from, double to, double step) {
  std::vector<SweepSample> out;
  const int n = static_cast<int>(frames.size());
  const int steps = static_cast<int>(std::lround((to - from) / step));
  for (int i = 0; i <= steps; ++i) {
    SweepSample s;
    s.theta = from + i * step;
    frames[motion.body] = motion.at(s.theta);
    s.state = evaluatePath(path, frames);
    s.length = s.state.length;
    s.rate = lengthGradient(s.state, n).dot(motion.rate(frames[motion.body], n));
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace girdle::test
