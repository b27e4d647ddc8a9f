// The result of wrapping one straight segment a → b over one obstacle, in the obstacle's
// frame O (origin at the obstacle centre, z = the cylinder/stub axis), and the derivative
// rule that every obstacle shares.
//
// Theory (Garner & Pandy 2000; the envelope theorem). The obstacle set replaces the straight
// segment a → b by the shortest path from a to b that stays outside the obstacle (for a
// cylinder: the shortest among those going round in the prescribed sense):
//     a → first contact point (straight, tangent to the surface)
//       → surface geodesic (great circle, helix, or helix then great circle)
//       → last contact point → b (straight, tangent).
// Its length ℓ(a, b) depends only on a and b written in O. Because the path is the exact
// minimiser over the contact points, the derivative of ℓ with respect to an end point is
// the unit tangent of the path there (pointing away from the path for a, along it for b):
//     ∂ℓ/∂a = −t_first,   ∂ℓ/∂b = +t_last,
// i.e. in the body-fixed picture δℓ = u₁·(δQ − δa) + u₂·(δb − δT) with the contact points Q,
// T held fixed on the obstacle's body. When an end point lies inside the obstacle, it is
// replaced by its nearest surface point a′ = π(a) and ℓ = |a − a′| + ℓ(a′, b); then
//     ∂ℓ/∂a = −n + Jᵀ (∂ℓ/∂a′),   J = ∂π/∂a, n the outward normal at a′,
// which the solvers return in grad_a / grad_b as well.
//
// Units: metres. Frames: everything in this struct is in the obstacle frame O.
#pragma once

#include "geometry/obstacle_status.hpp"
#include "multibody/euler_parameters.hpp"

namespace girdle {

struct SurfaceWrap {
  ObstacleStatus status = ObstacleStatus::kNoContact;
  double length = 0.0;          // a → b, straight parts and surface part (m)
  double surface_length = 0.0;  // the part on the surface (m)
  bool contact = false;         // the path touches the surface: first/last (and seam) are set
  Vec3 first = Vec3::Zero();    // first contact point (nearest a), O frame
  Vec3 last = Vec3::Zero();     // last contact point (nearest b), O frame
  bool has_seam = false;        // stub: the path crosses from the cylinder to the cap here
  Vec3 seam = Vec3::Zero();
  Vec3 grad_a = Vec3::Zero();   // ∂length/∂a (O frame, dimensionless)
  Vec3 grad_b = Vec3::Zero();   // ∂length/∂b
  Vec3 t_first = Vec3::Zero();  // unit tangent of the path at the first contact point
  Vec3 t_last = Vec3::Zero();   // unit tangent at the last contact point
  double wrap_angle = 0.0;      // cylinder: angle swept about the axis; sphere: arc angle (rad)
  StubContact stub_contact = StubContact::kNone;
  int iterations = 0;  // iterative solves (stub, double cylinder) only
};

/// The straight segment a → b as a SurfaceWrap with the given status (no contact points).
SurfaceWrap straightWrap(const Vec3& a, const Vec3& b, ObstacleStatus status);

}  // namespace girdle
