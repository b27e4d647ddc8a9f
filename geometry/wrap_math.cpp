#include "geometry/wrap_math.hpp"

#include <algorithm>

namespace girdle {

namespace wrap {

EndProjection projectOntoCylinder(const Vec3& a, double radius) {
  EndProjection p;
  p.point = a;
  const double d = std::hypot(a.x(), a.y());
  if (d >= radius) return p;
  p.inside = true;
  const double d_safe = std::max(d, 1e-12 * radius);
  const Vec3 n = d > 1e-12 * radius ? Vec3(a.x() / d, a.y() / d, 0.0) : Vec3(1.0, 0.0, 0.0);
  p.normal = n;
  p.point = Vec3(radius * n.x(), radius * n.y(), a.z());
  p.depth = radius - d;
  const Vec3 ez(0.0, 0.0, 1.0);
  p.jacobian = (radius / d_safe) * (Mat3::Identity() - n * n.transpose() - ez * ez.transpose()) + ez * ez.transpose();
  return p;
}

EndProjection projectOntoSphere(const Vec3& a, double radius) {
  EndProjection p;
  p.point = a;
  const double d = a.norm();
  if (d >= radius) return p;
  p.inside = true;
  const double d_safe = std::max(d, 1e-12 * radius);
  const Vec3 n = d > 1e-12 * radius ? Vec3(a / d) : Vec3(1.0, 0.0, 0.0);
  p.normal = n;
  p.point = radius * n;
  p.depth = radius - d;
  p.jacobian = (radius / d_safe) * (Mat3::Identity() - n * n.transpose());
  return p;
}

void applyEndProjections(SurfaceWrap& w, const EndProjection& pa, const EndProjection& pb) {
  if (pa.inside) {
    w.length += pa.depth;
    w.grad_a = pa.jacobian.transpose() * w.grad_a - pa.normal;
  }
  if (pb.inside) {
    w.length += pb.depth;
    w.grad_b = pb.jacobian.transpose() * w.grad_b - pb.normal;
  }
  if (pa.inside || pb.inside) {
    w.status = ObstacleStatus::kEndPointInside;
    // The path runs from a to a′ (radially) and then on: a′ is a contact point. When the
    // wrap of (a′, b′) is straight, the only contact points are the projected ends.
    if (!w.contact) {
      w.contact = true;
      w.first = pa.inside ? pa.point : pb.point;
      w.last = pb.inside ? pb.point : pa.point;
      const Vec3 u = wrap::unitOrZero(w.last - w.first);
      w.t_first = w.t_last = u;
    }
  }
}

}  // namespace wrap
}  // namespace girdle
