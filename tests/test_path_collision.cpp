// The FCL check of straight path segments against bone primitives and the path's own
// obstacles, against analytic segment–solid intersection; contacts between primitives.
// Skipped when girdle is built without FCL.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "geometry/path_collision.hpp"
#include "io/builtin_models.hpp"
#include "multibody/assembly.hpp"
#include "test_path_support.hpp"

using namespace girdle;

namespace {

#define REQUIRE_FCL() \
  if (!collisionChecksAvailable()) GTEST_SKIP() << "built without FCL"

// Smallest value over the segment p0 → p1 of the primitive's "distance function" (sphere,
// capsule: distance to the centre / axis segment minus the radius; ellipsoid: |A⁻¹u| − 1 in
// the scaled frame, a signed measure of being inside). Negative = the segment enters.
double analyticPenetration(const BonePrimitive& prim, const Vec3& p0, const Vec3& p1) {
  const Vec3 a = prim.R_BC.transpose() * (p0 - prim.p_BC_B), b = prim.R_BC.transpose() * (p1 - prim.p_BC_B);
  double best = 1e300;
  const int n = 20000;
  for (int i = 0; i <= n; ++i) {
    const Vec3 u = a + (b - a) * (double(i) / n);
    double v = 0.0;
    switch (prim.shape) {
      case BonePrimitive::Shape::kSphere: v = u.norm() - prim.radius; break;
      case BonePrimitive::Shape::kCapsule: {
        const double z = std::clamp(u.z(), -0.5 * prim.length, 0.5 * prim.length);
        v = (u - Vec3(0, 0, z)).norm() - prim.radius;
        break;
      }
      case BonePrimitive::Shape::kEllipsoid:
        v = (u.cwiseQuotient(prim.semi_axes).norm() - 1.0) * prim.semi_axes.minCoeff();
        break;
    }
    best = std::min(best, v);
  }
  return best;
}

TEST(PathCollision, SegmentsAgainstPrimitivesAgreeWithGeometry) {
  REQUIRE_FCL();
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  const std::vector<BodyFrame> frames{BodyFrame{}};
  int hits = 0, misses = 0;
  for (int i = 0; i < 1200; ++i) {
    BonePrimitive prim;
    const Mat3 Q = rotationMatrix(test::randomUnitQuaternion(rng));
    switch (i % 3) {
      case 0: prim = BonePrimitive::sphere("head", 0, Vec3::Zero(), 0.022); break;
      case 1: prim = BonePrimitive::capsule("shaft", 0, Q * Vec3(0, 0, -0.08), Q * Vec3(0, 0, 0.08), 0.011); break;
      case 2: prim = BonePrimitive::ellipsoid("ribs", 0, Vec3::Zero(), Q, Vec3(0.0768, 0.0972, 0.2174)); break;
    }
    const double scale = i % 3 == 2 ? 0.25 : 0.06;
    const Vec3 p0 = scale * Vec3(uni(rng), uni(rng), uni(rng)) * 1.5,
               p1 = scale * Vec3(uni(rng), uni(rng), uni(rng)) * 1.5;
    const double pen = analyticPenetration(prim, p0, p1);
    if (std::abs(pen) < 2e-4) continue;  // too close to call for either method
    PathDefinition path;
    path.elements = {FixedPoint{0, p0}, FixedPoint{0, p1}};
    const PathState s = evaluatePath(path, frames);
    const std::vector<PathIntersection> x = findPathIntersections(path, s, frames, {prim});
    EXPECT_EQ(!x.empty(), pen < 0.0) << i << " penetration " << pen;
    if (pen < 0.0) {
      ++hits;
      ASSERT_EQ(x.size(), 1u);
      EXPECT_EQ(x[0].segment, 0);
      EXPECT_EQ(x[0].name, prim.name);
      EXPECT_EQ(x[0].start_inside, prim.contains(frames[0], p0));
      EXPECT_EQ(x[0].end_inside, prim.contains(frames[0], p1));
    } else {
      ++misses;
    }
  }
  std::printf("FCL vs analytic segment–primitive intersection: %d hits, %d misses, all agree\n", hits, misses);
  EXPECT_GT(hits, 150);
  EXPECT_GT(misses, 150);
}

TEST(PathCollision, OwnObstacleOnlyWhenTheAnalyticPathCrossesIt) {
  REQUIRE_FCL();
  const double R = 0.025;
  const std::vector<BodyFrame> frames{BodyFrame{}};
  // Wrapped: the tangent segments touch the cylinder but do not enter it.
  PathDefinition p;
  p.elements = {FixedPoint{0, Vec3(-3 * R, 0.2 * R, 0)}, CylinderObstacle{0, Vec3::Zero(), Mat3::Identity(), 2 * R},
                FixedPoint{0, Vec3(3 * R, -0.3 * R, 0.02)}};
  PathState s = evaluatePath(p, frames);
  EXPECT_EQ(s.obstacles[0].status, ObstacleStatus::kWrapped);
  EXPECT_TRUE(findPathIntersections(p, s, frames, {}).empty());
  // The half-turn rule leaves the path straight through the cylinder: reported.
  p.elements = {FixedPoint{0, Vec3(1.2 * R, 1.5 * R, 0)}, CylinderObstacle{0, Vec3::Zero(), Mat3::Identity(), 2 * R},
                FixedPoint{0, Vec3(0.2 * R, -1.5 * R, 0)}};
  s = evaluatePath(p, frames);
  if (s.obstacles[0].status == ObstacleStatus::kWrongSide) {
    const auto x = findPathIntersections(p, s, frames, {});
    ASSERT_EQ(x.size(), 1u);
    EXPECT_EQ(x[0].target, PathIntersection::Target::kOwnObstacle);
    EXPECT_EQ(x[0].index, 1);
    EXPECT_GT(x[0].depth, 0.0);
  }
  // A via point placed behind a sphere: the segment to it runs through the sphere, which
  // acts on another segment of the path only.
  PathDefinition v;
  v.elements = {FixedPoint{0, Vec3(-3 * R, 0, 0)}, FixedPoint{0, Vec3(3 * R, 0.1 * R, 0)},
                SphereObstacle{0, Vec3(0, 0, 0), 2 * R}, FixedPoint{0, Vec3(3 * R, 3 * R, 0)}};
  s = evaluatePath(v, frames);
  const auto xv = findPathIntersections(v, s, frames, {});
  ASSERT_EQ(xv.size(), 1u);
  EXPECT_EQ(xv[0].segment, 0);
  EXPECT_EQ(xv[0].index, 2);
  // Random wrapped paths over every obstacle type: no own-obstacle hit.
  std::mt19937 rng(4);
  int wrapped = 0;
  for (int i = 0; i < 300; ++i) {
    const Vec3 a = 3 * R * test::randomVec3(rng).normalized(), b = 3 * R * test::randomVec3(rng).normalized();
    for (int kind = 0; kind < 3; ++kind) {
      PathDefinition q;
      PathElement o = kind == 0   ? PathElement(SphereObstacle{0, Vec3::Zero(), 2 * R})
                      : kind == 1 ? PathElement(CylinderObstacle{0, Vec3::Zero(), Mat3::Identity(), 2 * R})
                                  : PathElement(StubObstacle{0, Vec3::Zero(), Mat3::Identity(), 2 * R});
      q.elements = {FixedPoint{0, a}, o, FixedPoint{0, b}};
      const PathState st = evaluatePath(q, frames);
      if (st.obstacles[0].status != ObstacleStatus::kWrapped) continue;
      ++wrapped;
      EXPECT_TRUE(findPathIntersections(q, st, frames, {}).empty()) << i << " kind " << kind;
    }
  }
  EXPECT_GT(wrapped, 200);
}

TEST(PathCollision, PrimitiveContactsBetweenBodies) {
  REQUIRE_FCL();
  const std::vector<BodyFrame> frames{BodyFrame{}, BodyFrame::fromPose(Vec3(0.03, 0, 0), Vec4(1, 0, 0, 0))};
  const std::vector<BonePrimitive> prims{BonePrimitive::sphere("glenosphere", 0, Vec3::Zero(), 0.018),
                                         BonePrimitive::sphere("humeral cup", 1, Vec3::Zero(), 0.015),
                                         BonePrimitive::sphere("same body", 0, Vec3(-0.01, 0, 0), 0.01)};
  const auto c = findPrimitiveContacts(prims, frames);
  ASSERT_EQ(c.size(), 1u);  // the same-body pair is not a contact
  EXPECT_EQ(c[0].first, 0);
  EXPECT_EQ(c[0].second, 1);
  EXPECT_NEAR(c[0].depth, 0.018 + 0.015 - 0.03, 1e-6);
}

TEST(PathCollision, ShoulderPrimitivesOfTheQuentalModel) {
  const Model model = loadModel("quental2012");
  const std::vector<BonePrimitive> prims = shoulderBonePrimitives(model);
  ASSERT_EQ(prims.size(), 3u);
  EXPECT_EQ(prims[0].name, "humeral head");
  EXPECT_EQ(prims[1].name, "humeral shaft");
  EXPECT_EQ(prims[2].name, "rib cage");
  EXPECT_EQ(prims[2].body, *model.findBody("RibCage"));
  if (!collisionChecksAvailable()) return;
  // At the reference pose the bones themselves do not overlap.
  Workspace ws(model);
  setPositions(model, ws, model.referencePositions());
  EXPECT_TRUE(findPrimitiveContacts(prims, ws.frames).empty());
  // A straight line from the sternum through the humeral head is caught.
  const Vec3 head = ws.frames[prims[0].body].pointToGlobal(prims[0].p_BC_B);
  PathDefinition p;
  p.elements = {FixedPoint{kGround, Vec3(0.02, -0.05, 0.03)},
                FixedPoint{kGround, head + (head - Vec3(0.02, -0.05, 0.03)).normalized() * 0.05}};
  const PathState s = evaluatePath(p, ws.frames);
  const auto x = findPathIntersections(p, s, ws.frames, prims);
  bool head_hit = false;
  for (const auto& h : x) head_hit |= h.name == "humeral head";
  EXPECT_TRUE(head_hit);
}

}  // namespace
