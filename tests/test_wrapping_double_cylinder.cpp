// Double cylinder: the belt over two parallel pulleys (planar and helical, known answers),
// the coupled solution against a brute-force search over the transfer point, one cylinder
// only, cylinders on different moving bodies.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "geometry/cylinder_wrap.hpp"
#include "geometry/double_cylinder_wrap.hpp"
#include "test_path_support.hpp"

using namespace girdle;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double R = 0.03;

CylinderPlacement placed(const Vec3& c, const Mat3& R_GO, double radius, int sense) {
  CylinderPlacement p;
  p.origin_G = c;
  p.R_GO = R_GO;
  p.radius = radius;
  p.sense = sense;
  return p;
}

// L(T) = ℓ_U(a, T) + ℓ_V(T, b) for T on U's surface: what the coupled solve minimises.
double lengthThrough(const Vec3& a, const Vec3& b, const CylinderPlacement& u, const CylinderPlacement& v,
                     const Vec3& t_U) {
  const Vec3 t_G = u.origin_G + u.R_GO * t_U;
  const double lu = wrapCylinderOutside(u.R_GO.transpose() * (a - u.origin_G), t_U, u.radius, u.sense).length;
  const double lv =
      wrapCylinder(v.R_GO.transpose() * (t_G - v.origin_G), v.R_GO.transpose() * (b - v.origin_G), v.radius, v.sense)
          .length;
  return lu + lv;
}

TEST(WrappingDoubleCylinder, BeltOverTwoPulleys) {
  // Up the left side of U, clockwise over both tops along y = R, down the right side of V:
  // 3R + πR/2 + 6R + πR/2 + 3R.
  const CylinderPlacement u = placed(Vec3(-3 * R, 0, 0), Mat3::Identity(), R, -1);
  const CylinderPlacement v = placed(Vec3(3 * R, 0, 0), Mat3::Identity(), R, -1);
  const Vec3 a(-4 * R, -3 * R, 0), b(4 * R, -3 * R, 0);
  const DoubleCylinderWrap w = wrapDoubleCylinder(a, b, u, v);
  EXPECT_EQ(w.status[0], ObstacleStatus::kWrapped);
  EXPECT_EQ(w.status[1], ObstacleStatus::kWrapped);
  const double planar = 12 * R + kPi * R;
  EXPECT_NEAR(w.length, planar, 1e-13);
  EXPECT_NEAR(w.surface_length, kPi * R, 1e-12);
  EXPECT_LT((w.last_G[0] - Vec3(-3 * R, R, 0)).norm(), 1e-9);
  EXPECT_LT((w.first_G[1] - Vec3(3 * R, R, 0)).norm(), 1e-9);
  EXPECT_LT((w.middle_G - Vec3::UnitX()).norm(), 1e-12);
  // Helical: parallel axes develop onto one plane, so the length is √(planar² + h²).
  for (double h : {0.02, -0.07, 0.3}) {
    const DoubleCylinderWrap wh = wrapDoubleCylinder(a, b + Vec3(0, 0, h), u, v);
    EXPECT_NEAR(wh.length, std::hypot(planar, h), 1e-13) << h;
  }
  // The sign matters: counter-clockwise on both forces the path under both pulleys.
  const DoubleCylinderWrap ccw =
      wrapDoubleCylinder(a, b, placed(u.origin_G, u.R_GO, R, 1), placed(v.origin_G, v.R_GO, R, 1));
  EXPECT_LT(ccw.length, w.length);
}

TEST(WrappingDoubleCylinder, CoupledSolutionMinimisesOverTheTransferPoint) {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  int both = 0;
  for (int i = 0; i < 300; ++i) {
    const Mat3 Ru = rotationMatrix(test::randomUnitQuaternion(rng));
    const Mat3 tilt = Eigen::AngleAxisd(0.5 * uni(rng), Vec3(uni(rng), uni(rng), 0).normalized()).toRotationMatrix();
    const CylinderPlacement u = placed(Vec3::Zero(), Ru, R, uni(rng) > 0 ? 1 : -1);
    const CylinderPlacement v = placed(Ru * Vec3(4 * R + R * uni(rng), R * uni(rng), R * uni(rng)), Ru * tilt,
                                       R * (0.6 + 0.3 * uni(rng)), uni(rng) > 0 ? 1 : -1);
    const Vec3 a = Ru * Vec3(-1.5 * R + 0.5 * R * uni(rng), -2.5 * R + R * uni(rng), R * uni(rng));
    const Vec3 b = Ru * Vec3(5.5 * R + 0.5 * R * uni(rng), -2.5 * R + R * uni(rng), R * uni(rng));
    const DoubleCylinderWrap w = wrapDoubleCylinder(a, b, u, v);
    ASSERT_TRUE(std::isfinite(w.length));
    EXPECT_NE(w.status[0], ObstacleStatus::kNoSolution) << i;
    if (!(w.contact[0] && w.contact[1])) continue;
    ++both;
    const Vec3 t_U = u.R_GO.transpose() * (w.last_G[0] - u.origin_G);
    EXPECT_NEAR(lengthThrough(a, b, u, v, t_U), w.length, 1e-13);
    // The middle segment is tangent to both cylinders.
    const Vec3 n_u = u.R_GO * Vec3(t_U.x(), t_U.y(), 0.0) / R;
    const Vec3 g_V = v.R_GO.transpose() * (w.first_G[1] - v.origin_G);
    const Vec3 n_v = v.R_GO * Vec3(g_V.x(), g_V.y(), 0.0).normalized();
    EXPECT_NEAR(w.middle_G.dot(n_u), 0.0, 1e-9);
    EXPECT_NEAR(w.middle_G.dot(n_v), 0.0, 1e-9);
    // Moving T anywhere nearby on U's surface does not shorten the path, as long as the
    // path stays outside U (sliding T forwards lets T → G cut through U: that shortcut is
    // why L(T) alone is a degenerate objective).
    const double theta = std::atan2(t_U.y(), t_U.x());
    int feasible = 0;
    for (double dth : {-0.02, -0.002, 0.0, 0.002, 0.02})
      for (double dz : {-0.02 * R, -0.002 * R, 0.0, 0.002 * R, 0.02 * R}) {
        const Vec3 t(R * std::cos(theta + dth), R * std::sin(theta + dth), t_U.z() + dz);
        const Vec3 t_G = u.R_GO * t + u.origin_G;
        const SurfaceWrap wv = wrapCylinder(v.R_GO.transpose() * (t_G - v.origin_G),
                                            v.R_GO.transpose() * (b - v.origin_G), v.radius, v.sense);
        const Vec3 g_U =
            u.R_GO.transpose() *
            (v.origin_G + v.R_GO * (wv.contact ? wv.first : Vec3(v.R_GO.transpose() * (b - v.origin_G))) - u.origin_G);
        // Closest approach of t → g_U to U's axis (projected).
        const Eigen::Vector2d p0(t.x(), t.y()), d(g_U.x() - t.x(), g_U.y() - t.y());
        const double tau = std::clamp(-p0.dot(d) / d.squaredNorm(), 0.0, 1.0);
        if ((p0 + tau * d).norm() < R * (1.0 - 1e-9)) continue;
        ++feasible;
        EXPECT_GE(lengthThrough(a, b, u, v, t), w.length - 1e-13);
      }
    EXPECT_GE(feasible, 10);
  }
  EXPECT_GT(both, 60);
}

