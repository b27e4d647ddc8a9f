// Single-sphere obstacle set (Garner & Pandy 2000).
//
// Geometry. A sphere of radius R = |diameter|/2 centred at the origin of the obstacle
// frame O. A sphere has no axis, so the sign of the diameter has no meaning and is ignored:
// the path always wraps the short way round, in the plane through a, b and the centre.
//
// Method. In that plane, with a at angle 0 and b at angle γ ∈ [0, π] about the centre,
// the tangent points are at α_a = acos(R/|a|) and γ − α_b; the arc angle is
// Δ = γ − α_a − α_b.
//   Δ > 0: wrapped; ℓ = √(|a|²−R²) + RΔ + √(|b|²−R²), an exact geodesic (great circle).
//   Δ ≤ 0: the segment misses the sphere; straight. Lift-off at Δ = 0 is C¹.
// When a, b and the centre are collinear with the centre between them, the plane is not
// defined; the one containing a and O's z axis (or x axis) is used. The length is
// continuous there, but not differentiable (every plane gives the same length).
// An end point with |a| < R is projected radially onto the sphere (kEndPointInside).
//
// Derivative: ∂ℓ/∂a = −t_first, ∂ℓ/∂b = t_last (surface_wrap.hpp).
//
// Units: metres and radians; vectors in the obstacle frame O.
#pragma once

#include "geometry/surface_wrap.hpp"

namespace girdle {

/// Wraps the segment a → b over the sphere of the given radius centred at O.
SurfaceWrap wrapSphere(const Vec3& a, const Vec3& b, double radius);

/// The same for end points on or outside the sphere (|a| < R treated as |a| = R).
SurfaceWrap wrapSphereOutside(const Vec3& a, const Vec3& b, double radius);

/// The other way round the same great circle (the plane through a, b and the centre):
/// wrapped when (2π − γ) − α_a − α_b > 0. Not a single-sphere path; the stub uses it when
/// the short way is barred by the stub's cylinder.
SurfaceWrap wrapSphereLongWay(const Vec3& a, const Vec3& b, double radius);

}  // namespace girdle
