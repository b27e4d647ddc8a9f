// Single cylinder: lengths with known answers (planar arcs, helices, clearing paths), the
// sign convention of the diameter, the half-turn rule, end points inside, and the geodesic
// property (tangent continuity) of every wrap.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometry/cylinder_wrap.hpp"
#include "test_path_support.hpp"

using namespace girdle;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double R = 0.02;

Vec3 polar(double rho, double angle_deg, double z = 0.0) {
  const double a = angle_deg * kPi / 180.0;
  return {rho * std::cos(a), rho * std::sin(a), z};
}

// Geodesic conditions: the straight parts are tangent to the surface at the contact points
// and meet the helix without a kink; a helix has a constant pitch.
void expectGeodesic(const SurfaceWrap& w, const Vec3& a, const Vec3& b, double radius) {
  ASSERT_TRUE(w.contact);
  EXPECT_NEAR(std::hypot(w.first.x(), w.first.y()), radius, 1e-13);
  EXPECT_NEAR(std::hypot(w.last.x(), w.last.y()), radius, 1e-13);
  const Vec3 n_first(w.first.x(), w.first.y(), 0.0), n_last(w.last.x(), w.last.y(), 0.0);
  EXPECT_NEAR(w.t_first.dot(n_first), 0.0, 1e-13);
  EXPECT_NEAR(w.t_last.dot(n_last), 0.0, 1e-13);
  EXPECT_NEAR(w.t_first.z(), w.t_last.z(), 1e-13);  // constant pitch
  if ((w.first - a).norm() > 1e-9) EXPECT_LT(((w.first - a).normalized() - w.t_first).norm(), 1e-12);
  if ((b - w.last).norm() > 1e-9) EXPECT_LT(((b - w.last).normalized() - w.t_last).norm(), 1e-12);
  // The length is the sum of its three parts.
  const double parts = (w.first - a).norm() + w.surface_length + (b - w.last).norm();
  EXPECT_NEAR(w.length, parts, 1e-14);
}

TEST(WrappingCylinder, PlanarArcByHand) {
  // a, b at distance 2R (tangent angle 60°, tangent length √3 R), at 200° and 340°.
  const Vec3 a = polar(2 * R, 200), b = polar(2 * R, 340);
  // Positive sense (counter-clockwise): 200° → 340° through 270°: arc 140° − 2·60° = 20°.
  const SurfaceWrap ccw = wrapCylinder(a, b, R, +1);
  EXPECT_EQ(ccw.status, ObstacleStatus::kWrapped);
  EXPECT_NEAR(ccw.length, 2 * std::sqrt(3.0) * R + R * kPi / 9, 1e-15);
  EXPECT_NEAR(ccw.wrap_angle, kPi / 9, 1e-14);
  EXPECT_NEAR(ccw.surface_length, R * kPi / 9, 1e-15);
  EXPECT_LT(ccw.first.y(), 0.0);  // passes the −y side
  expectGeodesic(ccw, a, b, R);
  // Tangent points at 260° and 280°.
  EXPECT_LT((ccw.first - polar(R, 260)).norm(), 1e-15);
  EXPECT_LT((ccw.last - polar(R, 280)).norm(), 1e-15);
  // Negative sense (clockwise): 200° → 340° through 90°: arc 220° − 120° = 100°.
  const SurfaceWrap cw = wrapCylinder(a, b, R, -1);
  EXPECT_EQ(cw.status, ObstacleStatus::kWrapped);
  EXPECT_NEAR(cw.length, 2 * std::sqrt(3.0) * R + R * 5 * kPi / 9, 1e-15);
  EXPECT_GT(cw.first.y(), 0.0);  // passes the +y side
  expectGeodesic(cw, a, b, R);
}

TEST(WrappingCylinder, HelixIsTheUnrolledLength) {
  const double h = 0.05;
  const Vec3 a = polar(2 * R, 200, 0.01), b = polar(2 * R, 340, 0.01 + h);
  const SurfaceWrap w = wrapCylinder(a, b, R, +1);
  const double planar = 2 * std::sqrt(3.0) * R + R * kPi / 9;
  EXPECT_NEAR(w.length, std::hypot(planar, h), 1e-15);
  // z grows linearly with the planar length: tangent points at √3R/planar and (√3R+arc)/planar.
  EXPECT_NEAR(w.first.z(), 0.01 + h * std::sqrt(3.0) * R / planar, 1e-15);
  EXPECT_NEAR(w.last.z(), 0.01 + h * (std::sqrt(3.0) * R + R * kPi / 9) / planar, 1e-15);
  // The helix on the surface: √((RΔ)² + Δz²).
  EXPECT_NEAR(w.surface_length, std::hypot(R * kPi / 9, w.last.z() - w.first.z()), 1e-15);
  expectGeodesic(w, a, b, R);
  // Axis reversal symmetry: the same wrap upside down.
  const SurfaceWrap r = wrapCylinder(Vec3(a.x(), -a.y(), -a.z()), Vec3(b.x(), -b.y(), -b.z()), R, -1);
  EXPECT_NEAR(r.length, w.length, 1e-15);
}

