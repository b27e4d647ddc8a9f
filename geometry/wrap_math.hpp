// Small shared pieces of the wrapping solvers: angle reduction, safe unit vectors, and the
// nearest-surface-point projection used when a bounding point lies inside an obstacle.
//
// Inside points. A point a inside a cylinder (distance d < R from the axis) is projected
// radially, a′ = (R/d)(a_x, a_y) + a_z e_z, with depth R − d and Jacobian
//     J = (R/d)(I − n nᵀ − e_z e_zᵀ) + e_z e_zᵀ      (n = radial unit vector);
// inside a sphere (|a| < R), a′ = R a/|a|, depth R − |a|, J = (R/|a|)(I − n nᵀ).
// The length is then |a − a′| + ℓ(a′, b), continuous across the surface; see surface_wrap.hpp
// for its derivative. On the axis (d = 0) the projection direction is not defined: the
// x axis is used and d is floored at 1e-12 R, so the result is finite (but the derivative is
// meaningless there, as the length is not differentiable).
//
// Frames: obstacle frame, lengths in metres.
#pragma once

#include <algorithm>
#include <cmath>

#include "geometry/surface_wrap.hpp"

namespace girdle::wrap {

inline constexpr double kPi = 3.14159265358979323846;

/// x reduced to (−π, π].
inline double angleToPi(double x) {
  x = std::remainder(x, 2.0 * kPi);  // [−π, π]
  return x <= -kPi ? x + 2.0 * kPi : x;
}

/// v/|v|, or zero when |v| is (numerically) zero.
inline Vec3 unitOrZero(const Vec3& v) {
  const double n = v.norm();
  return n > 1e-300 ? Vec3(v / n) : Vec3::Zero();
}

/// e_θ = (−sin θ, cos θ, 0): the direction of increasing angle about z.
inline Vec3 azimuthal(double theta) { return {-std::sin(theta), std::cos(theta), 0.0}; }
inline Vec3 radialPoint(double radius, double theta, double z) {
  return {radius * std::cos(theta), radius * std::sin(theta), z};
}

/// Tangent length t = √(d² − R²) and tangent angle α = atan2(t, R) from a point at
/// distance d from the centre (sphere) or axis (cylinder). A point within ~1e-12 R of the
/// surface is taken as on it (t = α = 0): otherwise rounding in d² − R² would give
/// α ≈ √(2·1e-16) noise (the square root amplifies it), while the length changes only by
/// O(δ^{3/2}) when a point a distance δ off the surface is treated as on it.
inline void tangentFrom(double d, double radius, double* t, double* alpha) {
  const double e = d * d - radius * radius;
  if (e <= 1e-12 * radius * radius) {
    *t = 0.0;
    *alpha = 0.0;
    return;
  }
  *t = std::sqrt(e);
  *alpha = std::atan2(*t, radius);
}

/// An end point moved onto the obstacle surface when it lies inside.
struct EndProjection {
  bool inside = false;
  Vec3 point = Vec3::Zero();         // a′ (= a when outside)
  double depth = 0.0;                // |a − a′|
  Vec3 normal = Vec3::Zero();        // outward unit normal at a′
  Mat3 jacobian = Mat3::Identity();  // ∂a′/∂a
};

EndProjection projectOntoCylinder(const Vec3& a, double radius);
EndProjection projectOntoSphere(const Vec3& a, double radius);

/// Turns the wrap of (a′, b′) into the wrap of (a, b): adds the depths to the length,
/// maps the gradients (∂ℓ/∂a = Jᵀ ∂ℓ/∂a′ − n) and sets kEndPointInside if either end moved.
void applyEndProjections(SurfaceWrap& w, const EndProjection& pa, const EndProjection& pb);

/// A root of f in [x0, x1] where f(x0), f(x1) have opposite signs (Brent's method:
/// bisection safeguarding secant and inverse quadratic steps). Stops when the bracket is
/// narrower than tol or f vanishes; counts the evaluations in *evaluations.
template <class F>
double brentRoot(F&& f, double x0, double x1, double f0, double f1, double tol, int max_evaluations, int* evaluations) {
  double a = x0, b = x1, fa = f0, fb = f1;
  double c = a, fc = fa, d = b - a, e = d;
  int n = 0;
  for (; n < max_evaluations; ++n) {
    if ((fb > 0.0) == (fc > 0.0)) {
      c = a;
      fc = fa;
      d = e = b - a;
    }
    if (std::abs(fc) < std::abs(fb)) {
      a = b;
      b = c;
      c = a;
      fa = fb;
      fb = fc;
      fc = fa;
    }
    const double tol1 = 2.0 * 2.2e-16 * std::abs(b) + 0.5 * tol;
    const double xm = 0.5 * (c - b);
    if (std::abs(xm) <= tol1 || fb == 0.0) break;
    if (std::abs(e) >= tol1 && std::abs(fa) > std::abs(fb)) {
      double p, q, r;
      const double s = fb / fa;
      if (a == c) {
        p = 2.0 * xm * s;
        q = 1.0 - s;
      } else {
        q = fa / fc;
        r = fb / fc;
        p = s * (2.0 * xm * q * (q - r) - (b - a) * (r - 1.0));
        q = (q - 1.0) * (r - 1.0) * (s - 1.0);
      }
      if (p > 0.0) q = -q;
      p = std::abs(p);
      if (2.0 * p < std::min(3.0 * xm * q - std::abs(tol1 * q), std::abs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = xm;
        e = d;
      }
    } else {
      d = xm;
      e = d;
    }
    a = b;
    fa = fb;
    b += std::abs(d) > tol1 ? d : (xm > 0.0 ? tol1 : -tol1);
    fb = f(b);
  }
  if (evaluations) *evaluations = n;
  return b;
}

}  // namespace girdle::wrap
