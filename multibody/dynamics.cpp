#include "multibody/dynamics.hpp"

#include <Eigen/Cholesky>
#include <stdexcept>

#include "multibody/assembly.hpp"
#include "multibody/sparse_cholesky.hpp"

namespace girdle {

Eigen::SparseMatrix<double> massMatrix(const Model& model) {
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < model.bodyCount(); ++i) {
    const Body& b = model.body(i);
    for (int j = 0; j < 3; ++j) t.emplace_back(6 * i + j, 6 * i + j, b.mass_kg);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        if (b.inertia_B(r, c) != 0.0) t.emplace_back(6 * i + 3 + r, 6 * i + 3 + c, b.inertia_B(r, c));
  }
  Eigen::SparseMatrix<double> M(model.velocityCoordinateCount(), model.velocityCoordinateCount());
  M.setFromTriplets(t.begin(), t.end());
  return M;
}

void appliedForces(const Model& model, const Workspace& ws, const std::vector<PointLoad>& loads, Eigen::VectorXd& g) {
  g.setZero(model.velocityCoordinateCount());
  for (int i = 0; i < model.bodyCount(); ++i) {
    const Body& b = model.body(i);
    const Vec3& w = ws.twists[i].w_GB_B;
    g.segment<3>(6 * i) = b.mass_kg * model.gravity_G();
    g.segment<3>(6 * i + 3) = -w.cross(b.inertia_B * w);
  }
  for (const PointLoad& load : loads) {
    if (load.body < 0 || load.body >= model.bodyCount())
      throw std::invalid_argument("point load on body index " + std::to_string(load.body) + ": no such body");
    g.segment<3>(6 * load.body) += load.force_G;
    g.segment<3>(6 * load.body + 3) += load.p_BP_B.cross(ws.frames[load.body].R_GB.transpose() * load.force_G);
  }
}

ForwardDynamicsResult forwardDynamics(const Model& model, Workspace& ws, const std::vector<PointLoad>& loads) {
  // Schur complement on λ: (Φ_v M⁻¹ Φ_vᵀ) λ = Φ_v M⁻¹ g − γ, then v̇ = M⁻¹ (g − Φ_vᵀ λ).
  const int n = model.velocityCoordinateCount();
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < model.bodyCount(); ++i) {
    const Body& b = model.body(i);
    Eigen::LLT<Mat3> llt(b.inertia_B);
    if (!(b.mass_kg > 0.0) || llt.info() != Eigen::Success)
      throw std::invalid_argument("forward dynamics: body '" + b.name +
                                  "' needs positive mass and a positive definite inertia");
    const Mat3 inv_I = llt.solve(Mat3::Identity());
    for (int j = 0; j < 3; ++j) t.emplace_back(6 * i + j, 6 * i + j, 1.0 / b.mass_kg);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) t.emplace_back(6 * i + 3 + r, 6 * i + 3 + c, inv_I(r, c));
  }
  Eigen::SparseMatrix<double> inv_M(n, n);
  inv_M.setFromTriplets(t.begin(), t.end());

  constraintJacobian(model, ws);
  Eigen::VectorXd g, gamma;
  appliedForces(model, ws, loads, g);
  constraintGamma(model, ws, gamma);
  // A force element (a ligament of free length) has no force law to simulate with: it is slack
  // here, its row zeroed with a unit diagonal so that its multiplier is 0.
  maskForceElementRows(model, gamma);
  const Eigen::SparseMatrix<double> J = kinematicJacobian(model, ws);
  const Eigen::SparseMatrix<double> J_invM = J * inv_M;
  Eigen::SparseMatrix<double> K = J_invM * J.transpose();
  if (model.forceElementRowCount() > 0) K += Eigen::SparseMatrix<double>(forceElementRowIndicator(model).asDiagonal());
  SparseCholesky chol;
  if (!chol.factorize(K))
    throw std::runtime_error("forward dynamics: the constraint Jacobian is rank deficient (redundant constraints)");
  ForwardDynamicsResult out;
  out.multipliers = chol.solve(J_invM * g - gamma);
  out.acceleration = inv_M * (g - J.transpose() * out.multipliers);
  return out;
}

MultiplierFit fitMultipliers(const Model& model, Workspace& ws, const Eigen::VectorXd& acceleration,
                             const std::vector<PointLoad>& loads) {
  constraintJacobian(model, ws);
  Eigen::VectorXd g;
  appliedForces(model, ws, loads, g);
  const Eigen::VectorXd rhs = g - massMatrix(model) * acceleration;
  const Eigen::SparseMatrix<double>& J = ws.jacobian;
  const Eigen::SparseMatrix<double> K = J * J.transpose();
  SparseCholesky chol;
  if (!chol.factorize(K))
    throw std::runtime_error("multiplier fit: the constraint Jacobian is rank deficient (redundant constraints)");
  MultiplierFit out;
  out.multipliers = chol.solve(J * rhs);
  out.residual = J.transpose() * out.multipliers - rhs;
  return out;
}

}  // namespace girdle
