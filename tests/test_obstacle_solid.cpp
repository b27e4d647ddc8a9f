// geometry/obstacle_solid.hpp: each obstacle's solid and its surface distance, and that the
// wrapping code agrees with it about which end points lie inside (kEndPointInside): the
// collision checks and the variants' clearance ask the same solid.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/obstacle_solid.hpp"
#include "geometry/path_evaluation.hpp"

namespace girdle {
namespace {

// One body, turned 0.6 rad about x and moved off the origin.
std::vector<BodyFrame> turnedBody() {
  return {BodyFrame::fromPose(Vec3(0.1, -0.2, 0.3), Vec4(std::cos(0.3), std::sin(0.3), 0.0, 0.0))};
}

const Vec3 kCentre_B(0.0, 0.01, 0.05);

CylinderObstacle cylinder(double diameter, const Vec3& offset_B = Vec3::Zero()) {
  return {0, kCentre_B + offset_B, Mat3::Identity(), diameter};
}

// The second cylinder of the double one well off the path of the test below.
std::vector<PathElement> everyObstacle() {
  return {SphereObstacle{0, kCentre_B, 0.04}, cylinder(-0.04),
          DoubleCylinderObstacle{cylinder(0.04), cylinder(0.02, Vec3(-0.3, 0.25, 0.0))},
          StubObstacle{0, kCentre_B, Mat3::Identity(), 0.04}};
}

TEST(ObstacleSolid, SurfaceDistanceOfEachShape) {
  const BodyPoses poses(turnedBody());
  const auto at = [&](const Vec3& offset_B) { return poses.toGlobal(0, kCentre_B + offset_B); };
  const auto only = [&](const PathElement& e) {
    const std::vector<ObstacleSolid> s = obstacleSolids(e, poses);
    EXPECT_EQ(s.size(), 1u);
    return s.at(0);
  };
  EXPECT_TRUE(obstacleSolids(FixedPoint{0, Vec3::Zero()}, poses).empty());

  const ObstacleSolid sphere = only(SphereObstacle{0, kCentre_B, 0.04});
  EXPECT_EQ(sphere.shape, ObstacleSolid::Shape::kSphere);
  EXPECT_NEAR(sphere.surfaceDistance(at(Vec3(0.0, 0.03, 0.04))), 0.03, 1e-14);
  EXPECT_NEAR(sphere.surfaceDistance(at(Vec3::Zero())), -0.02, 1e-14);

  const ObstacleSolid cyl = only(cylinder(-0.04));  // the sense does not change the solid
  EXPECT_EQ(cyl.radius, 0.02);
  EXPECT_NEAR(cyl.surfaceDistance(at(Vec3(0.05, 0.0, 10.0))), 0.03, 1e-14);
  EXPECT_NEAR(cyl.surfaceDistance(at(Vec3(0.0, 0.0, -3.0))), -0.02, 1e-14);

  const ObstacleSolid stub = only(StubObstacle{0, kCentre_B, Mat3::Identity(), 0.04});
  EXPECT_NEAR(stub.surfaceDistance(at(Vec3(0.0, 0.0, 0.05))), 0.03, 1e-14);   // the cap side: the sphere
  EXPECT_NEAR(stub.surfaceDistance(at(Vec3(0.05, 0.0, -0.3))), 0.03, 1e-14);  // below: the cylinder
  EXPECT_NEAR(stub.surfaceDistance(at(Vec3(0.0, 0.0, -0.3))), -0.02, 1e-14);

  const std::vector<ObstacleSolid> two = obstacleSolids(DoubleCylinderObstacle{cylinder(0.04), cylinder(0.02)}, poses);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[0].part, 0);
  EXPECT_EQ(two[1].part, 1);
  EXPECT_EQ(two[0].radius, 0.02);
  EXPECT_EQ(two[1].radius, 0.01);
}

TEST(ObstacleSolid, InsideForTheSolidIsInsideForTheWrap) {
  const std::vector<BodyFrame> frames = turnedBody();
  const BodyPoses poses(frames);
  for (const PathElement& obstacle : everyObstacle()) {
    const ObstacleSolid first = obstacleSolids(obstacle, poses).at(0);
    for (const double depth : {-1e-3, 1e-3}) {
      // The origin just inside or just outside the (first) solid, on its x axis; the
      // insertion far outside.
      const Vec3 origin_G = first.centre_G + (first.radius + depth) * first.R_GO.col(0);
      ASSERT_NEAR(first.surfaceDistance(origin_G), depth, 1e-12);
      PathDefinition path;
      path.name = elementKindName(obstacle);
      path.elements = {FixedPoint{kGround, origin_G}, obstacle,
                       FixedPoint{kGround, first.centre_G + 0.5 * first.R_GO.col(1)}};
      const PathState s = evaluatePath(path, frames);
      ASSERT_EQ(s.obstacles.size(), 1u);
      EXPECT_EQ(s.obstacles[0].part_status[0] == ObstacleStatus::kEndPointInside, depth < 0.0)
          << path.name << " " << depth << ": " << toString(s.obstacles[0].part_status[0]);
    }
  }
}

}  // namespace
}  // namespace girdle
