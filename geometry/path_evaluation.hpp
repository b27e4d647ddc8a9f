// Muscle-path kinematics at one pose: length, points, obstacle statuses, the generalised
// force of a unit tension, and the lengthening velocity.
//
// Theory. L(q) = Σ straight segments between consecutive fixed points + Σ obstacles
// ℓ_k(a_k, b_k), where each obstacle's ℓ_k is the exact shortest path from the fixed point
// before it to the one after it (sphere_wrap.hpp, cylinder_wrap.hpp, stub_wrap.hpp,
// double_cylinder_wrap.hpp). By the envelope theorem
//     ∂L/∂v · δv = Σ_segments u·(δB − δA),
// each straight segment's end points (fixed points and tangent points, the latter fixed to
// the obstacle's body) moving with their bodies: no derivative of the tangent points is
// needed. A muscle of tension F adds −F (∂L/∂v)ᵀ to the right-hand side g of
// M v̇ + Φ_vᵀλ = g; this is also −F times the row the length would contribute as a
// kinematic driver, so the two views agree. The lengthening velocity is L̇ = (∂L/∂v) v.
//
// Frames: positions read from BodyFrame (r_GB_G, R_GB); the rotation used is
// R_GB/|p_GB|², i.e. only the direction of the Euler parameters counts, which is R_GB itself
// for unit p and keeps the derivative consistent at non-unit p. Velocities: BodyTwist
// (ṙ global, ω' body frame). Units: m, m/s; generalised forces in N per N of tension
// (force, global frame; moment about the body origin, body frame, m).
//
// A definition with MovingPathPoints (geometry/moving_points.hpp) is evaluated with each point
// fixed where its coordinate puts it at this pose; the points' own motion along the coordinate
// enters the unit-tension force (as OpenSim's generalised force counts it) and the lengthening
// velocity (all of it) through PathState::coordinate_terms.
//
// A definition with OpenSim wrap objects (PathDefinition::opensim_wraps) is evaluated by
// OpenSim's rules instead (opensim_wrap_path.hpp); the result has the same form.
//
// Nothing is kept between calls: the result depends only on the definition and the frames.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "geometry/path_definition.hpp"
#include "geometry/path_state.hpp"
#include "multibody/workspace.hpp"

namespace girdle {

/// The path at the pose given by `frames` (one per model body, as Workspace::frames).
/// The definition is assumed valid (validatePath).
PathState evaluatePath(const PathDefinition& path, const std::vector<BodyFrame>& frames);
/// The same with the frames of the last setPositions.
inline PathState evaluatePath(const PathDefinition& path, const Workspace& ws) { return evaluatePath(path, ws.frames); }

/// One body's 6-block of a generalised force: (force, global frame; moment about the body
/// origin, body frame).
struct BodyForceBlock {
  int body = 0;
  Eigen::Matrix<double, 6, 1> force = Eigen::Matrix<double, 6, 1>::Zero();
};

/// −(∂L/∂v)ᵀ for a unit tension, as one block per body touched, sorted by body.
std::vector<BodyForceBlock> unitTensionForce(const PathState& state);
/// generalised_force (6 per body) += tension · (−∂L/∂v)ᵀ.
void addUnitTensionForce(const PathState& state, double tension, Eigen::Ref<Eigen::VectorXd> generalised_force);
/// ∂L/∂v as a dense 6n vector (n = body_count).
Eigen::VectorXd lengthGradient(const PathState& state, int body_count);
/// L̇ = (∂L/∂v) v for the body twists (one per model body, as Workspace::twists), in m/s.
double lengtheningVelocity(const PathState& state, const std::vector<BodyTwist>& twists);

}  // namespace girdle
