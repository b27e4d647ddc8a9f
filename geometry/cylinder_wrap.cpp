#include "geometry/cylinder_wrap.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/wrap_math.hpp"

namespace girdle {

namespace {

// Classifies a straight (unwrapped) segment, i.e. one whose prescribed-sense wrap angle
// Δ ∈ (−π, 0]. It is kWrongSide when it crosses the circle (projected), or when the axis
// lies on the side of the line a → b that the sense forbids (right of it for
// counter-clockwise travel); kNoContact otherwise. Where Δ → ±π (the half-turn jump) the axis
// is always on the forbidden side: for a wrap of exactly half a turn,
//     ((b − a) × (−a))·z = −s R (t_a + t_b),
// so the jump is always reported. At lift-off (Δ → 0⁻) the segment is tangent on the allowed
// side: kNoContact, and the transition to kWrapped is C¹.
ObstacleStatus classifyStraight(const Vec3& a, const Vec3& b, double radius, int sense) {
  const double ax = a.x(), ay = a.y();
  const double dx = b.x() - ax, dy = b.y() - ay;
  const double dd = dx * dx + dy * dy;
  if (dd <= 0.0) return ObstacleStatus::kNoContact;
  const double tau = std::clamp(-(ax * dx + ay * dy) / dd, 0.0, 1.0);
  const double cx = ax + tau * dx, cy = ay + tau * dy;
  if (cx * cx + cy * cy < radius * radius) return ObstacleStatus::kWrongSide;
  // Axis on the left of the directed line ⇔ counter-clockwise travel about it.
  const double side = dx * (-ay) - dy * (-ax);
  return sense * side >= 0.0 ? ObstacleStatus::kNoContact : ObstacleStatus::kWrongSide;
}

}  // namespace

SurfaceWrap wrapCylinderOutside(const Vec3& a, const Vec3& b, double radius, int sense) {
  const double s = sense >= 0 ? 1.0 : -1.0;
  const double R = radius;
  const double da = std::hypot(a.x(), a.y()), db = std::hypot(b.x(), b.y());
  double ta, tb, alpha_a, alpha_b;
  wrap::tangentFrom(da, R, &ta, &alpha_a);
  wrap::tangentFrom(db, R, &tb, &alpha_b);
  const double theta_q = std::atan2(a.y(), a.x()) + s * alpha_a;
  const double theta_t = std::atan2(b.y(), b.x()) - s * alpha_b;
  const double delta = wrap::angleToPi(s * (theta_t - theta_q));

  if (!(delta > 0.0 && delta < wrap::kPi)) {
    SurfaceWrap w = straightWrap(a, b, classifyStraight(a, b, R, sense));
    w.wrap_angle = 0.0;
    return w;
  }

  SurfaceWrap w;
  w.status = ObstacleStatus::kWrapped;
  w.contact = true;
  w.wrap_angle = delta;
  const double arc = R * delta;
  const double l_xy = ta + arc + tb;  // > 0 since delta > 0
  const double dz = b.z() - a.z();
  w.length = std::hypot(l_xy, dz);
  w.surface_length = w.length * arc / l_xy;
  w.first = wrap::radialPoint(R, theta_q, a.z() + dz * ta / l_xy);
  w.last = wrap::radialPoint(R, theta_t, a.z() + dz * (ta + arc) / l_xy);
  const Vec3 ez(0.0, 0.0, 1.0);
  w.t_first = (l_xy * s * wrap::azimuthal(theta_q) + dz * ez) / w.length;
  w.t_last = (l_xy * s * wrap::azimuthal(theta_t) + dz * ez) / w.length;
  w.grad_a = -w.t_first;
  w.grad_b = w.t_last;
  return w;
}

SurfaceWrap wrapCylinder(const Vec3& a, const Vec3& b, double radius, int sense) {
  const wrap::EndProjection pa = wrap::projectOntoCylinder(a, radius);
  const wrap::EndProjection pb = wrap::projectOntoCylinder(b, radius);
  SurfaceWrap w = wrapCylinderOutside(pa.point, pb.point, radius, sense);
  wrap::applyEndProjections(w, pa, pb);
  return w;
}

}  // namespace girdle
