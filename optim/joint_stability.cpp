#include "optim/joint_stability.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace girdle {

namespace {
constexpr double kStep = std::numbers::pi / 4.0;  // 45°

Eigen::Vector2d vertex(const std::array<double, 8>& r, int d) {
  const double th = kStep * d;
  return r[d % 8] * Eigen::Vector2d(std::cos(th), std::sin(th));
}
}  // namespace

GlenoidFrame GlenoidFrame::orthonormalised() const {
  if (!normal_G.allFinite() || normal_G.norm() <= 0.0)
    throw std::invalid_argument("glenoid frame: the normal must be finite and non-zero");
  if (sense != 1 && sense != -1) throw std::invalid_argument("glenoid frame: sense must be +1 or -1");
  GlenoidFrame f = *this;
  f.normal_G = normal_G.normalized();
  const Vec3 e0 = zero_direction_G - zero_direction_G.dot(f.normal_G) * f.normal_G;
  if (!e0.allFinite() || e0.norm() <= 1e-9 * std::max(1.0, zero_direction_G.norm()))
    throw std::invalid_argument("glenoid frame: the 0° direction must not be parallel to the normal");
  f.zero_direction_G = e0.normalized();
  return f;
}

Vec3 GlenoidFrame::ninetyDirection_G() const {
  const GlenoidFrame f = orthonormalised();
  return static_cast<double>(f.sense) * f.normal_G.cross(f.zero_direction_G);
}

Vec3 GlenoidFrame::direction_G(double theta) const {
  const GlenoidFrame f = orthonormalised();
  return std::cos(theta) * f.zero_direction_G + std::sin(theta) * f.ninetyDirection_G();
}

StabilityPolygon::StabilityPolygon(const std::array<double, 8>& ratios) : ratios_(ratios) {
  for (int d = 0; d < 8; ++d)
    if (!std::isfinite(ratios[d]) || ratios[d] <= 0.0)
      throw std::invalid_argument("stability polygon: ratio " + std::to_string(d) + " (at " + std::to_string(45 * d) +
                                  " deg) must be positive and finite");
  for (int d = 0; d < 8; ++d) {
    const Eigen::Vector2d a = vertex(ratios_, d), b = vertex(ratios_, d + 1);
    const Eigen::Vector2d e = b - a;
    Eigen::Vector2d n(e.y(), -e.x());  // outward for counter-clockwise vertices
    n.normalize();
    normals_[d] = n;
    distances_[d] = n.dot(a);
  }
  // Strict convexity: every vertex not on edge d lies strictly inside its half-plane.
  for (int d = 0; d < 8; ++d)
    for (int j = 0; j < 8; ++j) {
      if (j == d || j == (d + 1) % 8) continue;
      if (normals_[d].dot(vertex(ratios_, j)) >= distances_[d] - 1e-12)
        throw std::invalid_argument("stability polygon: the ratios do not give a strictly convex polygon (vertex " +
                                    std::to_string(45 * j) + " deg lies outside edge " + std::to_string(45 * d) + "-" +
                                    std::to_string(45 * (d + 1)) + " deg)");
    }
}

double StabilityPolygon::limitAt(double theta) const {
  const Eigen::Vector2d u(std::cos(theta), std::sin(theta));
  double rho = std::numeric_limits<double>::infinity();
  for (int d = 0; d < 8; ++d) {
    const double c = normals_[d].dot(u);
    if (c > 1e-15) rho = std::min(rho, distances_[d] / c);
  }
  return rho;
}

double StabilityPolygon::margin(const Eigen::Vector2d& x) const {
  double m = distances_[0] - normals_[0].dot(x);
  for (int d = 1; d < 8; ++d) m = std::min(m, distances_[d] - normals_[d].dot(x));
  return m;
}

int StabilityPolygon::closestEdge(const Eigen::Vector2d& x) const {
  int best = 0;
  double m = distances_[0] - normals_[0].dot(x);
  for (int d = 1; d < 8; ++d) {
    const double md = distances_[d] - normals_[d].dot(x);
    if (md < m) m = md, best = d;
  }
  return best;
}

double cupRimHalfAngle(double R, double d) {
  if (!(R > 0.0) || !(d > 0.0) || d > R || !std::isfinite(R) || !std::isfinite(d))
    throw std::invalid_argument("cup rim angle: need 0 < depth <= radius (got radius " + std::to_string(R) +
                                ", depth " + std::to_string(d) + ")");
  return std::acos(1.0 - d / R);
}

StabilityPolygon reverseConePolygon(double half_angle) {
  if (!(half_angle > 0.0) || half_angle >= std::numbers::pi / 2.0)
    throw std::invalid_argument("reverse cone: the half-angle must be in (0, 90) deg");
  std::array<double, 8> r;
  r.fill(std::tan(half_angle));
  return StabilityPolygon(r);
}

double glenohumeralReactionSign(bool humerus_is_body_b) { return humerus_is_body_b ? 1.0 : -1.0; }

GlenohumeralState glenohumeralState(const GlenohumeralStabilitySpec& spec,
                                    const Eigen::Ref<const Eigen::VectorXd>& lambda) {
  if (spec.multiplier_offset < 0 || spec.multiplier_offset + 3 > lambda.size())
    throw std::invalid_argument("glenohumeral state '" + spec.name + "': multiplier offset out of range");
  const GlenoidFrame g = spec.glenoid.orthonormalised();
  const Vec3 e90 = g.ninetyDirection_G();
  GlenohumeralState s;
  s.force_on_humerus_G = spec.reaction_sign * lambda.segment<3>(spec.multiplier_offset);
  const Vec3 load = -s.force_on_humerus_G;  // on the glenoid
  s.compression_N = s.force_on_humerus_G.dot(g.normal_G);
  const Vec3 shear = load - load.dot(g.normal_G) * g.normal_G;
  s.shear_N = shear.norm();
  const Eigen::Vector2d shear2(shear.dot(g.zero_direction_G), shear.dot(e90));
  if (s.shear_N > 0.0) {
    double th = std::atan2(shear2.y(), shear2.x());
    if (th < 0.0) th += 2.0 * std::numbers::pi;
    if (th >= 2.0 * std::numbers::pi) th = 0.0;  // −0 and rounding
    s.direction_deg = th * 180.0 / std::numbers::pi;
  }
  const GlenoidFrame r = spec.reporting_glenoid ? spec.reporting_glenoid->orthonormalised() : g;
  const Vec3& rn = r.normal_G;
  s.load_on_glenoid_N = Vec3(load.dot(r.ninetyDirection_G()), load.dot(r.zero_direction_G), load.dot(rn));
  // Into the glenoid (along −n) and across it.
  s.load_angle_from_normal_deg =
      std::atan2((load - load.dot(rn) * rn).norm(), -load.dot(rn)) * 180.0 / std::numbers::pi;
  s.limit_ratio = spec.polygon.limitAt(s.direction_deg * std::numbers::pi / 180.0);
  if (s.compression_N > 0.0) {
    s.ratio = shear2 / s.compression_N;
    s.ratio_magnitude = s.ratio.norm();
    s.margin = spec.polygon.margin(s.ratio);
    s.utilisation = s.ratio_magnitude / s.limit_ratio;
  } else {
    s.ratio = Eigen::Vector2d::Zero();
    s.ratio_magnitude = std::numeric_limits<double>::infinity();
    s.margin = -std::numeric_limits<double>::infinity();
    s.utilisation = std::numeric_limits<double>::infinity();
  }
  return s;
}

}  // namespace girdle
