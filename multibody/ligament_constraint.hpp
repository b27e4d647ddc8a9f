// A taut ligament between point s_A of body A and point s_B of body B (1 row), in one of two
// idealisations of a stiff ligament whose rest length and stiffness are unknown:
//
//   LigamentLength::kConstant  a rigid link: the points keep the distance L they have in the
//       model's reference pose (van der Helm's DSEM and AnyBody's conoid). A kinematic
//       constraint: it removes one degree of freedom.
//   LigamentLength::kFree      a tension-only force element: taut at whatever length the motion
//       gives (its strain, a few per cent, is below what rigid-body kinematics resolve), so it
//       constrains nothing (constrainsMotion() is false) and only its tension enters the
//       equations of motion, along the line between the points.
//
//     Φ = (dᵀd − L²) / (2L),   d = (r_B + R_B s_B) − (r_A + R_A s_A)   (m; ≈ |d| − L)
//
// Both use the row Φ_v, whose force part on B is d/L: the constraint applies −Φ_Bᵀλ = −(d/L) λ
// to body B, so λ > 0 pulls B towards A and A towards B, and λ |d|/L is the tension (N; λ
// itself when |d| = L). A ligament can only pull; the sharing problem bounds λ ≥ 0
// (optim/model_sharing_problem.cpp). For the free kind Φ is the length change from the
// reference pose, reported but never driven to zero.
#pragma once

#include "multibody/constraint.hpp"

namespace girdle {

enum class LigamentLength { kConstant, kFree };

class LigamentConstraint final : public Constraint {
 public:
  LigamentConstraint(std::string name, int body_a, Vec3 s_A, int body_b, Vec3 s_B, double length_m,
                     LigamentLength kind = LigamentLength::kConstant)
      : Constraint(std::move(name), body_a, body_b), s_A_(s_A), s_B_(s_B), length_(length_m), kind_(kind) {}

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
  LigamentLength lengthKind() const { return kind_; }
  bool constrainsMotion() const override { return kind_ == LigamentLength::kConstant; }

 private:
  Vec3 s_A_, s_B_;
  double length_;
  LigamentLength kind_;
};

}  // namespace girdle
