// Revolute (hinge) joint (5 rows): point s_A of A meets point s_B of B (3 rows), and the
// hinge axis h_A of A stays parallel to h_B of B, written as h_A ⟂ f_B and h_A ⟂ g_B with
// f_B, g_B two unit vectors of B perpendicular to h_B (2 rows). Used for the humeroulnar
// (HU) and radioulnar (RU) joints, whose axes the model gives as point pairs.
#pragma once

#include "multibody/constraint.hpp"

namespace girdle {

class RevoluteJoint final : public Constraint {
 public:
  /// h_A and h_B need not be unit; they are normalised.
  RevoluteJoint(std::string name, int body_a, Vec3 s_A, Vec3 h_A, int body_b, Vec3 s_B, Vec3 h_B);

  std::string_view kind() const override { return "revolute"; }
  int rows() const override { return 5; }
  void residual(const BodyFrame& a, const BodyFrame& b, double* out) const override;
  void jacobian(const BodyFrame& a, const BodyFrame& b, RowBlock& ja, RowBlock& jb) const override;
  void gamma(const BodyFrame& a, const BodyFrame& b, const BodyTwist& va, const BodyTwist& vb,
             double* out) const override;
  Vec3 reactionPoint_G(const BodyFrame& a, const BodyFrame&) const override { return a.pointToGlobal(s_A_); }

  const Vec3& axisOnA() const { return h_A_; }
  const Vec3& axisOnB() const { return h_B_; }

 private:
  Vec3 s_A_, h_A_, s_B_, h_B_, f_B_, g_B_;
};

}  // namespace girdle
