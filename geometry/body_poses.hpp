// The body poses a path is evaluated in: position and rotation per body, with the rotation of
// a not-quite-unit Euler-parameter vector p normalised (R_GB/|p|², R being quadratic in p), so
// that path points stay rigid on their bodies between projections; ground has the identity
// pose. Shared by girdle's obstacle-set evaluator and the OpenSim wrap evaluator.
#pragma once

#include <vector>

#include "geometry/path_state.hpp"
#include "multibody/body_frame.hpp"

namespace girdle {

struct BodyPose {
  Vec3 r = Vec3::Zero();
  Mat3 R = Mat3::Identity();
};

class BodyPoses {
 public:
  explicit BodyPoses(const std::vector<BodyFrame>& frames) : poses_(frames.size()) {
    for (std::size_t i = 0; i < frames.size(); ++i) {
      const double n2 = frames[i].p_GB.squaredNorm();
      poses_[i].r = frames[i].r_GB_G;
      poses_[i].R = n2 > 0.0 ? Mat3(frames[i].R_GB / n2) : frames[i].R_GB;
    }
  }

  const BodyPose& pose(int body) const { return body == kGround ? ground_ : poses_[body]; }
  Vec3 toGlobal(int body, const Vec3& p_B) const { return pose(body).r + pose(body).R * p_B; }
  Vec3 toBody(int body, const Vec3& p_G) const { return pose(body).R.transpose() * (p_G - pose(body).r); }

  /// Appends the term δL = g_G · δp of the point p_G fixed to `body` (nothing for ground).
  void addGradientTerm(std::vector<LengthGradientTerm>& gradient, int body, const Vec3& p_G, const Vec3& g_G) const {
    if (body == kGround) return;
    LengthGradientTerm t;
    t.body = body;
    t.p_BP_B = toBody(body, p_G);
    t.g_G = g_G;
    t.g_B = pose(body).R.transpose() * g_G;
    gradient.push_back(t);
  }

 private:
  std::vector<BodyPose> poses_;
  BodyPose ground_;
};

}  // namespace girdle
