// Spherical (ball) joint: point s_A of body A and point s_B of body B coincide (3 rows).
// Used for the sternoclavicular, acromioclavicular and glenohumeral joints.
#pragma once

#include "multibody/constraint.hpp"

namespace girdle {

class SphericalJoint final : public Constraint {
 public:
  SphericalJoint(std::string name, int body_a, Vec3 s_A, int body_b, Vec3 s_B)
      : Constraint(std::move(name), body_a, body_b), s_A_(s_A), s_B_(s_B) {}

  std::string_view kind() const override { return "spherical"; }
  int rows() const override { return 3; }
  void residual(const BodyFrame& a, const BodyFrame& b, double* out) const override;
  void jacobian(const BodyFrame& a, const BodyFrame& b, RowBlock& ja, RowBlock& jb) const override;
  void gamma(const BodyFrame& a, const BodyFrame& b, const BodyTwist& va, const BodyTwist& vb,
             double* out) const override;
  Vec3 reactionPoint_G(const BodyFrame& a, const BodyFrame&) const override { return a.pointToGlobal(s_A_); }

  const Vec3& pointOnA() const { return s_A_; }
  const Vec3& pointOnB() const { return s_B_; }

 private:
  Vec3 s_A_, s_B_;
};

}  // namespace girdle
