// Double-cylinder obstacle set (Garner & Pandy 2000): the segment a → b wraps first over
// cylinder U, then over cylinder V. The two cylinders may be fixed to different bodies.
//
// Geometry: each cylinder as in cylinder_wrap.hpp (infinite, axis = its frame's z axis,
// radius |diameter|/2, the sign of its own diameter its own sense, both senses referring to
// travel from a to b).
//
// Method. Four candidate paths; each is an exact shortest path of its kind:
//   neither: straight (when U alone, on a → b, and V alone, on a → b, are not in contact);
//   U only: the single-cylinder wrap over U, valid when V does not touch its last segment;
//   V only: the same over V, valid when U does not touch its first segment;
//   both:   a → Q (tangent) → helix on U → T → straight → G → helix on V → H → b.
//           With T on U written as (u, z) (u = R_U Δ_U, the arc from Q; z along U's axis),
//           G is V's tangent point seen from T (closed form, so T → G is tangent to V and
//           meets V's helix without a kink). Newton's method (central-difference Jacobian,
//           backtracking on the residual) solves the two remaining conditions at T:
//             m·n_U(T) = 0            (T → G tangent to U),
//             m·e_z = t_U(T)·e_z      (no kink: the helix on U and T → G have one pitch),
//           m the unit vector T → G, to |residual| < 1e-14. (Minimising L over T instead
//           is degenerate: L is stationary to second order when a contact point slides
//           along the path.) The result is the exact shortest path; 0 < Δ_U < π is kept.
// Among the valid candidates the ones with no kWrongSide part win, then the shortest. If
// none is valid, the path is left straight and both statuses are kNoSolution.
// A bounding point inside U (a) or V (b) is projected radially (kEndPointInside).
//
// Derivative (envelope theorem, the path being stationary in T and G):
//     δL = (∂L/∂a)·δa − (∂L/∂a)·δā_U + m·(δG − δT) + (∂L/∂b)·δb − (∂L/∂b)·δb̄_V
// where ā_U is the point of U's body at a, m the unit vector T → G, T fixed on U's body and
// G on V's body. evaluatePath turns this into point loads.
//
// Units: metres, radians. Frames: inputs and outputs in the global frame G.
#pragma once

#include <array>

#include "geometry/obstacle_status.hpp"
#include "multibody/euler_parameters.hpp"

namespace girdle {

/// A cylinder placed in the global frame.
struct CylinderPlacement {
  Vec3 origin_G = Vec3::Zero();  // a point of the axis (the printed centre)
  Mat3 R_GO = Mat3::Identity();  // obstacle axes in G (column z = the cylinder axis)
  double radius = 0.0;
  int sense = 1;  // sign of the diameter
};

struct DoubleCylinderWrap {
  std::array<ObstacleStatus, 2> status{ObstacleStatus::kNoContact, ObstacleStatus::kNoContact};  // U, V
  double length = 0.0;
  double surface_length = 0.0;
  std::array<bool, 2> contact{false, false};
  std::array<Vec3, 2> first_G{Vec3::Zero(), Vec3::Zero()};  // first contact point on U, V
  std::array<Vec3, 2> last_G{Vec3::Zero(), Vec3::Zero()};   // last contact point on U, V
  std::array<double, 2> wrap_angle{0.0, 0.0};
  Vec3 grad_a_G = Vec3::Zero();  // ∂L/∂a
  Vec3 grad_b_G = Vec3::Zero();  // ∂L/∂b
  Vec3 middle_G = Vec3::Zero();  // unit vector T → G when both are in contact
  int iterations = 0;            // Newton iterations of the coupled solve
};

DoubleCylinderWrap wrapDoubleCylinder(const Vec3& a_G, const Vec3& b_G, const CylinderPlacement& u,
                                      const CylinderPlacement& v);

}  // namespace girdle
