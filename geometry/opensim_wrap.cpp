#include "geometry/opensim_wrap.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cctype>
#include <cmath>

#include "geometry/wrap_math.hpp"

namespace girdle {

namespace {

constexpr double kTwoPi = 2.0 * wrap::kPi;

// OpenSim's DSIGN: zero counts as positive.
int signOf(double x) { return x >= 0.0 ? 1 : -1; }

// Angle reduced to [0, 2π).
double positiveAngle(double x) {
  x = std::fmod(x, kTwoPi);
  return x < 0.0 ? x + kTwoPi : x;
}

bool constrained(const OsimWrapObject& o) { return o.quadrant_axis >= 0 && o.quadrant_sign != 0; }

// The active-side rule shared by the cylinder and the sphere (opensim_wrap.hpp): the action
// for a segment whose end points are outside, given whether it penetrates the object and
// the point `nearest` of the segment closest to the object's centre line or centre.
OsimWrapAction sideRule(const OsimWrapObject& o, const Vec3& p1, const Vec3& p2, bool penetrates, const Vec3& nearest) {
  if (!constrained(o)) return penetrates ? OsimWrapAction::kMandatory : OsimWrapAction::kNoWrap;
  const int ax = o.quadrant_axis, s = o.quadrant_sign;
  if (signOf(p1[ax]) == s || signOf(p2[ax]) == s) {
    if (penetrates) return OsimWrapAction::kMandatory;
    if (signOf(p1[ax]) != signOf(p2[ax]) && signOf(nearest[ax]) != s) return OsimWrapAction::kWrapped;
    return OsimWrapAction::kNoWrap;
  }
  return OsimWrapAction::kWrapped;  // both ends on the inactive side: round the active side
}

// Of two senses round a circle, the one to use: with a quadrant, the one whose arc midpoint
// (a direction in O, from `midpoint(sense)`) is on the active side, if exactly one is; else
// the shorter arc.
template <class Midpoint>
int chooseSense(const OsimWrapObject& o, const double delta[2], Midpoint&& midpoint) {
  const int shorter = delta[0] <= delta[1] ? 0 : 1;
  if (!constrained(o)) return shorter;
  const bool active0 = signOf(midpoint(0)[o.quadrant_axis]) == o.quadrant_sign;
  const bool active1 = signOf(midpoint(1)[o.quadrant_axis]) == o.quadrant_sign;
  if (active0 != active1) return active0 ? 0 : 1;
  return shorter;
}

OsimSegmentWrap wrapCylinderSegment(const OsimWrapObject& o, const Vec3& p1, const Vec3& p2) {
  OsimSegmentWrap w;
  const double R = o.radius;
  const double d1 = std::hypot(p1.x(), p1.y()), d2 = std::hypot(p2.x(), p2.y());
  if (d1 < R || d2 < R) {
    w.action = OsimWrapAction::kInside;
    return w;
  }
  // The point of the segment's line nearest the axis.
  const Vec3 u = p2 - p1;
  const double uu = u.x() * u.x() + u.y() * u.y();
  const double t = uu > 0.0 ? -(p1.x() * u.x() + p1.y() * u.y()) / uu : -1.0;
  const Vec3 nearest = p1 + t * u;
  const bool penetrates = t > 0.0 && t < 1.0 && std::hypot(nearest.x(), nearest.y()) < R;
  w.action = sideRule(o, p1, p2, penetrates, nearest);
  if (w.action == OsimWrapAction::kNoWrap) return w;

  const double th1 = std::atan2(p1.y(), p1.x()), th2 = std::atan2(p2.y(), p2.x());
  const double a1 = std::acos(R / d1), a2 = std::acos(R / d2);
  double phi1[2], delta[2];
  for (int k = 0; k < 2; ++k) {
    const double s = k == 0 ? 1.0 : -1.0;
    phi1[k] = th1 + s * a1;
    delta[k] = positiveAngle(s * ((th2 - s * a2) - phi1[k]));
  }
  const int k = chooseSense(o, delta, [&](int j) {
    const double mid = phi1[j] + (j == 0 ? 1.0 : -1.0) * 0.5 * delta[j];
    return Vec3(std::cos(mid), std::sin(mid), 0.0);
  });
  const double s = k == 0 ? 1.0 : -1.0, D = delta[k];
  // Unrolled, the tangent lines and the helix are one straight line: z is linear in the
  // planar arc length.
  const double t1 = std::sqrt(d1 * d1 - R * R), t2 = std::sqrt(d2 * d2 - R * R);
  const double planar = t1 + R * D + t2, dz = p2.z() - p1.z();
  const double z1 = p1.z() + dz * t1 / planar, z2 = p1.z() + dz * (t1 + R * D) / planar;
  const double phi2 = phi1[k] + s * D;
  w.r1 = Vec3(R * std::cos(phi1[k]), R * std::sin(phi1[k]), z1);
  w.r2 = Vec3(R * std::cos(phi2), R * std::sin(phi2), z2);
  w.surface_length = std::hypot(R * D, z2 - z1);
  const double half = 0.5 * o.length;
  if (std::abs(z1) > half && std::abs(z2) > half) w = OsimSegmentWrap{};
  return w;
}

OsimSegmentWrap wrapSphereSegment(const OsimWrapObject& o, const Vec3& p1, const Vec3& p2) {
  OsimSegmentWrap w;
  const double R = o.radius;
  const double d1 = p1.norm(), d2 = p2.norm();
  if (d1 < R || d2 < R) {
    w.action = OsimWrapAction::kInside;
    return w;
  }
  const Vec3 u = p2 - p1;
  const double t = u.squaredNorm() > 0.0 ? -p1.dot(u) / u.squaredNorm() : -1.0;
  const Vec3 nearest = p1 + t * u;
  // Only a penetrating segment wraps; a quadrant chooses the side (OpenSim's WrapSphere
  // returns "wrapped" rather than "mandatory" when both ends are on the inactive side).
  if (!(t > 0.0 && t < 1.0 && nearest.norm() < R)) return w;
  const bool inactive_ends = constrained(o) && signOf(p1[o.quadrant_axis]) != o.quadrant_sign &&
                             signOf(p2[o.quadrant_axis]) != o.quadrant_sign;
  w.action = inactive_ends ? OsimWrapAction::kWrapped : OsimWrapAction::kMandatory;

  // The plane of p1, p2 and the centre: e1 towards p1, e2 towards p2's side.
  const Vec3 e1 = p1 / d1;
  Vec3 n = p1.cross(p2);
  if (n.norm() < 1e-12 * d1 * d2) n = e1.cross(std::abs(e1.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX());
  const Vec3 e2 = n.normalized().cross(e1);
  const double gamma = std::atan2(p2.dot(e2), p2.dot(e1));
  const double a1 = std::acos(R / d1), a2 = std::acos(R / d2);
  double phi1[2], delta[2];
  for (int k = 0; k < 2; ++k) {
    const double s = k == 0 ? 1.0 : -1.0;
    phi1[k] = s * a1;
    delta[k] = positiveAngle(s * ((gamma - s * a2) - phi1[k]));
  }
  auto onCircle = [&](double phi) -> Vec3 { return R * (std::cos(phi) * e1 + std::sin(phi) * e2); };
  const int k = chooseSense(o, delta, [&](int j) { return onCircle(phi1[j] + (j == 0 ? 0.5 : -0.5) * delta[j]); });
  w.r1 = onCircle(phi1[k]);
  w.r2 = onCircle(phi1[k] + (k == 0 ? 1.0 : -1.0) * delta[k]);
  w.surface_length = R * delta[k];
  return w;
}

// The surface point of the ellipsoid Σ (x_i/a_i)² = 1 nearest q: x_i = a_i² q_i/(a_i² + τ)
// with τ > −min a_i² the root of Σ (a_i q_i/(a_i² + τ))² = 1, which is decreasing in τ.
Vec3 nearestOnEllipsoid(const Vec3& a, const Vec3& q) {
  auto excess = [&](double tau) {
    double f = -1.0;
    for (int i = 0; i < 3; ++i) f += std::pow(a[i] * q[i] / (a[i] * a[i] + tau), 2);
    return f;
  };
  const double amin2 = std::pow(a.minCoeff(), 2);
  // If q lies in a principal plane the excess may stay negative down to −min a²: the
  // bisection then ends at that edge, which is still a nearest point.
  double lo = -amin2 * (1.0 - 1e-12), hi = 0.0;
  while (excess(hi) > 0.0) hi = 2.0 * hi + amin2;
  for (int it = 0; it < 200 && hi - lo > 1e-16 * amin2; ++it) {
    const double mid = 0.5 * (lo + hi);
    (excess(mid) > 0.0 ? lo : hi) = mid;
  }
  const double tau = 0.5 * (lo + hi);
  Vec3 x;
  for (int i = 0; i < 3; ++i) x[i] = a[i] * a[i] * q[i] / (a[i] * a[i] + tau);
  // Back onto the surface exactly (the bisection leaves a tiny radial error).
  const double r = std::sqrt((x.array() / a.array()).square().sum());
  return r > 0.0 ? Vec3(x / r) : x;
}

OsimSegmentWrap wrapEllipsoidSegment(const OsimWrapObject& o, const Vec3& p1, const Vec3& p2) {
  OsimSegmentWrap w;
  const Vec3& a = o.radii;
  auto implicit = [&](const Vec3& p) { return (p.array() / a.array()).square().sum() - 1.0; };
  if (implicit(p1) < -1e-4 || implicit(p2) < -1e-4) {
    w.action = OsimWrapAction::kInside;
    return w;
  }
  // Penetration: both intersections of the line p1 + l (p2 − p1) strictly inside (0, 1).
  const Vec3 u = p2 - p1;
  const Vec3 f1 = u.array() / a.array(), f2 = p1.array() / a.array();
  const double A = f1.squaredNorm(), B = 2.0 * f1.dot(f2), C = f2.squaredNorm() - 1.0;
  const double disc = B * B - 4.0 * A * C;
  if (A <= 0.0 || disc < 0.0) return w;
  const double l1 = (-B - std::sqrt(disc)) / (2.0 * A), l2 = (-B + std::sqrt(disc)) / (2.0 * A);
  if (!(l1 > 0.0 && l1 < 1.0 && l2 > 0.0 && l2 < 1.0)) return w;
  w.action = OsimWrapAction::kMandatory;

  // c1: the surface point nearest the chord's midpoint, on the active side.
  Vec3 c1 = nearestOnEllipsoid(a, p1 + 0.5 * (l1 + l2) * u);
  if (constrained(o) && signOf(c1[o.quadrant_axis]) != o.quadrant_sign) {
    // Reflected, and drawn towards the plane of symmetry as OpenSim does when the segment
    // is far from parallel to every axis (weight 1 at |cos| ≤ 0.7073, 0 at ≥ 0.9).
    const double mu = u.normalized().cwiseAbs().maxCoeff();
    const double weight = std::clamp(1.0 - (mu - 0.7073) / (0.9 - 0.7073), 0.0, 1.0);
    c1[o.quadrant_axis] = -(1.0 - weight) * c1[o.quadrant_axis];
    c1 = nearestOnEllipsoid(a, c1);
  }

  // The plane of p1, p2 and c1, with in-plane coordinates w: x = p1 + E w.
  const Vec3 e1 = u.normalized();
  Vec3 n = u.cross(c1 - p1);
  if (n.norm() < 1e-14) return OsimSegmentWrap{};
  n.normalize();
  const Vec3 e2 = n.cross(e1);
  Eigen::Matrix<double, 3, 2> E;
  E << e1, e2;
  const Mat3 Dm = a.array().square().inverse().matrix().asDiagonal();
  const Eigen::Matrix2d Bq = E.transpose() * Dm * E;
  const Eigen::Vector2d bq = E.transpose() * Dm * p1;
  const double cq = p1.dot(Dm * p1) - 1.0;
  const Eigen::Vector2d w0 = -Bq.ldlt().solve(bq);
  const double k = w0.dot(Bq * w0) - cq;  // (w − w0)ᵀ B (w − w0) = k on the section
  if (!(k > 0.0)) return OsimSegmentWrap{};
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(Bq);
  const Eigen::Matrix2d Q = eig.eigenvectors();
  const Eigen::Vector2d semi = (k / eig.eigenvalues().array()).sqrt();
  // Coordinates in which the section is the unit circle (tangency is affine-invariant).
  auto toCircle = [&](const Vec3& x) -> Eigen::Vector2d {
    const Eigen::Vector2d y = Q.transpose() * (E.transpose() * (x - p1) - w0);
    return y.array() / semi.array();
  };
  auto fromAngle = [&](double phi) -> Vec3 {
    const Eigen::Vector2d y(semi[0] * std::cos(phi), semi[1] * std::sin(phi));
    return p1 + E * (w0 + Q * y);
  };
  const Eigen::Vector2d z1 = toCircle(p1), z2 = toCircle(p2), zc = toCircle(c1);
  if (z1.norm() <= 1.0 || z2.norm() <= 1.0) return OsimSegmentWrap{};
  const double th1 = std::atan2(z1.y(), z1.x()), th2 = std::atan2(z2.y(), z2.x()), psi = std::atan2(zc.y(), zc.x());
  const double a1 = std::acos(1.0 / z1.norm()), a2 = std::acos(1.0 / z2.norm());
  double phi1[2], delta[2];
  bool through_c1[2];
  for (int j = 0; j < 2; ++j) {
    const double s = j == 0 ? 1.0 : -1.0;
    phi1[j] = th1 + s * a1;
    delta[j] = positiveAngle(s * ((th2 - s * a2) - phi1[j]));
    through_c1[j] = positiveAngle(s * (psi - phi1[j])) <= delta[j];
  }
  const int j = through_c1[0] != through_c1[1] ? (through_c1[0] ? 0 : 1) : (delta[0] <= delta[1] ? 0 : 1);
  const double s = j == 0 ? 1.0 : -1.0;
  w.r1 = fromAngle(phi1[j]);
  w.r2 = fromAngle(phi1[j] + s * delta[j]);
  // Arc length of the section: composite Simpson over the arc (smooth integrand).
  const int panels = 64;
  const double h = delta[j] / panels;
  auto speed = [&](double phi) { return std::hypot(semi[0] * std::sin(phi), semi[1] * std::cos(phi)); };
  double sum = speed(phi1[j]) + speed(phi1[j] + s * delta[j]);
  for (int i = 1; i < panels; ++i) sum += (i % 2 ? 4.0 : 2.0) * speed(phi1[j] + s * i * h);
  w.surface_length = sum * h / 3.0;
  return w;
}

}  // namespace

bool parseOsimQuadrant(const std::string& text, int& axis, int& sign) {
  std::string t;
  for (char c : text)
    if (!std::isspace(static_cast<unsigned char>(c)))
      t.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
  if (t == "all" || t.empty()) {
    axis = -1;
    sign = 0;
    return true;
  }
  sign = 1;
  if (t.front() == '+' || t.front() == '-') {
    sign = t.front() == '-' ? -1 : 1;
    t.erase(t.begin());
  }
  if (t.size() != 1 || t[0] < 'x' || t[0] > 'z') return false;
  axis = t[0] - 'x';
  return true;
}

OsimSegmentWrap wrapOsimSegment(const OsimWrapObject& object, const Vec3& p1, const Vec3& p2) {
  switch (object.shape) {
    case OsimWrapShape::kCylinder: return wrapCylinderSegment(object, p1, p2);
    case OsimWrapShape::kSphere: return wrapSphereSegment(object, p1, p2);
    case OsimWrapShape::kEllipsoid: return wrapEllipsoidSegment(object, p1, p2);
  }
  return {};
}

const char* osimWrapTypeName(OsimWrapShape shape) {
  switch (shape) {
    case OsimWrapShape::kCylinder: return "WrapCylinder";
    case OsimWrapShape::kSphere: return "WrapSphere";
    case OsimWrapShape::kEllipsoid: return "WrapEllipsoid";
  }
  return "wrap object";
}

}  // namespace girdle
