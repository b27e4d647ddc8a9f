// The solid each obstacle of the obstacle set stands for, placed at one pose: what a path
// wraps over, seen as a volume. The collision checks give FCL these solids
// (path_collision.hpp) and the variants keep a path's fixed points outside them
// (variants/obstacle_clearance.hpp), both through surfaceDistance, so that they agree on
// what "inside an obstacle" means.
//
// A sphere: the distance from its centre. A cylinder: infinite along its z axis, the
// distance from the axis. A stub (sphere-capped cylinder, stub_wrap.hpp): the sphere on the
// cap side (z ≥ 0 in the obstacle frame), the cylinder below.
#pragma once

#include <vector>

#include "geometry/body_poses.hpp"
#include "geometry/path_definition.hpp"

namespace girdle {

struct ObstacleSolid {
  enum class Shape { kSphere, kCylinder, kStub };
  Shape shape = Shape::kSphere;
  int part = 0;                  ///< double cylinder: 0 = first (U), 1 = second (V)
  Vec3 centre_G = Vec3::Zero();  ///< the obstacle's printed centre, global frame (m)
  Mat3 R_GO = Mat3::Identity();  ///< the obstacle's axes in G (z: the cylinder axis; the body's for a sphere)
  double radius = 0.0;           ///< |diameter|/2 (m)

  /// Signed distance of p_G from the surface (m): > 0 outside, < 0 inside.
  double surfaceDistance(const Vec3& p_G) const;
};

/// "sphere", "cylinder", "stub".
const char* toString(ObstacleSolid::Shape shape);

/// The solids of one path element at `poses`: none for a fixed point, one per obstacle, two
/// (first, second) for a double cylinder.
std::vector<ObstacleSolid> obstacleSolids(const PathElement& element, const BodyPoses& poses);

}  // namespace girdle
