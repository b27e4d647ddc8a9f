// Muscle moment arms about generalised coordinates (multibody/generalised_coordinates.hpp).
//
// Definition and sign (OpenSim's MuscleAnalysis convention): the moment arm of segment i
// about coordinate c is r_ic = −∂L_i/∂x_c, the path length's rate of shortening per unit
// rate of x_c with the other coordinates of the set held. A positive r means a tension F
// in the segment pushes x_c to increase: its generalised force is F · r_ic (N m per N for an
// angle, so r is in m; dimensionless for a length coordinate).
//
// Computed analytically: r_ic = −(∂L_i/∂v) · T_c, the path's exact length gradient in
// velocity space (geometry/path_evaluation.hpp, envelope theorem, no differencing) times the
// coordinate's tangent, a motion on the constraint manifold. tests/test_moment_arms.cpp
// checks it against central differences of the lengths along displaced(q, c, ±h).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "geometry/path_state.hpp"
#include "multibody/generalised_coordinates.hpp"
#include "muscles/musculoskeletal_model.hpp"

namespace girdle {

/// Segments × coordinates (m for angles) from the segments' path states at one pose and the
/// coordinates' tangents there (6n × coordinates).
Eigen::MatrixXd momentArms(const std::vector<PathState>& states, const Eigen::MatrixXd& tangents, int body_count);

/// Moment arms along poses (one column of q per frame): one segments × frames matrix per
/// coordinate, in the set's order.
std::vector<Eigen::MatrixXd> momentArmsAlong(const MusculoskeletalModel& model,
                                             const GeneralisedCoordinates& coordinates, const Eigen::MatrixXd& q);

/// Column labels "<segment>_<coordinate>" and the rows (labels × frames) of one table of
/// every segment's moment arm about every coordinate, coordinate by coordinate.
struct MomentArmTable {
  std::vector<std::string> labels;
  Eigen::MatrixXd values;
};
MomentArmTable momentArmTable(const MusculoskeletalModel& model, const GeneralisedCoordinates& coordinates,
                              const std::vector<Eigen::MatrixXd>& arms);

}  // namespace girdle
