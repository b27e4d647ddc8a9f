// Shared helpers of the unit tests: random poses, and moving a pose along the constraint
// manifold's natural chart (r + h δr, p ⊗ exp(h δω'/2)).
#pragma once

#include <random>

#include "multibody/body_frame.hpp"
#include "multibody/model.hpp"

namespace girdle::test {

inline Vec3 randomVec3(std::mt19937& rng, double scale = 1.0) {
  std::normal_distribution<double> n(0.0, scale);
  return Vec3(n(rng), n(rng), n(rng));
}

inline Vec4 randomUnitQuaternion(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Vec4(n(rng), n(rng), n(rng), n(rng)).normalized();
}

/// A random frame; `norm` scales the Euler parameters (1 = unit).
inline BodyFrame randomFrame(std::mt19937& rng, double norm = 1.0) {
  return BodyFrame::fromPose(randomVec3(rng, 0.2), norm * randomUnitQuaternion(rng));
}

inline BodyFrame moved(const BodyFrame& f, const BodyTwist& dir, double h) {
  return BodyFrame::fromPose(f.r_GB_G + h * dir.v_GB_G, integrateRotation(f.p_GB, h * dir.w_GB_B));
}

inline BodyTwist randomTwist(std::mt19937& rng) { return {randomVec3(rng), randomVec3(rng)}; }

/// Moves every body of q along the velocity-space direction dv by h.
inline Eigen::VectorXd movedPositions(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& dv,
                                      double h) {
  Eigen::VectorXd out = q;
  for (int i = 0; i < model.bodyCount(); ++i) {
    out.segment<3>(7 * i) += h * dv.segment<3>(6 * i);
    out.segment<4>(7 * i + 3) = integrateRotation(q.segment<4>(7 * i + 3), h * dv.segment<3>(6 * i + 3));
  }
  return out;
}

}  // namespace girdle::test