TEST(WrappingCylinder, ClearingPathIsStraight) {
  // Travel +x along y = 2R: the axis is on the right, i.e. clockwise travel.
  const Vec3 a(-3 * R, 2 * R, 0.004), b(3 * R, 2 * R, -0.01);
  const SurfaceWrap cw = wrapCylinder(a, b, R, -1);
  EXPECT_EQ(cw.status, ObstacleStatus::kNoContact);
  EXPECT_FALSE(cw.contact);
  EXPECT_NEAR(cw.length, (b - a).norm(), 1e-16);
  // Counter-clockwise is prescribed the other way round: the path is forced under the
  // cylinder (Garner & Pandy), 2·√(13−1) R + R Δ with Δ = 360° − 2·(33.69° + 73.90°)... below.
  const SurfaceWrap ccw = wrapCylinder(Vec3(a.x(), a.y(), 0), Vec3(b.x(), b.y(), 0), R, +1);
  EXPECT_EQ(ccw.status, ObstacleStatus::kWrapped);
  const double alpha = std::acos(1.0 / std::sqrt(13.0));
  const double theta_a = std::atan2(2.0, -3.0), theta_b = std::atan2(2.0, 3.0);
  const double delta = (theta_b + 2 * kPi - alpha) - (theta_a + alpha);
  EXPECT_NEAR(ccw.length, 2 * std::sqrt(12.0) * R + R * delta, 1e-15);
  EXPECT_LT(ccw.first.y(), 0.0);
}

TEST(WrappingCylinder, HalfTurnRuleGivesWrongSideAndStraightPath) {
  // Both points on the +x side: counter-clockwise from a (above) to b (below) is almost a
  // full turn; the 180° rule leaves the path straight and reports it.
  const Vec3 a(2 * R, 0.5 * R, 0.0), b(2 * R, -0.5 * R, 0.0);
  const SurfaceWrap w = wrapCylinder(a, b, R, +1);
  EXPECT_EQ(w.status, ObstacleStatus::kWrongSide);
  EXPECT_NEAR(w.length, R, 1e-16);
  // The other sense is allowed and clear.
  EXPECT_EQ(wrapCylinder(a, b, R, -1).status, ObstacleStatus::kNoContact);
  // A segment through the cylinder whose prescribed wrap exceeds half a turn.
  const Vec3 c(1.2 * R, 1.5 * R, 0.0), d(-1.2 * R, -1.5 * R, 0.0);
  const SurfaceWrap x = wrapCylinder(c, d, R, +1), y = wrapCylinder(c, d, R, -1);
  // Both senses are half a turn minus the visible arcs; one of them is within the rule.
  EXPECT_TRUE(x.status == ObstacleStatus::kWrapped || y.status == ObstacleStatus::kWrapped);
}

TEST(WrappingCylinder, EndPointInsideIsReportedAndFinite) {
  // a at 0.5 R on the x axis: projected to (R, 0, 0); from there to b at 120°, 2R, CCW:
  // arc 120° − 60° = 60°, then the tangent √3 R; plus the radial 0.5 R.
  const Vec3 a(0.5 * R, 0.0, 0.0), b = polar(2 * R, 120);
  const SurfaceWrap w = wrapCylinder(a, b, R, +1);
  EXPECT_EQ(w.status, ObstacleStatus::kEndPointInside);
  EXPECT_NEAR(w.length, 0.5 * R + R * kPi / 3 + std::sqrt(3.0) * R, 1e-15);
  EXPECT_TRUE(w.grad_a.allFinite());
  // On the axis: finite, and continuous with points next to it.
  const SurfaceWrap axis = wrapCylinder(Vec3(0, 0, 0), b, R, +1);
  EXPECT_EQ(axis.status, ObstacleStatus::kEndPointInside);
  EXPECT_TRUE(std::isfinite(axis.length) && axis.grad_a.allFinite());
  EXPECT_NEAR(axis.length, wrapCylinder(Vec3(1e-9, 0, 0), b, R, +1).length, 2e-9);
  // Both ends inside.
  const SurfaceWrap both = wrapCylinder(Vec3(0.5 * R, 0, 0), polar(0.5 * R, 90, 0.01), R, +1);
  EXPECT_EQ(both.status, ObstacleStatus::kEndPointInside);
  EXPECT_TRUE(std::isfinite(both.length));
  // Continuity across the surface: just outside vs just inside.
  for (double angle : {10.0, 30.0, 200.0}) {  // (0° with sense −1 sits on the half-turn limit)
    const Vec3 out = polar(R * (1 + 1e-9), angle, 0.003), in = polar(R * (1 - 1e-9), angle, 0.003);
    for (int s : {+1, -1}) {
      const SurfaceWrap wo = wrapCylinder(out, b, R, s), wi = wrapCylinder(in, b, R, s);
      EXPECT_NEAR(wo.length, wi.length, 1e-10) << angle << " " << s;
    }
  }
}

