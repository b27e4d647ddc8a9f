// The body poses a path is evaluated in: position and rotation per body, with the rotation of
// a not-quite-unit Euler-parameter vector p normalised (R_GB/|p|², R being quadratic in p), so
// that path points stay rigid on their bodies between projections; and ground's identity pose.
#pragma once

#include <vector>

#include "multibody/body_frame.hpp"

namespace girdle {

struct BodyPose {
  Vec3 r = Vec3::Zero();
  Mat3 R = Mat3::Identity();
};

inline std::vector<BodyPose> normalisedPoses(const std::vector<BodyFrame>& frames) {
  std::vector<BodyPose> poses(frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const double n2 = frames[i].p_GB.squaredNorm();
    poses[i].r = frames[i].r_GB_G;
    poses[i].R = n2 > 0.0 ? Mat3(frames[i].R_GB / n2) : frames[i].R_GB;
  }
  return poses;
}

}  // namespace girdle
