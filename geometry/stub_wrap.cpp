#include "geometry/stub_wrap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/cylinder_wrap.hpp"
#include "geometry/sphere_wrap.hpp"
#include "geometry/wrap_math.hpp"

namespace girdle {

namespace {

// Minimum over τ ∈ [t0, t1] of |p0 + τ d|² restricted to the components in `mask`.
double minSquared(const Vec3& p0, const Vec3& d, double t0, double t1, bool with_z) {
  const Vec3 m = with_z ? Vec3(1, 1, 1) : Vec3(1, 1, 0);
  const Vec3 pm = p0.cwiseProduct(m), dm = d.cwiseProduct(m);
  const double dd = dm.squaredNorm();
  double t = dd > 0.0 ? -pm.dot(dm) / dd : t0;
  t = std::clamp(t, t0, t1);
  return (pm + t * dm).squaredNorm();
}

wrap::EndProjection projectOntoStub(const Vec3& a, double radius) {
  return a.z() >= 0.0 ? wrap::projectOntoSphere(a, radius) : wrap::projectOntoCylinder(a, radius);
}

// The cylinder-then-cap geodesic from lo (z < 0, on or outside the cylinder) to hi (z > 0,
// on or outside the cap): the shortest interior minimiser of L(Δ) over the helix angle
// Δ ∈ (0, π). Returns false when there is none.
bool cylinderThenCap(const Vec3& lo, const Vec3& hi, double R, double s, SurfaceWrap& out) {
  const double d_lo = std::hypot(lo.x(), lo.y());
  double t_lo, alpha_lo;
  wrap::tangentFrom(d_lo, R, &t_lo, &alpha_lo);
  const double theta_q = std::atan2(lo.y(), lo.x()) + s * alpha_lo;
  const double n_hi = hi.norm();
  double t_hi, beta;
  wrap::tangentFrom(n_hi, R, &t_hi, &beta);
  const double rise = -lo.z();  // > 0

  struct Eval {
    double length, slope;
    bool visible;
    double phi, gamma;
    Vec3 w, e1, e2;
  };
  auto eval = [&](double delta) {
    Eval e;
    e.phi = theta_q + s * delta;
    e.w = wrap::radialPoint(R, e.phi, 0.0);
    const Vec3 e_phi = wrap::azimuthal(e.phi);
    const double l_xy = t_lo + R * delta;
    const double l_cyl = std::hypot(l_xy, rise);
    e.e1 = e.w / R;
    const double hw = hi.dot(e.e1);
    const Vec3 perp = hi - hw * e.e1;  // z component = hi.z > 0, so never zero
    e.e2 = perp.normalized();
    e.visible = hw >= R;
    double l_cap;
    Vec3 t_cap;
    if (e.visible) {
      l_cap = (hi - e.w).norm();
      t_cap = (hi - e.w) / l_cap;
      e.gamma = 0.0;
    } else {
      e.gamma = std::atan2(perp.norm(), hw);
      l_cap = R * (e.gamma - beta) + t_hi;
      t_cap = e.e2;
    }
    e.length = l_cyl + l_cap;
    e.slope = R * (l_xy / l_cyl - s * t_cap.dot(e_phi));
    return e;
  };

  // L(Δ) need not be convex: sample its slope on [0, π], refine every − → + change (a
  // minimum) by Brent's method and keep the shortest valid one.
  constexpr int kSamples = 24;
  double best_delta = -1.0, best_length = std::numeric_limits<double>::infinity();
  int evaluations = kSamples + 1;
  Eval prev = eval(0.0);
  for (int i = 1; i <= kSamples; ++i) {
    const double x1 = wrap::kPi * i / kSamples, x0 = wrap::kPi * (i - 1) / kSamples;
    const Eval next = eval(x1);
    if (prev.slope < 0.0 && next.slope >= 0.0) {
      int n = 0;
      const double root = next.slope == 0.0 ? x1
                                            : wrap::brentRoot([&](double x) { return eval(x).slope; }, x0, x1,
                                                              prev.slope, next.slope, 1e-15, 200, &n);
      evaluations += n;
      const Eval e = eval(root);
      if (!e.visible && root > 0.0 && root < wrap::kPi && e.length < best_length) {
        best_length = e.length;
        best_delta = root;
      }
    }
    prev = next;
  }
  if (best_delta < 0.0) return false;
  const double delta = best_delta;
  const Eval e = eval(delta);

  const double l_xy = t_lo + R * delta;
  const double l_cyl = std::hypot(l_xy, rise);
  out = SurfaceWrap{};
  out.status = ObstacleStatus::kWrapped;
  out.contact = true;
  out.stub_contact = StubContact::kCylinderAndCap;
  out.iterations = evaluations;
  out.wrap_angle = delta;
  out.length = e.length;
  const double arc_cap = e.gamma - beta;
  out.surface_length = l_cyl * R * delta / l_xy + R * arc_cap;
  out.first = wrap::radialPoint(R, theta_q, lo.z() + rise * t_lo / l_xy);
  out.t_first = (l_xy * s * wrap::azimuthal(theta_q) + rise * Vec3::UnitZ()) / l_cyl;
  out.has_seam = true;
  out.seam = e.w;
  out.last = R * (std::cos(arc_cap) * e.e1 + std::sin(arc_cap) * e.e2);
  out.t_last = -std::sin(arc_cap) * e.e1 + std::cos(arc_cap) * e.e2;
  out.grad_a = -out.t_first;
  out.grad_b = out.t_last;
  return true;
}

// The stub wrap for end points on or outside the stub, lo.z <= hi.z, sense for lo → hi.
SurfaceWrap stubOrdered(const Vec3& lo, const Vec3& hi, double R, double s) {
  if (hi.z() <= 0.0) {
    SurfaceWrap w = wrapCylinderOutside(lo, hi, R, static_cast<int>(s));
    w.stub_contact = w.contact ? StubContact::kCylinder : StubContact::kNone;
    return w;
  }
  if (lo.z() >= 0.0) {
    SurfaceWrap w = wrapSphereOutside(lo, hi, R);
    w.stub_contact = w.contact ? StubContact::kCap : StubContact::kNone;
    return w;
  }
  const double tol = 1e-9 * R;
  SurfaceWrap best;
  best.length = std::numeric_limits<double>::infinity();
  bool found = false;
  ObstacleStatus cylinder_status = ObstacleStatus::kNoContact;
  auto consider = [&](const SurfaceWrap& w) {
    if (w.length < best.length) {
      best = w;
      found = true;
    }
  };
  if (std::hypot(hi.x(), hi.y()) >= R) {
    SurfaceWrap c = wrapCylinderOutside(lo, hi, R, static_cast<int>(s));
    cylinder_status = c.status;
    if (c.contact && c.last.z() <= tol) {
      c.stub_contact = StubContact::kCylinder;
      consider(c);
    }
  }
  // The cap, either way round the great circle through lo and hi (the short way may be
  // barred by the cylinder; the long way is then the continuation of cylinder + cap when
  // the helix shrinks to nothing). Valid when the arc stays on the cap.
  for (bool long_way : {false, true}) {
    SurfaceWrap c = long_way ? wrapSphereLongWay(lo, hi, R) : wrapSphereOutside(lo, hi, R);
    if (c.contact && c.wrap_angle < wrap::kPi && c.first.z() >= -tol && c.last.z() >= -tol) {
      c.stub_contact = StubContact::kCap;
      consider(c);
    }
  }
  {
    SurfaceWrap c;
    if (cylinderThenCap(lo, hi, R, s, c)) consider(c);
  }
  if (found) return best;
  // Straight. Wrong side when it crosses the stub, or when the cylinder part is passed on the
  // side the sense forbids (the closest approach to the axis lies below the seam).
  bool wrong = segmentEntersStub(lo, hi, R);
  if (!wrong && cylinder_status == ObstacleStatus::kWrongSide) {
    const Vec3 d = hi - lo;
    const double dd = d.x() * d.x() + d.y() * d.y();
    const double tau = dd > 0.0 ? std::clamp(-(lo.x() * d.x() + lo.y() * d.y()) / dd, 0.0, 1.0) : 0.0;
    wrong = lo.z() + tau * d.z() <= 0.0;
  }
  return straightWrap(lo, hi, wrong ? ObstacleStatus::kWrongSide : ObstacleStatus::kNoContact);
}

}  // namespace

bool segmentEntersStub(const Vec3& a, const Vec3& b, double radius) {
  const Vec3 d = b - a;
  double best = std::numeric_limits<double>::infinity();
  // Split [0, 1] where z changes sign: below the seam the distance is to the axis, above it
  // to the centre.
  double t_split = std::numeric_limits<double>::quiet_NaN();
  if (d.z() != 0.0) t_split = -a.z() / d.z();
  auto part = [&](double t0, double t1) {
    if (t1 < t0) return;
    const double zm = a.z() + 0.5 * (t0 + t1) * d.z();
    best = std::min(best, minSquared(a, d, t0, t1, zm >= 0.0));
  };
  if (t_split > 0.0 && t_split < 1.0) {
    part(0.0, t_split);
    part(t_split, 1.0);
  } else {
    part(0.0, 1.0);
  }
  return best < radius * radius * (1.0 - 1e-12);
}

SurfaceWrap wrapStub(const Vec3& a, const Vec3& b, double radius, int sense) {
  const double s = sense >= 0 ? 1.0 : -1.0;
  const wrap::EndProjection pa = projectOntoStub(a, radius);
  const wrap::EndProjection pb = projectOntoStub(b, radius);
  SurfaceWrap w;
  if (pa.point.z() <= pb.point.z()) {
    w = stubOrdered(pa.point, pb.point, radius, s);
  } else {
    // Travel reversed: the sense flips, and the result is turned back.
    const SurfaceWrap r = stubOrdered(pb.point, pa.point, radius, -s);
    w = r;
    w.first = r.last;
    w.last = r.first;
    w.t_first = -r.t_last;
    w.t_last = -r.t_first;
    w.grad_a = r.grad_b;
    w.grad_b = r.grad_a;
  }
  wrap::applyEndProjections(w, pa, pb);
  return w;
}

}  // namespace girdle
