// What the analytic obstacle-set method cannot see: straight segments of a muscle path that
// pass through a solid — one of the path's own obstacles (possible by design: the 180° rule,
// an end point inside, a via point placed behind an obstacle) or a bone or implant primitive
// the path does not model (bone_primitives.hpp) — and contact between primitives (implant
// components in prosthesis studies). Collision queries are FCL's (Flexible Collision
// Library 0.7, GJK/EPA via libccd).
//
// Method. Each straight segment of an evaluated path (consecutive PathState points that are
// not joined over an obstacle surface) becomes an FCL capsule of radius segment_radius
// around the segment, and is tested against:
//   - the path's own obstacles as solids shrunk by obstacle_shrink (so that the tangent
//     segments, which touch them, do not count): sphere → fcl::Sphere; cylinder →
//     fcl::Cylinder of length cylinder_length centred at the obstacle centre (the analytic
//     cylinder is infinite); stub → fcl::Capsule whose upper cap is the stub's cap and whose
//     cylinder runs stub_length down −z;
//   - every bone primitive.
// Each hit reports the penetration depth FCL's EPA returns and whether the segment's end
// points lie inside the solid (an origin or insertion on a coarse bone primitive is often
// inside it; those hits are attachments rather than a path error).
//
// Frames: as evaluatePath (R_GB/|p|²); points and depths in the global frame, metres.
//
// Build: needs FCL (GIRDLE_WITH_FCL defined and the library linked); without it the
// functions throw std::logic_error.
#pragma once

#include <string>
#include <vector>

#include "geometry/bone_primitives.hpp"
#include "geometry/path_definition.hpp"
#include "geometry/path_state.hpp"

namespace girdle {

struct CollisionCheckOptions {
  double segment_radius = 1e-6;   // thickness given to a straight segment (m)
  double obstacle_shrink = 1e-5;  // own obstacles are tested with radius − this (m)
  double cylinder_length = 0.6;   // length of the finite stand-in for an infinite cylinder (m)
  double stub_length = 0.6;       // length of the stub's cylinder part (m)
  bool check_own_obstacles = true;
};

struct PathIntersection {
  enum class Target { kOwnObstacle, kPrimitive };
  int segment = 0;  // the straight segment PathState::points[segment] → [segment + 1]
  Target target = Target::kPrimitive;
  int index = 0;                                  // element index (own obstacle) or primitive index
  int part = 0;                                   // double cylinder: 0 first, 1 second
  std::string name;                               // primitive name, or "element k (kind)"
  double depth = 0.0;                             // penetration depth (m)
  Vec3 point_G = Vec3::Zero();                    // a contact point
  bool start_inside = false, end_inside = false;  // segment ends inside the solid
};

struct PrimitiveContact {
  int first = 0, second = 0;  // primitive indices
  double depth = 0.0;
  Vec3 point_G = Vec3::Zero();
};

/// True when girdle was built with FCL (the functions below work).
bool collisionChecksAvailable();

/// Every straight segment of `state` (evaluated from `path` at `frames`) that enters one of
/// the path's own obstacles or one of `primitives`.
std::vector<PathIntersection> findPathIntersections(const PathDefinition& path, const PathState& state,
                                                    const std::vector<BodyFrame>& frames,
                                                    const std::vector<BonePrimitive>& primitives,
                                                    const CollisionCheckOptions& options = {});

/// Pairs of primitives on different bodies that overlap (implant components, bone on bone).
std::vector<PrimitiveContact> findPrimitiveContacts(const std::vector<BonePrimitive>& primitives,
                                                    const std::vector<BodyFrame>& frames);

}  // namespace girdle