TEST(WrappingCylinder, RandomWrapsAreGeodesics) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> rho(1.05 * R, 5 * R), ang(-kPi, kPi), z(-4 * R, 4 * R);
  int wrapped = 0;
  for (int i = 0; i < 2000; ++i) {
    const double ra = rho(rng), rb = rho(rng), ta = ang(rng), tb = ang(rng);
    const Vec3 a(ra * std::cos(ta), ra * std::sin(ta), z(rng)), b(rb * std::cos(tb), rb * std::sin(tb), z(rng));
    for (int s : {+1, -1}) {
      const SurfaceWrap w = wrapCylinder(a, b, R, s);
      ASSERT_TRUE(std::isfinite(w.length));
      if (w.status != ObstacleStatus::kWrapped) {
        EXPECT_NEAR(w.length, (b - a).norm(), 1e-15);
        continue;
      }
      ++wrapped;
      expectGeodesic(w, a, b, R);
      EXPECT_GE(w.length, (b - a).norm() - 1e-15);
      // Angular momentum about the axis has the sign of the sense.
      EXPECT_GT(s * w.first.cross(w.t_first).z(), 0.0);
      EXPECT_GT(s * w.last.cross(w.t_last).z(), 0.0);
    }
  }
  EXPECT_GT(wrapped, 1000);
}

// The sign convention through the whole path machinery: a cylinder on a rotated body; the
// sense refers to the obstacle's own +z axis, so flipping that axis flips the side.
TEST(WrappingCylinder, SignConventionThroughEvaluatePath) {
  std::mt19937 rng(3);
  const std::vector<BodyFrame> frames = test::randomFrames(rng, 2);
  const Mat3 R_GO = rotationMatrix(test::randomUnitQuaternion(rng));
  const Vec3 c_G(0.1, -0.05, 0.2);
  auto global = [&](const Vec3& p_O) { return Vec3(c_G + R_GO * p_O); };
  const Vec3 a_G = global(polar(2 * R, 200, -0.01)), b_G = global(polar(2 * R, 340, 0.02));
  for (double sign : {+1.0, -1.0}) {
    PathDefinition path;
    path.name = "sign";
    path.elements = {test::fixedAt(frames, 0, a_G), test::cylinderAt(frames, 1, c_G, R_GO, sign * 2 * R),
                     test::fixedAt(frames, 1, b_G)};
    validatePath(path, 2);
    const PathState s = evaluatePath(path, frames);
    ASSERT_EQ(s.obstacles.size(), 1u);
    EXPECT_EQ(s.obstacles[0].status, ObstacleStatus::kWrapped);
    ASSERT_EQ(s.points.size(), 4u);
    const Vec3 q_O = R_GO.transpose() * (s.points[1].p_GP_G - c_G);
    const Vec3 t_O = R_GO.transpose() * (s.points[2].p_GP_G - s.points[1].p_GP_G);
    // Positive: counter-clockwise seen from +z (the −y side here); negative: clockwise.
    EXPECT_GT(sign * q_O.cross(t_O).z(), 0.0);
    EXPECT_EQ(q_O.y() < 0.0, sign > 0.0);
    const double planar = 2 * std::sqrt(3.0) * R + R * (sign > 0 ? kPi / 9 : 5 * kPi / 9);
    EXPECT_NEAR(s.length, std::hypot(planar, 0.03), 1e-14);
    // The same cylinder with its z axis flipped (rotated 180° about x) and the opposite sign.
    Mat3 flip = Mat3::Identity();
    flip(1, 1) = flip(2, 2) = -1.0;
    PathDefinition flipped = path;
    flipped.elements[1] = test::cylinderAt(frames, 1, c_G, R_GO * flip, -sign * 2 * R);
    EXPECT_NEAR(evaluatePath(flipped, frames).length, s.length, 1e-15);
  }
}

}  // namespace
