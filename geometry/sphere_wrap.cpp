#include "geometry/sphere_wrap.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/wrap_math.hpp"

namespace girdle {

namespace {

SurfaceWrap sphereArc(const Vec3& a, const Vec3& b, double radius, bool long_way) {
  const double R = radius;
  const double na = a.norm(), nb = b.norm();
  if (na <= 0.0 || nb <= 0.0) return straightWrap(a, b, ObstacleStatus::kNoContact);
  const Vec3 e1 = a / na;
  Vec3 normal = a.cross(b);
  const double sin_scale = normal.norm();
  if (sin_scale <= 1e-14 * na * nb) {
    // Collinear with the centre. Same side: a radial segment, which cannot touch the sphere
    // from outside. Opposite sides: any plane through the line will do; pick one.
    if (a.dot(b) >= 0.0 || long_way) return straightWrap(a, b, ObstacleStatus::kNoContact);
    normal = e1.cross(Vec3::UnitZ());
    if (normal.norm() < 0.5) normal = e1.cross(Vec3::UnitX());
  }
  // e2 points from a towards b the way the path goes round: the short way (γ ∈ [0, π]) or
  // the long way (γ ∈ [π, 2π]).
  const Vec3 e3 = long_way ? Vec3(-normal.normalized()) : Vec3(normal.normalized());
  const Vec3 e2 = e3.cross(e1);
  double gamma = std::atan2(b.dot(e2), b.dot(e1));
  if (long_way) gamma += 2.0 * wrap::kPi;  // atan2 gives (−π, 0] here
  double ta, tb, alpha_a, alpha_b;
  wrap::tangentFrom(na, R, &ta, &alpha_a);
  wrap::tangentFrom(nb, R, &tb, &alpha_b);
  const double delta = gamma - alpha_a - alpha_b;
  if (!(delta > 0.0)) return straightWrap(a, b, ObstacleStatus::kNoContact);

  SurfaceWrap w;
  w.status = ObstacleStatus::kWrapped;
  w.contact = true;
  w.wrap_angle = delta;
  w.surface_length = R * delta;
  w.length = ta + w.surface_length + tb;
  const double phi_q = alpha_a, phi_t = gamma - alpha_b;
  w.first = R * (std::cos(phi_q) * e1 + std::sin(phi_q) * e2);
  w.last = R * (std::cos(phi_t) * e1 + std::sin(phi_t) * e2);
  w.t_first = -std::sin(phi_q) * e1 + std::cos(phi_q) * e2;
  w.t_last = -std::sin(phi_t) * e1 + std::cos(phi_t) * e2;
  w.grad_a = -w.t_first;
  w.grad_b = w.t_last;
  return w;
}

}  // namespace

SurfaceWrap wrapSphereOutside(const Vec3& a, const Vec3& b, double radius) { return sphereArc(a, b, radius, false); }

SurfaceWrap wrapSphereLongWay(const Vec3& a, const Vec3& b, double radius) { return sphereArc(a, b, radius, true); }

SurfaceWrap wrapSphere(const Vec3& a, const Vec3& b, double radius) {
  const wrap::EndProjection pa = wrap::projectOntoSphere(a, radius);
  const wrap::EndProjection pb = wrap::projectOntoSphere(b, radius);
  SurfaceWrap w = wrapSphereOutside(pa.point, pb.point, radius);
  wrap::applyEndProjections(w, pa, pb);
  return w;
}

}  // namespace girdle
