#include "multibody/inverse_dynamics.hpp"

#include <Eigen/QR>

#include "multibody/assembly.hpp"

namespace girdle {

InverseDynamicsResult inverseDynamics(const Model& model, Workspace& ws, const JointCoordinates& joints,
                                      const Eigen::VectorXd& x, const Eigen::VectorXd& xd, const Eigen::VectorXd& xdd,
                                      const std::vector<PointLoad>& loads) {
  const CartesianState s = composeState(model, joints, x, xd, xdd);
  setPositions(model, ws, s.q);
  setVelocities(model, ws, s.v);
  constraintJacobian(model, ws);
  const Eigen::MatrixXd D = coordinateDriverRows(model, ws, joints, x);
  const int m = model.velocityConstraintCount();
  Eigen::MatrixXd A(m + D.rows(), model.velocityCoordinateCount());
  A.topRows(m) = Eigen::MatrixXd(ws.jacobian);
  A.bottomRows(D.rows()) = D;
  Eigen::VectorXd g;
  appliedForces(model, ws, loads, g);
  const Eigen::VectorXd rhs = g - massMatrix(model) * s.vdot;
  // Dense: the OpenSim-sized trees this serves have a few bodies.
  const Eigen::VectorXd sol = A.transpose().colPivHouseholderQr().solve(rhs);
  InverseDynamicsResult out;
  out.multipliers = sol.head(m);
  out.generalised_forces = -sol.tail(D.rows());
  out.residual = (A.transpose() * sol - rhs).cwiseAbs().maxCoeff();
  return out;
}

}  // namespace girdle
