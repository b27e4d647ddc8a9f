#include "geometry/obstacle_solid.hpp"

#include <cmath>

#include "geometry/overloaded.hpp"

namespace girdle {

double ObstacleSolid::surfaceDistance(const Vec3& p_G) const {
  const Vec3 d = p_G - centre_G;
  const Vec3 z = R_GO.col(2).normalized();
  const double along = d.dot(z);
  const double from_centre = d.norm() - radius;
  const double from_axis = (d - along * z).norm() - radius;
  switch (shape) {
    case Shape::kSphere: return from_centre;
    case Shape::kCylinder: return from_axis;
    case Shape::kStub: return along >= 0.0 ? from_centre : from_axis;
  }
  return from_centre;
}

const char* toString(ObstacleSolid::Shape shape) {
  switch (shape) {
    case ObstacleSolid::Shape::kSphere: return "sphere";
    case ObstacleSolid::Shape::kCylinder: return "cylinder";
    case ObstacleSolid::Shape::kStub: return "stub";
  }
  return "?";
}

std::vector<ObstacleSolid> obstacleSolids(const PathElement& element, const BodyPoses& poses) {
  using Shape = ObstacleSolid::Shape;
  auto solid = [&](Shape shape, int part, int body, const Vec3& p_BO_B, const Mat3& R_BO, double diameter) {
    return ObstacleSolid{shape, part, poses.toGlobal(body, p_BO_B), poses.pose(body).R * R_BO,
                         0.5 * std::abs(diameter)};
  };
  auto cylinder = [&](const CylinderObstacle& c, int part) {
    return solid(Shape::kCylinder, part, c.body, c.p_BO_B, c.R_BO, c.diameter);
  };
  return std::visit(
      Overloaded{[](const FixedPoint&) { return std::vector<ObstacleSolid>{}; },
                 [&](const SphereObstacle& s) {
                   return std::vector{solid(Shape::kSphere, 0, s.body, s.p_BO_B, Mat3::Identity(), s.diameter)};
                 },
                 [&](const CylinderObstacle& c) { return std::vector{cylinder(c, 0)}; },
                 [&](const DoubleCylinderObstacle& d) {
                   return std::vector{cylinder(d.first, 0), cylinder(d.second, 1)};
                 },
                 [&](const StubObstacle& s) {
                   return std::vector{solid(Shape::kStub, 0, s.body, s.p_BO_B, s.R_BO, s.diameter)};
                 }},
      element);
}

}  // namespace girdle
