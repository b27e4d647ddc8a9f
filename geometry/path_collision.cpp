#include "geometry/path_collision.hpp"

#include <stdexcept>

#ifdef GIRDLE_WITH_FCL
#include <fcl/fcl.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <variant>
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

struct Pose {
  Vec3 r = Vec3::Zero();
  Mat3 R = Mat3::Identity();
};

Pose poseOf(const std::vector<BodyFrame>& frames, int body) {
  if (body == kGround) return {};
  const BodyFrame& f = frames[body];
  return {f.r_GB_G, f.R_GB / f.p_GB.squaredNorm()};
}

fcl::Transform3d transform(const Vec3& origin_G, const Mat3& R_G) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.linear() = R_G;
  t.translation() = origin_G;
  return t;
}

// A solid in the global frame: its FCL geometry and pose, and a point-inside test.
struct Solid {
  Geometry geometry;
  fcl::Transform3d tf;
  enum class Kind { kSphere, kInfiniteCylinder, kStub, kCapsule, kEllipsoid } kind;
  Vec3 centre_G;
  Mat3 R_G;
  double radius = 0.0, length = 0.0;
  Vec3 semi_axes = Vec3::Zero();

  bool contains(const Vec3& p_G) const {
    const Vec3 u = R_G.transpose() * (p_G - centre_G);
    const double tol = 1e-12;
    switch (kind) {
      case Kind::kSphere: return u.norm() < radius - tol;
      case Kind::kInfiniteCylinder: return std::hypot(u.x(), u.y()) < radius - tol;
      case Kind::kStub: return (u.z() >= 0.0 ? u.norm() : std::hypot(u.x(), u.y())) < radius - tol;
      case Kind::kCapsule: {
        const double z = std::clamp(u.z(), -0.5 * length, 0.5 * length);
        return (u - Vec3(0, 0, z)).norm() < radius - tol;
      }
      case Kind::kEllipsoid: return u.cwiseQuotient(semi_axes).norm() < 1.0 - tol;
    }
    return false;
  }
};

Solid sphereSolid(const Vec3& c_G, double r) {
  Solid s;
  s.kind = Solid::Kind::kSphere;
  s.geometry = std::make_shared<fcl::Sphered>(r);
  s.centre_G = c_G;
  s.R_G = Mat3::Identity();
  s.radius = r;
  s.tf = transform(c_G, Mat3::Identity());
  return s;
}

Solid cylinderSolid(const Vec3& c_G, const Mat3& R_G, double r, double length) {
  Solid s;
  s.kind = Solid::Kind::kInfiniteCylinder;
  s.geometry = std::make_shared<fcl::Cylinderd>(r, length);
  s.centre_G = c_G;
  s.R_G = R_G;
  s.radius = r;
  s.tf = transform(c_G, R_G);
  return s;
}

Solid stubSolid(const Vec3& c_G, const Mat3& R_G, double r, double length) {
  Solid s;
  s.kind = Solid::Kind::kStub;
  // fcl::Capsule is centred with its caps at ±length/2 along z: shift it so that the upper
  // cap is centred at the stub's centre.
  s.geometry = std::make_shared<fcl::Capsuled>(r, length);
  s.centre_G = c_G;
  s.R_G = R_G;
  s.radius = r;
  s.tf = transform(c_G - 0.5 * length * R_G.col(2), R_G);
  return s;
}

Solid primitiveSolid(const BonePrimitive& p, const std::vector<BodyFrame>& frames) {
  const Pose pose = poseOf(frames, p.body);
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
  if (a.kind == PathPointKind::kContactFirst) return b.kind == PathPointKind::kContactLast || b.kind == PathPointKind::kSeam;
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
  std::vector<NamedSolid> solids;
  if (options.check_own_obstacles) {
    for (std::size_t k = 0; k < path.elements.size(); ++k) {
      const std::string name = "element " + std::to_string(k + 1) + " (" + elementKindName(path.elements[k]) + ")";
      const int kk = static_cast<int>(k);
      auto addCylinder = [&](const CylinderObstacle& c, int part) {
        const Pose p = poseOf(frames, c.body);
        const double r = 0.5 * std::abs(c.diameter) - options.obstacle_shrink;
        if (r > 0.0)
          solids.push_back({cylinderSolid(p.r + p.R * c.p_BO_B, p.R * c.R_BO, r, options.cylinder_length),
                            PathIntersection::Target::kOwnObstacle, kk, part, name});
      };
      std::visit(
          [&](const auto& e) {
            using T = std::decay_t<decltype(e)>;
            if constexpr (std::is_same_v<T, SphereObstacle>) {
              const Pose p = poseOf(frames, e.body);
              const double r = 0.5 * std::abs(e.diameter) - options.obstacle_shrink;
              if (r > 0.0)
                solids.push_back({sphereSolid(p.r + p.R * e.p_BO_B, r), PathIntersection::Target::kOwnObstacle, kk, 0, name});
            } else if constexpr (std::is_same_v<T, CylinderObstacle>) {
              addCylinder(e, 0);
            } else if constexpr (std::is_same_v<T, DoubleCylinderObstacle>) {
              addCylinder(e.first, 0);
              addCylinder(e.second, 1);
            } else if constexpr (std::is_same_v<T, StubObstacle>) {
              const Pose p = poseOf(frames, e.body);
              const double r = 0.5 * std::abs(e.diameter) - options.obstacle_shrink;
              if (r > 0.0)
                solids.push_back({stubSolid(p.r + p.R * e.p_BO_B, p.R * e.R_BO, r, options.stub_length),
                                  PathIntersection::Target::kOwnObstacle, kk, 0, name});
            }
          },
          path.elements[k]);
    }
  }
  for (std::size_t i = 0; i < primitives.size(); ++i)
    solids.push_back({primitiveSolid(primitives[i], frames), PathIntersection::Target::kPrimitive,
                      static_cast<int>(i), 0, primitives[i].name});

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
  std::vector<Solid> solids;
  for (const BonePrimitive& p : primitives) solids.push_back(primitiveSolid(p, frames));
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
