// The pose and velocity of one body, as algorithms see them.
//
// Position coordinates q_i = (r_i, p_i): r_i the global position of the body frame's origin
// (the centre of mass in girdle's models), p_i its Euler parameters. Velocity coordinates
// v_i = (ṙ_i in the global frame, ω'_i in the body frame). Ground is a body-less frame with
// identity pose and zero velocity (index kGround).
#pragma once

#include "multibody/euler_parameters.hpp"

namespace girdle {

inline constexpr int kGround = -1;
inline constexpr int kPositionCoordinatesPerBody = 7;
inline constexpr int kVelocityCoordinatesPerBody = 6;

/// Pose of a body frame B in the global frame G, with its rotation matrix cached.
struct BodyFrame {
  Vec3 r_GB_G = Vec3::Zero();            // origin of B, global frame (m)
  Vec4 p_GB = Vec4(1.0, 0.0, 0.0, 0.0);  // Euler parameters
  Mat3 R_GB = Mat3::Identity();          // rotation matrix A(p)

  static BodyFrame fromPose(const Vec3& r, const Vec4& p) { return {r, p, rotationMatrix(p)}; }
  Vec3 pointToGlobal(const Vec3& s_B) const { return r_GB_G + R_GB * s_B; }
};

/// Velocity of a body: ṙ (global) and ω' (body frame).
struct BodyTwist {
  Vec3 v_GB_G = Vec3::Zero();  // m/s
  Vec3 w_GB_B = Vec3::Zero();  // rad/s
};

}  // namespace girdle
