// A muscle path with OpenSim wrap objects at one pose, by OpenSim's path rules
// (GeometryPath::applyWrapObjects, as documented in docs/osim-import.md; girdle's own code).
//
// The path starts as the straight line through its fixed points. Each PathWrap, in the
// file's order, is applied to the current path: its own two tangent points (if any) are
// removed, then every segment between the range's first and last fixed point (tangent
// points of other wraps included, except a segment joining the two tangent points of one
// wrap) is offered to the object (opensim_wrap.hpp). The first segment the object
// penetrates is taken; otherwise, of the segments it bends for a quadrant, the one whose
// length grows least. The two tangent points are inserted into that segment; they are fixed
// to the wrap object's body. With two or more wraps this is repeated (up to 8 passes) until
// the length changes by less than 0.5 mm between passes; after the first pass, if the first
// wrap did not wrap and the second had an end point inside, the two swap order.
//
// Derivative. The length's variation is taken as Σ_segments u·(δB − δA) with every path
// point (tangent points included) moving with its body. This is exactly the generalised
// force OpenSim applies for a unit tension (forces along the straight segments at their end
// points), so moment arms agree with OpenSim's. For the cylinder and sphere, whose wraps are
// geodesics, it is also −∂L/∂q (the envelope theorem); for the ellipsoid's planar section
// it is not exactly (as in OpenSim).
#pragma once

#include <vector>

#include "geometry/path_definition.hpp"
#include "geometry/path_state.hpp"

namespace girdle {

/// The path at the pose given by `frames`; `path.opensim_wraps` must be non-empty and every
/// element a FixedPoint (validatePath).
PathState evaluateOsimPath(const PathDefinition& path, const std::vector<BodyFrame>& frames);

}  // namespace girdle
