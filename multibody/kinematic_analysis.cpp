#include "multibody/kinematic_analysis.hpp"

#include <Eigen/QR>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <limits>

#include "multibody/assembly.hpp"
#include "multibody/sparse_cholesky.hpp"

namespace girdle {

namespace {

// Solves min ½ xᵀWx s.t. J x = r for the J in ws.jacobian; returns false if J W⁻¹ Jᵀ was
// singular (then a tiny Tikhonov term was added and the answer is a least-squares one).
// Only the rows that constrain the motion take part: a force element's row is zeroed in J and
// gets a unit diagonal in J W⁻¹ Jᵀ, so it decouples and x does not depend on its entry of r.
bool leastNormSolve(const Model& model, Workspace& ws, const Eigen::VectorXd& weights, const Eigen::VectorXd& r,
                    Eigen::VectorXd& x) {
  const bool masked = model.forceElementRowCount() > 0;
  Eigen::SparseMatrix<double> kinematic;
  if (masked) kinematic = kinematicJacobian(model, ws);
  const Eigen::SparseMatrix<double>& J = masked ? kinematic : ws.jacobian;
  Eigen::VectorXd inv_w(weights.size());
  for (int j = 0; j < weights.size(); ++j) inv_w[j] = std::isinf(weights[j]) ? 0.0 : 1.0 / weights[j];
  const Eigen::SparseMatrix<double> JW = J * inv_w.asDiagonal();
  Eigen::SparseMatrix<double> K = JW * J.transpose();
  if (masked) K += Eigen::SparseMatrix<double>(forceElementRowIndicator(model).asDiagonal());
  SparseCholesky& chol = *ws.cholesky;
  bool regular = chol.factorize(K);
  if (!regular) {
    const double eps = 1e-12 * std::max(1.0, K.diagonal().cwiseAbs().maxCoeff());
    Eigen::SparseMatrix<double> I(K.rows(), K.cols());
    I.setIdentity();
    K += eps * I;
    if (!chol.factorize(K)) {
      x = Eigen::VectorXd::Zero(J.cols());
      return false;
    }
  }
  x = JW.transpose() * chol.solve(r);
  return regular;
}

}  // namespace

Eigen::VectorXd defaultKinematicWeights(const Model& model) {
  Eigen::VectorXd w(model.velocityCoordinateCount());
  for (int i = 0; i < model.bodyCount(); ++i) {
    w.segment<3>(6 * i).setConstant(1.0);
    w.segment<3>(6 * i + 3).setConstant(0.01);
  }
  return w;
}

ProjectionResult projectPositions(const Model& model, Workspace& ws, const Eigen::VectorXd& q_guess) {
  return projectPositions(model, ws, q_guess, defaultKinematicWeights(model));
}

ProjectionResult projectPositions(const Model& model, Workspace& ws, const Eigen::VectorXd& q_guess,
                                  const Eigen::VectorXd& weights, const ProjectionOptions& options) {
  ProjectionResult out;
  out.q = q_guess;
  if (!q_guess.allFinite()) {
    out.message = "the starting pose contains NaN or infinite coordinates";
    out.max_residual = std::numeric_limits<double>::quiet_NaN();
    return out;
  }
  normaliseEulerParameters(model, out.q);
  Eigen::VectorXd phi, dx;
  double previous = std::numeric_limits<double>::infinity();
  for (int it = 0;; ++it) {
    setPositions(model, ws, out.q);
    kinematicResiduals(model, ws, phi);
    out.max_residual = phi.size() ? phi.cwiseAbs().maxCoeff() : 0.0;
    out.iterations = it;
    if (out.max_residual <= options.tolerance_m) {
      out.converged = true;
      return out;
    }
    if (it == options.max_iterations || !std::isfinite(out.max_residual)) break;
    // Stalled well away from the manifold: the pose cannot be assembled from here.
    if (it > 10 && out.max_residual > 0.5 * previous && out.max_residual > 1e-6) break;
    previous = out.max_residual;
    constraintJacobian(model, ws);
    if (!leastNormSolve(model, ws, weights, -phi, dx)) out.rank_deficient = true;
    integratePositions(model, out.q, dx);
  }
  out.message = "could not assemble the pose: max constraint residual " + std::to_string(out.max_residual) + " after " +
                std::to_string(out.iterations) + " Newton iterations";
  return out;
}

Eigen::VectorXd projectVelocities(const Model& model, Workspace& ws, const Eigen::VectorXd& v_desired,
                                  const Eigen::VectorXd& weights) {
  constraintJacobian(model, ws);
  Eigen::VectorXd dx;
  leastNormSolve(model, ws, weights, -(ws.jacobian * v_desired), dx);
  return v_desired + dx;
}

Eigen::VectorXd projectAccelerations(const Model& model, Workspace& ws, const Eigen::VectorXd& a_desired,
                                     const Eigen::VectorXd& weights) {
  constraintJacobian(model, ws);
  Eigen::VectorXd gamma, dx;
  constraintGamma(model, ws, gamma);
  leastNormSolve(model, ws, weights, gamma - ws.jacobian * a_desired, dx);
  return a_desired + dx;
}

namespace {
constexpr double kGramShift = 1e-15;
constexpr double kGramPivotTolerance = 1e-12;
}  // namespace

int constraintJacobianRank(const Model& model, Workspace& ws, double relative_tolerance) {
  constraintJacobian(model, ws);
  const Eigen::SparseMatrix<double> J = kinematicJacobian(model, ws);
  // Dense column-pivoting QR up to a few hundred columns (the Quental model has 42); beyond,
  // its memory grows as rows × columns (4 GB for a 3000-body chain), so a sparse QR with
  // COLAMD ordering decides instead, with the same relative threshold on the column norms.
  if (J.cols() <= kDenseRankColumns) {
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr{Eigen::MatrixXd(J)};
    qr.setThreshold(relative_tolerance);
    return static_cast<int>(qr.rank());
  }
  // Sparse QR (Eigen's) costs rows × columns per column here: 10 s for a 1000-body chain. The
  // Gram matrix of the rows scaled to unit norm, G = D J Jᵀ D (unit diagonal, as sparse as the
  // joint graph), factorised as LDLᵀ with AMD ordering and a shift of 1e-15 instead: a row that
  // depends on the others leaves a pivot of the shift plus round-off (~1e-15), an independent
  // one a pivot of at least its smallest singular value squared relative to the rows. Pivots
  // below kGramPivotTolerance = 1e-12 count as dependent: rows within a singular-value ratio of
  // 1e-6 of dependence (coarser than the dense 1e-10, which squaring would push below round-off).
  Eigen::SparseMatrix<double> Jr = J;
  Eigen::VectorXd norm = Eigen::VectorXd::Zero(J.rows());
  for (int k = 0; k < Jr.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(Jr, k); it; ++it) norm[it.row()] += it.value() * it.value();
  for (Eigen::Index i = 0; i < norm.size(); ++i)
    norm[i] = norm[i] > 0.0 ? 1.0 / std::sqrt(norm[i]) : 0.0;  // a zero row: rank 0
  Jr = norm.asDiagonal() * Jr;
  Eigen::SparseMatrix<double> G = Jr * Jr.transpose();
  for (Eigen::Index i = 0; i < G.rows(); ++i) G.coeffRef(i, i) += kGramShift;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(G);
  if (ldlt.info() != Eigen::Success)
    throw std::runtime_error("constraint Jacobian rank: the Gram factorisation failed");
  int rank = 0;
  for (Eigen::Index i = 0; i < ldlt.vectorD().size(); ++i) rank += ldlt.vectorD()[i] > kGramPivotTolerance;
  return rank;
}

}  // namespace girdle
