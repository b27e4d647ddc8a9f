// Weld (fixed) joint, 6 rows: point s_A of A meets point s_B of B, and B's orientation
// relative to A is the constant c_AB (so that p_B = p_A ⊗ c_AB). With A = ground this fixes
// a body in space (the thorax); between bodies it rigidly joins them (rib cage to thorax).
#pragma once

#include "multibody/constraint.hpp"

namespace girdle {

class WeldJoint final : public Constraint {
 public:
  WeldJoint(std::string name, int body_a, Vec3 s_A, int body_b, Vec3 s_B, Vec4 c_AB)
      : Constraint(std::move(name), body_a, body_b), s_A_(s_A), s_B_(s_B), c_AB_(c_AB.normalized()) {}

  std::string_view kind() const override { return "weld"; }
  int rows() const override { return 6; }
  void residual(const BodyFrame& a, const BodyFrame& b, double* out) const override;
  void jacobian(const BodyFrame& a, const BodyFrame& b, RowBlock& ja, RowBlock& jb) const override;
  void gamma(const BodyFrame& a, const BodyFrame& b, const BodyTwist& va, const BodyTwist& vb,
             double* out) const override;
  Vec3 reactionPoint_G(const BodyFrame& a, const BodyFrame&) const override { return a.pointToGlobal(s_A_); }

 private:
  Vec3 s_A_, s_B_;
  Vec4 c_AB_;
};

}  // namespace girdle
