#include "geometry/path_polyline.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "geometry/body_poses.hpp"

namespace girdle {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

int sampleCount(double angle, double max_step) {
  return std::clamp(static_cast<int>(std::ceil(std::abs(angle) / max_step)), 1, 96);
}

// Great circle about centre c from a to b (shorter arc); the radius is interpolated so that
// both ends are hit exactly even when a point sits a rounding error off the surface.
void sphereArc(const Vec3& c, const Vec3& a, const Vec3& b, double max_step, std::vector<Vec3>& out) {
  const Vec3 u = a - c, v = b - c;
  const double ru = u.norm(), rv = v.norm();
  if (ru <= 0.0 || rv <= 0.0) return;
  const Vec3 du = u / ru, dv = v / rv;
  const double angle = std::atan2(du.cross(dv).norm(), du.dot(dv));
  const int n = sampleCount(angle, max_step);
  if (angle < 1e-9) return;
  for (int i = 1; i < n; ++i) {
    const double s = static_cast<double>(i) / n;
    const Vec3 d = (std::sin((1.0 - s) * angle) * du + std::sin(s * angle) * dv) / std::sin(angle);
    out.push_back(c + ((1.0 - s) * ru + s * rv) * d.normalized());
  }
}

// Helix about the z axis of the obstacle frame (origin c_G, axes R_GO) from a to b, turning in
// `sense` (+1: counter-clockwise seen from +z).
void helixArc(const Vec3& c_G, const Mat3& R_GO, int sense, const Vec3& a_G, const Vec3& b_G, double max_step,
              std::vector<Vec3>& out) {
  const Vec3 a = R_GO.transpose() * (a_G - c_G), b = R_GO.transpose() * (b_G - c_G);
  const double ta = std::atan2(a.y(), a.x()), tb = std::atan2(b.y(), b.x());
  const double ra = std::hypot(a.x(), a.y()), rb = std::hypot(b.x(), b.y());
  double delta = std::fmod(sense * (tb - ta), kTwoPi);
  if (delta < 0.0) delta += kTwoPi;
  delta *= sense;
  const int n = sampleCount(delta, max_step);
  for (int i = 1; i < n; ++i) {
    const double s = static_cast<double>(i) / n, t = ta + s * delta, r = (1.0 - s) * ra + s * rb;
    out.push_back(c_G + R_GO * Vec3(r * std::cos(t), r * std::sin(t), (1.0 - s) * a.z() + s * b.z()));
  }
}

int senseOf(double diameter) { return diameter > 0.0 ? 1 : -1; }

struct ArcSampler {
  const BodyPoses& poses;
  double max_step;
  std::vector<Vec3>& out;

  void operator()(const FixedPoint&, const Vec3&, const Vec3&, int) const {}
  void operator()(const SphereObstacle& o, const Vec3& a, const Vec3& b, int) const {
    sphereArc(poses.toGlobal(o.body, o.p_BO_B), a, b, max_step, out);
  }
  void cylinder(const CylinderObstacle& o, const Vec3& a, const Vec3& b) const {
    helixArc(poses.toGlobal(o.body, o.p_BO_B), poses.pose(o.body).R * o.R_BO, senseOf(o.diameter), a, b, max_step, out);
  }
  void operator()(const CylinderObstacle& o, const Vec3& a, const Vec3& b, int) const { cylinder(o, a, b); }
  void operator()(const DoubleCylinderObstacle& o, const Vec3& a, const Vec3& b, int part) const {
    cylinder(part == 0 ? o.first : o.second, a, b);
  }
  void operator()(const StubObstacle& o, const Vec3& a, const Vec3& b, int) const {
    const Vec3 c = poses.toGlobal(o.body, o.p_BO_B);
    const Mat3 R_GO = poses.pose(o.body).R * o.R_BO;
    const double tol = 1e-9;
    const bool on_cylinder = (R_GO.transpose() * (a - c)).z() <= tol && (R_GO.transpose() * (b - c)).z() <= tol;
    if (on_cylinder)
      helixArc(c, R_GO, senseOf(o.diameter), a, b, max_step, out);
    else
      sphereArc(c, a, b, max_step, out);
  }
};

}  // namespace

std::vector<Vec3> pathPolyline(const PathDefinition& path, const PathState& state, const std::vector<BodyFrame>& frames,
                               double max_step_rad) {
  std::vector<Vec3> out;
  out.reserve(state.points.size() * 2);
  const BodyPoses poses(frames);
  const ArcSampler sample{poses, max_step_rad, out};
  const bool obstacle_set = path.opensim_wraps.empty();
  for (std::size_t i = 0; i < state.points.size(); ++i) {
    const PathPoint& p = state.points[i];
    out.push_back(p.p_GP_G);
    if (!obstacle_set || i + 1 >= state.points.size()) continue;
    const PathPoint& q = state.points[i + 1];
    // On the surface between two contact points of the same obstacle part.
    const bool on_surface = p.kind != PathPointKind::kFixed && p.kind != PathPointKind::kContactLast &&
                            q.kind != PathPointKind::kFixed && q.kind != PathPointKind::kContactFirst &&
                            p.element == q.element && p.part == q.part;
    if (!on_surface) continue;
    const PathElement& e = path.elements.at(static_cast<std::size_t>(p.element));
    std::visit([&](const auto& obstacle) { sample(obstacle, p.p_GP_G, q.p_GP_G, p.part); }, e);
  }
  return out;
}

}  // namespace girdle
