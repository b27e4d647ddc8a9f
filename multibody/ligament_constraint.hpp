// A taut ligament: point s_A of body A and point s_B of body B stay at the distance L they
// have in the model's reference pose (1 row). It is the rigid-link idealisation of a stiff
// ligament used for the conoid ligament by van der Helm's DSEM and AnyBody's shoulder: its
// length is taken as constant, so no rest length or stiffness is needed.
//
//     Φ = (dᵀd − L²) / (2L),   d = (r_B + R_B s_B) − (r_A + R_A s_A)   (m; ≈ |d| − L)
//
// Sign: the constraint applies −Φ_Bᵀλ = −(d/L) λ to body B, so λ > 0 pulls B towards A and
// A towards B: λ is the ligament's tension (N, exactly when |d| = L). A ligament can only
// pull; the sharing problem bounds λ ≥ 0 (optim/model_sharing_problem.cpp).
#pragma once

#include "multibody/constraint.hpp"

namespace girdle {

class LigamentConstraint final : public Constraint {
 public:
  LigamentConstraint(std::string name, int body_a, Vec3 s_A, int body_b, Vec3 s_B, double length_m)
      : Constraint(std::move(name), body_a, body_b), s_A_(s_A), s_B_(s_B), length_(length_m) {}

  std::string_view kind() const override { return "ligament"; }
  int rows() const override { return 1; }
  void residual(const BodyFrame& a, const BodyFrame& b, double* out) const override;
  void jacobian(const BodyFrame& a, const BodyFrame& b, RowBlock& ja, RowBlock& jb) const override;
  void gamma(const BodyFrame& a, const BodyFrame& b, const BodyTwist& va, const BodyTwist& vb,
             double* out) const override;
  Vec3 reactionPoint_G(const BodyFrame& a, const BodyFrame&) const override { return a.pointToGlobal(s_A_); }

  const Vec3& pointOnA() const { return s_A_; }
  const Vec3& pointOnB() const { return s_B_; }
  double length() const { return length_; }

 private:
  Vec3 s_A_, s_B_;
  double length_;
};

}  // namespace girdle
