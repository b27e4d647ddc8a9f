// Sphere-capped cylinder ("stub") obstacle set (Garner & Pandy 2000), solved exactly.
//
// Geometry (girdle's reading; the paper prints only a centre, axes and a diameter, see
// reference/quental2012/README.md typo list #9). In the obstacle frame O, with
// R = |diameter|/2:
//   - the cylinder part: x² + y² = R² for z ≤ 0, running from the centre towards −z without
//     end (semi-infinite), its axis the obstacle z axis;
//   - the cap: the hemisphere |p| = R, z ≥ 0, centred at the printed centre.
// The surface is convex and C¹ (the two parts share the tangent plane along the seam circle
// z = 0). Quental's data support this reading: the humeral stubs (INFR read in the humerus
// frame, TMN) have their z axis pointing up the humerus, so the cap is the humeral head and
// the cylinder the shaft; TMN's insertion lies on the cylinder surface below the centre
// (distance from the axis = R to 0.02 mm); DLTs's humeral via point lies above the centre,
// 1.6 mm outside the cap but inside the cylinder's radius, which the opposite reading
// (cylinder towards +z) would make impossible.
//
// Sense: the sign of the diameter sets the sense of the cylinder part exactly as for a
// single cylinder (cylinder_wrap.hpp): + = counter-clockwise about +z seen from +z, going
// from the fixed point before the obstacle to the one after it. The cap has no sense.
//
// Method. Order the two bounding points so that lo has the smaller z.
//   both z ≤ 0: the single cylinder (prescribed sense, 180° rule).
//   both z ≥ 0: the single sphere (the short way), whose arc then stays on the cap.
//   lo below, hi above: candidate geodesics, each exact, of which the valid ones compete
//   and the shortest is taken:
//     cylinder only  (single cylinder, prescribed sense; valid when its last tangent point
//                     has z ≤ 0),
//     cap only       (great circle through lo, hi and the centre, either way round;
//                     valid when both tangent points have z ≥ 0),
//     cylinder + cap: lo → tangent point Q → helix (angle Δ) → seam point W(Δ) → great
//       circle → tangent point T → hi. L(Δ) = ℓ_cyl(lo, W) + ℓ_cap(W, hi) is minimised
//       over Δ ∈ (0, π) (L is not always convex: its slope is sampled at 24 points and
//       every minimum refined by Brent's method) from the root of
//         dL/dΔ = s R (t_cyl − t_cap)·e_φ(W) = 0,
//       the condition that the path crosses the seam without a kink (the unit tangents of
//       the helix and of the great circle coincide at W): a geodesic of the capsule.
//       The helix keeps the prescribed sense. (An open MATLAB implementation of the method
//       retries with the opposite sign when the two wraps do not meet tangentially; girdle
//       does not, because a switch of sense makes the length jump without a status change.)
//   If none is valid: straight, kNoContact if the segment misses the stub, else kWrongSide
//   (also when the prescribed sense cannot be kept: the cylinder + cap minimum runs into
//   Δ = 0 while the cap-only paths would need the cylinder's side: the length jumps there,
//   and the status says so).
// An end point inside the stub is projected onto its nearest surface point (radially onto
// the cylinder for z < 0, onto the cap for z ≥ 0): kEndPointInside.
//
// Derivative. Every candidate is an exact geodesic (the seam point is a minimiser, to
// ~1e-15 rad), so the envelope theorem holds as for the other obstacles:
// ∂ℓ/∂a = −t_first, ∂ℓ/∂b = t_last. (A seam point placed by any rule other than the
// minimiser would break this; tests/test_path_derivatives.cpp checks every contact regime
// against central differences.)
//
// Units: metres and radians; vectors in the obstacle frame O.
#pragma once

#include "geometry/surface_wrap.hpp"

namespace girdle {

/// Wraps the segment a → b over the stub of the given radius (frame O as above).
/// sense: +1 or −1 (the sign of the diameter).
SurfaceWrap wrapStub(const Vec3& a, const Vec3& b, double radius, int sense);

/// True when the segment a → b enters the interior of the stub (distance to the half axis
/// z ≤ 0 smaller than R).
bool segmentEntersStub(const Vec3& a, const Vec3& b, double radius);

}  // namespace girdle
