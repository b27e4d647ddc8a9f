// The polyline a muscle path is drawn as: its points in path order (fixed points and the contact
// points of PathState) with every arc that lies on an obstacle's surface sampled, so that a
// drawing follows the surface instead of cutting a chord through the bone the obstacle stands
// for. For display only: lengths and derivatives come from PathState, never from this.
//
// Arcs: a sphere's is the great circle between its two contact points; a cylinder's the helix
// about the axis in the obstacle's wrapping sense (the sign of the diameter, cylinder_wrap.hpp),
// z linear in the angle; a double cylinder's one helix per part; a stub's a helix on its
// cylinder part (obstacle z < 0) and a great circle on its cap. The points between an
// obstacle's last contact point and the next fixed point stay straight, as in the method.
// OpenSim wrap objects are drawn through their points without sampling.
//
// Units: metres, global frame.
#pragma once

#include <vector>

#include "geometry/path_definition.hpp"
#include "geometry/path_state.hpp"
#include "multibody/body_frame.hpp"

namespace girdle {

/// The drawn points of `state` (evaluated at `frames`, one per body of the model): every
/// PathState point in order, and between two contact points of one obstacle part interior
/// samples no more than `max_step_rad` apart in angle.
std::vector<Vec3> pathPolyline(const PathDefinition& path, const PathState& state, const std::vector<BodyFrame>& frames,
                               double max_step_rad = 0.17);

}  // namespace girdle
