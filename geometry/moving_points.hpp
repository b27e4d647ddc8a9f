// OpenSim's MovingPathPoints at one pose: where they are, and what their own motion adds to a
// path's length derivative (docs/osim-import.md, "Moving path points").
//
// Location. Each moving point follows one coordinate x of a joint; x is recovered from the
// frames of that joint's two bodies (multibody/joint_coordinate_inverse.hpp), once per joint
// and path evaluation, and the point's location in its body is f(clamp(x)) + shift
// (path_definition.hpp, MovingPoint). The path is then evaluated as if the point were fixed
// there: length, points, wraps, and the gradient terms of every point fixed to its body.
//
// The point's own motion. Moving x by δx with the bodies held moves the point by
// δp = R_GB f'(x) δx (f' at the unclamped x, as OpenSim's MovingPathPoint::getdPointdQ), which
// changes the length by (u_in − u_out)·δp, u_in and u_out the unit vectors of the straight
// segments into and out of the point. OpenSim's generalised force of a tension T
// (GeometryPath::addInEquivalentForces, opensim-core 4.x) applies the forces along the
// segments at their points on their bodies and, for a moving point, the mobility force
// T u·δp/δx on the coordinate's speed — but only on segments whose two points lie on different
// bodies: a segment within one body is skipped whole. girdle follows it: force_derivative sums
// the segments between different bodies, length_derivative all of them (OpenSim's lengthening
// speed differentiates every segment, MovingPathPoint::getVelocity). So the generalised force
// of a unit tension is −∂L/∂v except for the moving terms of segments inside one body; in the
// thoracoscapular LatissimusDorsi paths (two moving points on the thorax between thorax points,
// the insertion on the humerus) that is every moving term but the one of the last thorax point
// when no wrap sits between it and the humerus. The mobility force acts on OpenSim's speed of
// the coordinate (its rate for a CustomJoint), as a Cartesian force Sᵀ along the speed's row S.
#pragma once

#include <vector>

#include "geometry/path_definition.hpp"
#include "geometry/path_state.hpp"

namespace girdle {

/// The location of a moving point in its (girdle) body frame at coordinate value x (clamped to
/// the point's range), and its derivative with respect to x at x unclamped.
Vec3 movingPointLocation(const MovingPoint& point, double x);
Vec3 movingPointDerivative(const MovingPoint& point, double x);

/// The definition with every moving point fixed where it is at the pose `frames` (without the
/// moving points themselves); `fits` receives the coordinates of each coordinate source.
PathDefinition placeMovingPoints(const PathDefinition& path, const std::vector<BodyFrame>& frames,
                                 std::vector<JointCoordinateFit>& fits);

/// Appends to `state` (evaluated on the placed definition) one CoordinateLengthTerm per
/// followed coordinate whose moving points change the length.
void addMovingPointTerms(const PathDefinition& path, const std::vector<JointCoordinateFit>& fits,
                         const std::vector<BodyFrame>& frames, PathState& state);

}  // namespace girdle
