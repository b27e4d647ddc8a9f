#include "geometry/surface_wrap.hpp"

#include "geometry/wrap_math.hpp"

namespace girdle {

SurfaceWrap straightWrap(const Vec3& a, const Vec3& b, ObstacleStatus status) {
  SurfaceWrap w;
  w.status = status;
  const Vec3 d = b - a;
  w.length = d.norm();
  const Vec3 u = wrap::unitOrZero(d);
  w.grad_a = -u;
  w.grad_b = u;
  return w;
}

}  // namespace girdle
