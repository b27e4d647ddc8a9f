#include "geometry/path_collision.hpp"

#include <stdexcept>

#ifdef GIRDLE_WITH_FCL
#include <fcl/fcl.h>

#include <algorithm>
#include <memory>

#include "geometry/obstacle_solid.hpp"
#endif

namespace girdle {

#ifndef GIRDLE_WITH_FCL

bool collisionChecksAvailable() { return false; }

std::vector<PathIntersection> findPathIntersections(const PathDefinition&, const PathState&,
                                                    const std::vector<BodyFrame>&, const std::vector<BonePrimitive>&,
                                                    const CollisionCheckOptions&) {
  throw std::logic_error("findPathIntersections: girdle was built without FCL (GIRDLE_WITH_FCL)");
}

std::vector<PrimitiveContact> findPrimitiveContacts(const std::vector<BonePrimitive>&, const std::vector<BodyFrame>&) {
  throw std::logic_error("findPrimitiveContacts: girdle was built without FCL (GIRDLE_WITH_FCL)");
}

#else

namespace {

using Geometry = std::shared_ptr<fcl::CollisionGeometryd>;

fcl::Transform3d transform(const Vec3& origin_G, const Mat3& R_G) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.linear() = R_G;
  t.translation() = origin_G;
  return t;
}

// A solid in the global frame: its FCL geometry and pose, and a point-inside test (for a
// path's own obstacles, the obstacle's surface distance).
struct Solid {
  Geometry geometry;
  fcl::Transform3d tf;
  enum class Kind { kObstacle, kSphere, kCapsule, kEllipsoid } kind;
  ObstacleSolid obstacle;  // kObstacle
  Vec3 centre_G;
  Mat3 R_G;
  double radius = 0.0, length = 0.0;
  Vec3 semi_axes = Vec3::Zero();

  bool contains(const Vec3& p_G) const {
    const double tol = 1e-12;
    if (kind == Kind::kObstacle) return obstacle.surfaceDistance(p_G) < -tol;
    const Vec3 u = R_G.transpose() * (p_G - centre_G);
    switch (kind) {
      case Kind::kObstacle: break;  // above
      case Kind::kSphere: return u.norm() < radius - tol;
      case Kind::kCapsule: {
        const double z = std::clamp(u.z(), -0.5 * length, 0.5 * length);
        return (u - Vec3(0, 0, z)).norm() < radius - tol;
      }
      case Kind::kEllipsoid: return u.cwiseQuotient(semi_axes).norm() < 1.0 - tol;
    }
    return false;
  }
};

/// An obstacle's solid for FCL: the sphere and cylinder centred on the obstacle centre, the
/// cylinder `cylinder_length` long (FCL has no infinite one); the stub a capsule
/// `stub_length` long whose upper cap is centred on the stub's centre (fcl::Capsule is
/// centred, caps at ±length/2 along z).
Solid obstacleSolid(const ObstacleSolid& o, const CollisionCheckOptions& options) {
  Solid s;
  s.kind = Solid::Kind::kObstacle;
  s.obstacle = o;
  switch (o.shape) {
    case ObstacleSolid::Shape::kSphere:
      s.geometry = std::make_shared<fcl::Sphered>(o.radius);
      s.tf = transform(o.centre_G, Mat3::Identity());
      break;
    case ObstacleSolid::Shape::kCylinder:
      s.geometry = std::make_shared<fcl::Cylinderd>(o.radius, options.cylinder_length);
      s.tf = transform(o.centre_G, o.R_GO);
      break;
    case ObstacleSolid::Shape::kStub:
      s.geometry = std::make_shared<fcl::Capsuled>(o.radius, options.stub_length);
      s.tf = transform(o.centre_G - 0.5 * options.stub_length * o.R_GO.col(2), o.R_GO);
      break;
  }
  return s;
}

Solid primitiveSolid(const BonePrimitive& p, const BodyPoses& poses) {
  const BodyPose& pose = poses.pose(p.body);
  Solid s;
  s.centre_G = pose.r + pose.R * p.p_BC_B;
  s.R_G = pose.R * p.R_BC;
  s.tf = transform(s.centre_G, s.R_G);
  switch (p.shape) {
    case BonePrimitive::Shape::kSphere:
      s.kind = Solid::Kind::kSphere;
      s.geometry = std::make_shared<fcl::Sphered>(p.radius);
      s.radius = p.radius;
      break;
    case BonePrimitive::Shape::kCapsule:
      s.kind = Solid::Kind::kCapsule;
      s.geometry = std::make_shared<fcl::Capsuled>(p.radius, p.length);
      s.radius = p.radius;
      s.length = p.length;
      break;
    case BonePrimitive::Shape::kEllipsoid:
      s.kind = Solid::Kind::kEllipsoid;
      s.geometry = std::make_shared<fcl::Ellipsoidd>(p.semi_axes.x(), p.semi_axes.y(), p.semi_axes.z());
      s.semi_axes = p.semi_axes;
      break;
  }
  return s;
}

struct Hit {
  bool hit = false;
  double depth = 0.0;
  Vec3 point = Vec3::Zero();
};

Hit collide(const Geometry& g1, const fcl::Transform3d& t1, const Geometry& g2, const fcl::Transform3d& t2) {
  fcl::CollisionObjectd o1(g1, t1), o2(g2, t2);
  fcl::CollisionRequestd request(1, true);
  fcl::CollisionResultd result;
  fcl::collide(&o1, &o2, request, result);
  Hit h;
  if (!result.isCollision()) return h;
  h.hit = true;
  if (result.numContacts() > 0) {
    const fcl::Contactd& c = result.getContact(0);
    h.depth = c.penetration_depth;
    h.point = c.pos;
  }
  return h;
}

bool joinedOverSurface(const PathPoint& a, const PathPoint& b) {
  if (a.element != b.element || a.part != b.part) return false;
  if (a.kind == PathPointKind::kContactFirst)
    return b.kind == PathPointKind::kContactLast || b.kind == PathPointKind::kSeam;
  return a.kind == PathPointKind::kSeam && b.kind == PathPointKind::kContactLast;
}

struct NamedSolid {
  Solid solid;
  PathIntersection::Target target;
  int index, part;
  std::string name;
};

}  // namespace

