#include "motion/consistent_kinematics.hpp"

#include <cmath>
#include <sstream>

#include "motion/euler_angles.hpp"
#include "multibody/assembly.hpp"

namespace girdle::motion {

Eigen::VectorXd poseDifference(const Model& model, const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  Eigen::VectorXd d(model.velocityCoordinateCount());
  for (int i = 0; i < model.bodyCount(); ++i) {
    const int qi = kPositionCoordinatesPerBody * i, vi = kVelocityCoordinatesPerBody * i;
    d.segment<3>(vi) = b.segment<3>(qi) - a.segment<3>(qi);
    d.segment<3>(vi + 3) = relativeRotationVector(a.segment<4>(qi + 3), b.segment<4>(qi + 3));
  }
  return d;
}

ProjectionResult fitPose(const Model& model, Workspace& ws, const Eigen::VectorXd& q_desired,
                         const Eigen::VectorXd& weights, const KinematicsOptions& options) {
  ProjectionOptions po;
  po.tolerance_m = options.tolerance_m;
  po.max_iterations = options.max_iterations;
  return projectPositions(model, ws, q_desired, weights, po);
}

namespace {

void holdPrescribed(const Eigen::VectorXd& weights, const Eigen::VectorXd& prescribed, Eigen::VectorXd& x) {
  for (int j = 0; j < weights.size(); ++j)
    if (std::isinf(weights[j])) x[j] = prescribed[j];
}

}  // namespace

void consistentRates(const Model& model, Workspace& ws, const Eigen::VectorXd& q, const Eigen::VectorXd& q_minus,
                     const Eigen::VectorXd& q_plus, double h, const Eigen::VectorXd& weights,
                     const Eigen::VectorXd& v_held, const Eigen::VectorXd& vdot_held, Eigen::VectorXd& v,
                     Eigen::VectorXd& vdot) {
  const Eigen::VectorXd dp = poseDifference(model, q, q_plus);
  const Eigen::VectorXd dm = poseDifference(model, q, q_minus);
  Eigen::VectorXd v_d = (dp - dm) / (2.0 * h);
  Eigen::VectorXd a_d = (dp + dm) / (h * h);
  holdPrescribed(weights, v_held, v_d);
  holdPrescribed(weights, vdot_held, a_d);
  setPositions(model, ws, q);
  v = projectVelocities(model, ws, v_d, weights);
  setVelocities(model, ws, v);
  vdot = projectAccelerations(model, ws, a_d, weights);
}

FrameKinematics frameKinematics(const Model& model, Workspace& ws, const PrescribedPath& path, double t,
                                const Eigen::VectorXd& weights, const KinematicsOptions& options) {
  FrameKinematics out;
  const PrescribedFrame pf = path(t);
  const ProjectionResult fit = fitPose(model, ws, pf.q, weights, options);
  out.q = fit.q;
  out.assembled = fit.converged;
  out.max_residual_m = fit.max_residual;
  out.iterations = fit.iterations;
  if (!fit.converged) {
    out.message = fit.message;
    out.v = pf.v;
    out.vdot = pf.vdot;
    return out;
  }

  if (options.derivatives == DerivativeMethod::kFittedPath) {
    const double h = options.step_s;
    const ProjectionResult plus = fitPose(model, ws, path(t + h).q, weights, options);
    const ProjectionResult minus = fitPose(model, ws, path(t - h).q, weights, options);
    if (plus.converged && minus.converged) {
      consistentRates(model, ws, out.q, minus.q, plus.q, h, weights, pf.v, pf.vdot, out.v, out.vdot);
      return out;
    }
    std::ostringstream m;
    m << "the fit at t " << (plus.converged ? "- " : "+ ") << h
      << " s did not converge: velocity and acceleration projected from the prescribed rates instead";
    out.message = m.str();
  }
  Eigen::VectorXd v_d = pf.v, a_d = pf.vdot;
  setPositions(model, ws, out.q);
  out.v = projectVelocities(model, ws, v_d, weights);
  setVelocities(model, ws, out.v);
  out.vdot = projectAccelerations(model, ws, a_d, weights);
  return out;
}

void computeMotion(const Model& model, const PrescribedPath& path, const Eigen::VectorXd& times,
                   const Eigen::VectorXd& weights, const KinematicsOptions& options, Motion& motion) {
  const int n = static_cast<int>(times.size());
  motion.resize(model, n);
  motion.time = times;
  Workspace ws(model);
  for (int k = 0; k < n; ++k) {
    const FrameKinematics f = frameKinematics(model, ws, path, times[k], weights, options);
    motion.q.col(k) = f.q;
    motion.v.col(k) = f.v;
    motion.vdot.col(k) = f.vdot;
    motion.max_residual_m[k] = f.max_residual_m;
    if (!f.assembled) motion.status[k] = FrameStatus::kUnassembled;
    if (!f.message.empty()) {
      std::ostringstream m;
      m << "frame " << k << " (t = " << times[k] << " s): " << f.message;
      motion.issues.push_back({k, -1, times[k], "", m.str()});
    }
  }
}

ConsistencyCheck checkFrame(const Model& model, Workspace& ws, const Motion& motion, int k) {
  ConsistencyCheck c;
  Eigen::VectorXd phi, gamma;
  setPositions(model, ws, motion.q.col(k));
  kinematicResiduals(model, ws, phi);
  c.position_m = phi.size() ? phi.cwiseAbs().maxCoeff() : 0.0;
  constraintJacobian(model, ws);
  setVelocities(model, ws, motion.v.col(k));
  constraintGamma(model, ws, gamma);
  Eigen::VectorXd jv = ws.jacobian * motion.v.col(k);
  Eigen::VectorXd ja = ws.jacobian * motion.vdot.col(k) - gamma;
  maskForceElementRows(model, jv);
  maskForceElementRows(model, ja);
  c.velocity = jv.size() ? jv.cwiseAbs().maxCoeff() : 0.0;
  c.acceleration = ja.size() ? ja.cwiseAbs().maxCoeff() : 0.0;
  return c;
}

}  // namespace girdle::motion
