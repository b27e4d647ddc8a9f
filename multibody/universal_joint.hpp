// Universal (Cardan) joint (4 rows): point s_A of A meets point s_B of B (3 rows), and the
// first rotation axis u_A (fixed in A) keeps its angle to the second axis u_B (fixed in B):
// (R_A u_A) · (R_B u_B) = cos β (1 row). An OpenSim CustomJoint with two rotations and no
// translation, such as the thoracoscapular model's sternoclavicular joint, is this joint:
// the first axis turns neither with the first rotation nor does the second with the second,
// so their angle β is the one between them at any pose.
#pragma once

#include "multibody/constraint.hpp"

namespace girdle {

class UniversalJoint final : public Constraint {
 public:
  /// u_A and u_B need not be unit; they are normalised.
  UniversalJoint(std::string name, int body_a, Vec3 s_A, Vec3 u_A, int body_b, Vec3 s_B, Vec3 u_B, double cos_angle);

  std::string_view kind() const override { return "universal"; }
  int rows() const override { return 4; }
  void residual(const BodyFrame& a, const BodyFrame& b, double* out) const override;
  void jacobian(const BodyFrame& a, const BodyFrame& b, RowBlock& ja, RowBlock& jb) const override;
  void gamma(const BodyFrame& a, const BodyFrame& b, const BodyTwist& va, const BodyTwist& vb,
             double* out) const override;
  Vec3 reactionPoint_G(const BodyFrame& a, const BodyFrame&) const override { return a.pointToGlobal(s_A_); }

 private:
  Vec3 s_A_, u_A_, s_B_, u_B_;
  double cos_angle_;
};

}  // namespace girdle
