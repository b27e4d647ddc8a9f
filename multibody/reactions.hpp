// Reaction wrenches of the constraints, from their multipliers.
//
// Convention (docs/conventions.md): constraint k with multipliers λ_k applies to body X the
// generalised force −Φ_{v,kX}ᵀ λ_k, a force F (global frame) and a moment about X's
// origin (body frame). It is reported as the wrench at the constraint's reaction point P
// (joint centre or contact point): force F and moment M_P = M_O − (P − r_X) × F, both
// global, and can be re-expressed in any frame. The wrench on the other body of the joint
// is equal and opposite at P (action and reaction), which the tests check.
#pragma once

#include <Eigen/Core>

#include "multibody/model.hpp"
#include "multibody/workspace.hpp"

namespace girdle {

struct ReactionWrench {
  Vec3 force_G = Vec3::Zero();   // N
  Vec3 moment_G = Vec3::Zero();  // N m, about point_G
  Vec3 point_G = Vec3::Zero();   // m

  /// The same wrench with its vectors expressed in frame F (rotation only; the point is
  /// measured from F's origin in F's axes).
  ReactionWrench expressedIn(const BodyFrame& F) const;
  /// The same wrench with its moment taken about another point.
  ReactionWrench about(const Vec3& point_G) const;
};

/// Wrench that constraint k applies to `body` (one of its two bodies; kGround for the
/// ground side). Requires constraintJacobian at the current positions.
ReactionWrench reactionOnBody(const Model& model, const Workspace& ws, int constraint, int body,
                              const Eigen::VectorXd& multipliers);

}  // namespace girdle
