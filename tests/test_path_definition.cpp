// Path definitions: validation errors name the path, the element and the field; the
// obstacle-frame helper; a path of via points only is the sum of its segments.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/path_evaluation.hpp"
#include "multibody/model_error.hpp"

using namespace girdle;

namespace {

PathDefinition simple() {
  PathDefinition p;
  p.name = "DLTa";
  p.elements = {FixedPoint{0, Vec3(0.07, 0.02, 0.02)},
                StubObstacle{0, Vec3(0.05, -0.02, 0.0), Mat3::Identity(), 0.0926},
                FixedPoint{1, Vec3(-0.006, 0.037, 0.034)}};
  return p;
}

void expectError(const PathDefinition& p, const std::string& element, const std::string& field) {
  try {
    validatePath(p, 2);
    FAIL() << "no error for " << element << " / " << field;
  } catch (const ModelError& e) {
    EXPECT_EQ(e.element(), element);
    EXPECT_EQ(e.field(), field);
  }
}

TEST(PathDefinition, ValidationNamesTheElement) {
  EXPECT_NO_THROW(validatePath(simple(), 2));
  PathDefinition p = simple();
  std::get<StubObstacle>(p.elements[1]).diameter = 0.0;
  expectError(p, "path DLTa, element 2 (stub)", "diameter");
  p = simple();
  std::get<StubObstacle>(p.elements[1]).R_BO(0, 0) = -1.0;  // left-handed
  expectError(p, "path DLTa, element 2 (stub)", "axes");
  p = simple();
  std::get<FixedPoint>(p.elements[2]).body = 5;
  expectError(p, "path DLTa, element 3 (fixed point)", "body");
  p = simple();
  p.elements.insert(p.elements.begin() + 1, SphereObstacle{0, Vec3::Zero(), 0.05});
  expectError(p, "path DLTa, element 2 (sphere)", "position in path");
  p = simple();
  p.elements.erase(p.elements.begin());
  expectError(p, "path DLTa, element 1 (stub)", "kind");
  p = simple();
  p.element_labels = {"origin (line 10)", "stub (line 11)", "insertion (line 12)"};
  std::get<StubObstacle>(p.elements[1]).diameter = std::nan("");
  expectError(p, "path DLTa, stub (line 11)", "diameter");
  p = simple();
  DoubleCylinderObstacle dc;
  dc.first = CylinderObstacle{0, Vec3::Zero(), Mat3::Identity(), 0.1};
  dc.second = CylinderObstacle{1, Vec3::Zero(), 2.0 * Mat3::Identity(), 0.1};
  p.elements[1] = dc;
  expectError(p, "path DLTa, element 2 (double cylinder)", "second cylinder axes");
}

TEST(PathDefinition, ObstacleFrameFromPrintedAxes) {
  // TRClg's second cylinder: x and y printed, z completed as x × y.
  const Vec3 x(-0.597712, 0.801133, 0.030436), y(-0.790585, -0.595295, 0.143522);
  double dev = 1.0;
  const Mat3 R = obstacleFrameFromAxes(x, y, x.cross(y), &dev);
  EXPECT_LT((R.transpose() * R - Mat3::Identity()).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-15);
  EXPECT_LT(dev, 1e-6);
  // LTDt's first cylinder as printed (x sign typo): a large deviation tells the caller.
  const Mat3 bad = obstacleFrameFromAxes(Vec3(0.982399, 0.041482, 0.182131), Vec3(0.184377, 0.371728, 0.909848),
                                         Vec3(-0.029961, 0.927415, -0.372833), &dev);
  EXPECT_GT(dev, 1.0);
  EXPECT_NEAR(bad.determinant(), 1.0, 1e-12);
  EXPECT_THROW(obstacleFrameFromAxes(Vec3(0, 0, 1), Vec3(0, 1, 0), Vec3(0, 0, 2)), std::invalid_argument);
}

TEST(PathDefinition, ViaPointsOnlyIsTheSumOfSegments) {
  std::vector<BodyFrame> frames{BodyFrame::fromPose(Vec3(0.1, 0, 0), Vec4(1, 0, 0, 0)),
                                BodyFrame::fromPose(Vec3(0, 0.2, 0), Vec4(std::cos(0.3), 0, 0, std::sin(0.3)))};
  PathDefinition p;
  p.elements = {FixedPoint{kGround, Vec3(0, 0, 0)}, FixedPoint{0, Vec3(0, 0.1, 0)}, FixedPoint{1, Vec3(0.05, 0, 0.1)},
                FixedPoint{1, Vec3(0.1, 0.0, 0.1)}};
  validatePath(p, 2);
  const PathState s = evaluatePath(p, frames);
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < s.points.size(); ++i) sum += (s.points[i + 1].p_GP_G - s.points[i].p_GP_G).norm();
  EXPECT_NEAR(s.length, sum, 1e-16);
  EXPECT_EQ(s.points.size(), 4u);
  EXPECT_TRUE(s.obstacles.empty());
  EXPECT_NEAR(s.length, std::sqrt(0.1 * 0.1 + 0.1 * 0.1) + (s.points[2].p_GP_G - s.points[1].p_GP_G).norm() + 0.05,
              1e-16);
  // Terms on the ground are dropped.
  for (const LengthGradientTerm& t : s.gradient) EXPECT_GE(t.body, 0);
}

}  // namespace