bool collisionChecksAvailable() { return true; }

std::vector<PathIntersection> findPathIntersections(const PathDefinition& path, const PathState& state,
                                                    const std::vector<BodyFrame>& frames,
                                                    const std::vector<BonePrimitive>& primitives,
                                                    const CollisionCheckOptions& options) {
  const BodyPoses poses(frames);
  std::vector<NamedSolid> solids;
  if (options.check_own_obstacles) {
    for (std::size_t k = 0; k < path.elements.size(); ++k) {
      const std::string name = "element " + std::to_string(k + 1) + " (" + elementKindName(path.elements[k]) + ")";
      for (ObstacleSolid o : obstacleSolids(path.elements[k], poses)) {
        o.radius -= options.obstacle_shrink;
        if (o.radius > 0.0)
          solids.push_back(
              {obstacleSolid(o, options), PathIntersection::Target::kOwnObstacle, static_cast<int>(k), o.part, name});
      }
    }
  }
  for (std::size_t i = 0; i < primitives.size(); ++i)
    solids.push_back({primitiveSolid(primitives[i], poses), PathIntersection::Target::kPrimitive, static_cast<int>(i),
                      0, primitives[i].name});

  std::vector<PathIntersection> out;
  for (std::size_t i = 0; i + 1 < state.points.size(); ++i) {
    const PathPoint& a = state.points[i];
    const PathPoint& b = state.points[i + 1];
    if (joinedOverSurface(a, b)) continue;
    const Vec3 d = b.p_GP_G - a.p_GP_G;
    const double len = d.norm();
    if (len < 1e-12) continue;
    const Mat3 R = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), d / len).toRotationMatrix();
    const Geometry seg = std::make_shared<fcl::Capsuled>(options.segment_radius, len);
    const fcl::Transform3d tf = transform(0.5 * (a.p_GP_G + b.p_GP_G), R);
    for (const NamedSolid& s : solids) {
      const Hit h = collide(seg, tf, s.solid.geometry, s.solid.tf);
      if (!h.hit) continue;
      PathIntersection x;
      x.segment = static_cast<int>(i);
      x.target = s.target;
      x.index = s.index;
      x.part = s.part;
      x.name = s.name;
      x.depth = h.depth;
      x.point_G = h.point;
      x.start_inside = s.solid.contains(a.p_GP_G);
      x.end_inside = s.solid.contains(b.p_GP_G);
      out.push_back(x);
    }
  }
  return out;
}

std::vector<PrimitiveContact> findPrimitiveContacts(const std::vector<BonePrimitive>& primitives,
                                                    const std::vector<BodyFrame>& frames) {
  const BodyPoses poses(frames);
  std::vector<Solid> solids;
  for (const BonePrimitive& p : primitives) solids.push_back(primitiveSolid(p, poses));
  std::vector<PrimitiveContact> out;
  for (std::size_t i = 0; i < solids.size(); ++i)
    for (std::size_t j = i + 1; j < solids.size(); ++j) {
      if (primitives[i].body == primitives[j].body) continue;
      const Hit h = collide(solids[i].geometry, solids[i].tf, solids[j].geometry, solids[j].tf);
      if (h.hit) out.push_back({static_cast<int>(i), static_cast<int>(j), h.depth, h.point});
    }
  return out;
}

#endif

}  // namespace girdle
