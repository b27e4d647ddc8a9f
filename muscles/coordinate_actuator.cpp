#include "muscles/coordinate_actuator.hpp"

#include <algorithm>

namespace girdle {

ActuatorDirection actuatorDirection(const CoordinateActuator& a, const std::vector<BodyFrame>& frames) {
  ActuatorDirection d;
  d.child = a.joint.joint.child;
  d.parent = a.joint.joint.parent;
  const auto at = std::find(a.joint.coordinates.begin(), a.joint.coordinates.end(), a.coordinate);
  if (at == a.joint.coordinates.end()) return d;  // locked
  const JointCoordinateFit fit = fitJointCoordinates(a.joint, frames);
  d.force = jointSpeedRows(a.joint, fit.x, frames).row(at - a.joint.coordinates.begin()).transpose();
  return d;
}

}  // namespace girdle