TEST(WrappingDoubleCylinder, OneCylinderOnlyIsTheSingleCylinder) {
  const CylinderPlacement u = placed(Vec3::Zero(), Mat3::Identity(), R, 1);
  const CylinderPlacement v = placed(Vec3(0.0, 10 * R, 0.0), Mat3::Identity(), R, 1);  // far away
  const Vec3 a(-2 * R * std::cos(0.35), -2 * R * std::sin(0.35), 0.01),
      b(2 * R * std::cos(0.35), -2 * R * std::sin(0.35), -0.02);
  const DoubleCylinderWrap w = wrapDoubleCylinder(a, b, u, v);
  EXPECT_EQ(w.status[0], ObstacleStatus::kWrapped);
  EXPECT_EQ(w.status[1], ObstacleStatus::kNoContact);
  EXPECT_NEAR(w.length, wrapCylinder(a, b, R, 1).length, 1e-16);
  // And the other way round.
  const DoubleCylinderWrap w2 = wrapDoubleCylinder(a, b, v, u);
  EXPECT_EQ(w2.status[0], ObstacleStatus::kNoContact);
  EXPECT_EQ(w2.status[1], ObstacleStatus::kWrapped);
  EXPECT_NEAR(w2.length, w.length, 1e-16);
  // Neither.
  const DoubleCylinderWrap w3 = wrapDoubleCylinder(Vec3(-3 * R, -3 * R, 0), Vec3(3 * R, -3 * R, 0), u,
                                                   placed(Vec3(0, 10 * R, 0), Mat3::Identity(), R, 1));
  EXPECT_EQ(w3.status[0], ObstacleStatus::kNoContact);
  EXPECT_NEAR(w3.length, 6 * R, 1e-16);
}

TEST(WrappingDoubleCylinder, CylindersOnDifferentBodiesThroughEvaluatePath) {
  std::mt19937 rng(2);
  const std::vector<BodyFrame> frames = test::randomFrames(rng, 3);
  const Mat3 Q = rotationMatrix(test::randomUnitQuaternion(rng));
  const Vec3 c(0.02, 0.1, -0.03);
  auto G = [&](const Vec3& p) { return Vec3(c + Q * p); };
  PathDefinition path;
  path.name = "belt";
  DoubleCylinderObstacle dc;
  dc.first = test::cylinderAt(frames, 1, G(Vec3(-3 * R, 0, 0)), Q, -2 * R);
  dc.second = test::cylinderAt(frames, 2, G(Vec3(3 * R, 0, 0)), Q, -2 * R);
  path.elements = {test::fixedAt(frames, 0, G(Vec3(-4 * R, -3 * R, 0))), dc,
                   test::fixedAt(frames, 2, G(Vec3(4 * R, -3 * R, 0.05)))};
  validatePath(path, 3);
  const PathState s = evaluatePath(path, frames);
  EXPECT_NEAR(s.length, std::hypot(12 * R + kPi * R, 0.05), 1e-13);
  ASSERT_EQ(s.obstacles.size(), 1u);
  EXPECT_EQ(s.obstacles[0].part_status[0], ObstacleStatus::kWrapped);
  EXPECT_EQ(s.obstacles[0].part_status[1], ObstacleStatus::kWrapped);
  // origin, 2 points on U (body 1), 2 points on V (body 2), insertion.
  ASSERT_EQ(s.points.size(), 6u);
  EXPECT_EQ(s.points[1].body, 1);
  EXPECT_EQ(s.points[3].body, 2);
  EXPECT_EQ(s.points[3].part, 1);
}

}  // namespace
