// A generalised-force actuator along one joint coordinate: OpenSim's CoordinateActuator (the
// thoracoscapular subject models carry one per coordinate, as reserves of the RMR solver).
//
// Its generalised force is control × optimal_force (N·m, or N for a translation) on OpenSim's
// generalised speed of the coordinate (CoordinateActuator::computeForce applies it as a
// mobility force): the rate for a CustomJoint, PinJoint or ScapulothoracicJoint winging, a
// component of ω_FM in F for a ScapulothoracicJoint's three ellipsoid rotations
// (multibody/joint_coordinate_inverse.hpp). In girdle's Cartesian equations that is the force
// Sᵀ per unit generalised force, S the speed's row at the pose (recovered from the frames of
// the coordinate's joint). A locked coordinate is held by its lock, in OpenSim as in girdle
// (where its joint is welded): its actuator's direction is zero and its control comes out 0.
// Static optimisation (optim/model_sharing_problem.hpp) counts the control like a muscle
// activation, as OpenSim's does.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "multibody/joint_coordinate_inverse.hpp"

namespace girdle {

struct CoordinateActuator {
  std::string name;
  JointCoordinateInverse joint;  ///< the joint of the coordinate
  int coordinate = 0;            ///< index into the model's coordinates (joint.reference)
  std::string coordinate_name;
  double optimal_force = 1.0;  ///< N·m (or N) per unit control
  double min_control = -std::numeric_limits<double>::infinity();
  double max_control = std::numeric_limits<double>::infinity();
};

/// Where a unit generalised force of the actuator acts at a pose: Sᵀ on the velocity blocks of
/// `child` (0–5) and `parent` (6–11; ignored when ground). Zero for a locked coordinate.
struct ActuatorDirection {
  int child = 0;
  int parent = -1;
  Eigen::Matrix<double, 12, 1> force = Eigen::Matrix<double, 12, 1>::Zero();
};
ActuatorDirection actuatorDirection(const CoordinateActuator& actuator, const std::vector<BodyFrame>& frames);

}  // namespace girdle
