#include "multibody/generalised_forces.hpp"

#include "multibody/assembly.hpp"

namespace girdle {

Eigen::VectorXd generalisedForces(const Model& model, Workspace& ws, const GeneralisedCoordinates& coordinates,
                                  const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& vdot,
                                  const std::vector<PointLoad>& loads) {
  setPositions(model, ws, q);
  setVelocities(model, ws, v);
  Eigen::VectorXd g;
  appliedForces(model, ws, loads, g);
  return coordinates.tangents(q).transpose() * (massMatrix(model) * vdot - g);
}

}  // namespace girdle
