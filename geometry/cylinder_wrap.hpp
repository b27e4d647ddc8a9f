// Single-cylinder obstacle set (Garner & Pandy 2000, appendix on the single cylinder).
//
// Geometry. An infinitely long circular cylinder of radius R whose axis is the z axis of the
// obstacle frame O (origin = the printed centre). Radius = |diameter|/2.
//
// Sense (the sign of the printed diameter). sense = +1 (positive diameter): going from a
// (the fixed point before the obstacle) to b (the one after it), the path turns about +z
// counter-clockwise as seen from +z looking down, i.e. right-handed about +z; its angular
// momentum about the axis points along +z. sense = −1: clockwise. This is OpenSim's
// "righthand"/"lefthand" wrapDirection and the sign of the radius in Garner & Pandy.
//
// Method. Project a and b on the x–y plane (distances d_a, d_b from the axis). The
// tangent point from a in the prescribed sense is at angle θ_a + s·acos(R/d_a), the one
// to b at θ_b − s·acos(R/d_b); the wrap angle Δ is the angle from the first to the second,
// measured in the prescribed sense and reduced to (−π, π].
//   0 < Δ < π: wrapped. The shortest path unrolls into a straight line, so with the
//     planar length ℓ_xy = √(d_a²−R²) + RΔ + √(d_b²−R²) the full 3-D length is
//     ℓ = √(ℓ_xy² + (b_z − a_z)²) (the helical rise is included), and z varies linearly with
//     the planar arc length along the path, which places the tangent points.
//   Δ ≤ 0 with the segment clearing the cylinder on the allowed side: no contact, straight.
//     At Δ = 0 the path is tangent to the cylinder: lift-off is C¹.
//   otherwise (the segment crosses the cylinder or passes it on the wrong side, and the
//     prescribed-sense wrap would exceed half a turn): kWrongSide, straight (the 180° rule).
// An end point with d < R is projected radially onto the surface (kEndPointInside).
//
// Derivative: the wrap is the exact shortest path, so ∂ℓ/∂a = −t_first, ∂ℓ/∂b = t_last
// (surface_wrap.hpp).
//
// Units: metres and radians; all vectors in the obstacle frame O.
#pragma once

#include "geometry/surface_wrap.hpp"

namespace girdle {

/// Wraps the segment a → b over the cylinder of the given radius about O's z axis.
/// sense: +1 or −1 (the sign of the diameter).
SurfaceWrap wrapCylinder(const Vec3& a, const Vec3& b, double radius, int sense);

/// The same for end points on or outside the cylinder (no projection; d < R is treated as
/// d = R). Used by the stub and double-cylinder solvers.
SurfaceWrap wrapCylinderOutside(const Vec3& a, const Vec3& b, double radius, int sense);

}  // namespace girdle
