// What an obstacle of a muscle path is doing at one pose: the status values of the
// obstacle-set method (Garner & Pandy 2000) as girdle reports them.
//
// Every obstacle acts on the straight segment between the fixed path points (origin, via
// point or insertion) just before and just after it. At any pose the obstacle is in exactly
// one of the states below. The length of the path is continuous along a smooth motion
// except where the status changes to or from kWrongSide or kNoSolution (see
// docs/wrapping.md, "Continuity"); a change between kNoContact and kWrapped (lift-off) is
// C¹, one into or out of kEndPointInside is C⁰.
#pragma once

#include <string_view>

namespace girdle {

enum class ObstacleStatus {
  /// The straight segment clears the obstacle (on the side the prescribed sense allows).
  kNoContact,
  /// The path wraps over the obstacle: straight, surface geodesic, straight.
  kWrapped,
  /// A bounding point lies inside the obstacle. The path is continued from the point's
  /// nearest surface point (the radial distance is added to the length); no NaN, but the
  /// geometry is not physical: fix the model or the motion.
  kEndPointInside,
  /// The prescribed sense cannot be honoured: wrapping that way would take more than half a
  /// turn (Garner & Pandy's 180° rule) or would leave the obstacle on the wrong side. The
  /// path is left straight and may cross the obstacle. The length jumps when this status
  /// starts or ends.
  kWrongSide,
  /// No consistent wrap was found (an iterative solve failed). The path is left straight.
  /// Should not happen; report it with the pose.
  kNoSolution,
};

/// Which surfaces of a sphere-capped cylinder ("stub") the path touches.
enum class StubContact { kNone, kCylinder, kCap, kCylinderAndCap };

/// "no_contact", "wrapped", "end_point_inside", "wrong_side", "no_solution".
std::string_view toString(ObstacleStatus status);
/// "none", "cylinder", "cap", "cylinder_and_cap".
std::string_view toString(StubContact contact);

/// True for the statuses in which the path touches the obstacle's surface.
inline bool touchesSurface(ObstacleStatus s) {
  return s == ObstacleStatus::kWrapped || s == ObstacleStatus::kEndPointInside;
}

}  // namespace girdle
