#include "motion/marker_fit.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "multibody/assembly.hpp"
#include "multibody/kinematic_analysis.hpp"

namespace girdle::motion {

const std::vector<IsbMarkerBody>& isbMarkerBodies() {
  static const std::vector<IsbMarkerBody> table = {
      {"IJ", "Thorax", "IJ"},    {"PX", "Thorax", "PX"},     {"C7", "Thorax", "C7"},  {"T8", "Thorax", "T8"},
      {"SC", "Clavicle", "SC"},  {"AC", "Scapula", "AC"},    {"AA", "Scapula", "AA"}, {"TS", "Scapula", "TS"},
      {"AI", "Scapula", "AI"},   {"PC", "Scapula", "PC"},    {"GH", "Humerus", "GH"}, {"EL", "Humerus", "EL"},
      {"EM", "Humerus", "EM"},   {"US", "Ulna", "US"},       {"RS", "Radius", "RS"},  {"EJC", "Humerus", "HUC"},
      {"HUC", "Humerus", "HUC"}, {"EL_EM", "Humerus", "HUC"}};
  return table;
}

const std::vector<CompositeMarker>& compositeMarkers() {
  static const std::vector<CompositeMarker> table = {
      {"AC", {"ACv", "ACd"}, "ACv and ACd (ventral and dorsal acromioclavicular points)"},
      {"EL_EM", {"EL", "EM"}, "EL and EM (the epicondyles)"}};
  return table;
}

std::vector<ModelMarker> defaultModelMarkers(const Model& model) {
  std::vector<ModelMarker> out;
  const auto taken = [&](const std::string& name) {
    return std::any_of(out.begin(), out.end(), [&](const ModelMarker& m) { return m.name == name; });
  };
  for (const IsbMarkerBody& e : isbMarkerBodies()) {
    const auto body = model.findBody(e.body);
    const auto lm = model.findLandmark(e.body, e.landmark);
    if (body && lm) out.push_back({e.marker, *body, model.landmarks()[*lm].p_BL_B, 1.0});
  }
  // Any other landmark whose name only one body carries (a subject model's registered
  // markers, e.g. PC, ACv, ACd) is a marker of that name.
  for (const Landmark& l : model.landmarks()) {
    if (taken(l.name)) continue;
    const bool isb = std::any_of(isbMarkerBodies().begin(), isbMarkerBodies().end(),
                                 [&](const IsbMarkerBody& e) { return e.marker == l.name; });
    const long carriers = std::count_if(model.landmarks().begin(), model.landmarks().end(),
                                        [&](const Landmark& o) { return o.name == l.name; });
    if (!isb && carriers == 1 && l.body >= 0) out.push_back({l.name, l.body, l.p_BL_B, 1.0});
  }
  return out;
}

MarkerFitResult fitMarkers(const Model& model, Workspace& ws, const std::vector<ModelMarker>& markers,
                           const Eigen::VectorXd& targets, const Eigen::VectorXd& q_start, const MarkerFitOptions& o) {
  const int nv = model.velocityCoordinateCount();
  const int nc = model.velocityConstraintCount();
  const int nm = static_cast<int>(markers.size());
  MarkerFitResult out;
  out.q = q_start;
  normaliseEulerParameters(model, out.q);
  const Eigen::VectorXd D = defaultKinematicWeights(model);
  Eigen::MatrixXd K(nv + nc, nv + nc);
  Eigen::VectorXd rhs(nv + nc), phi, gradient(nv);
  int present = 0;
  for (int m = 0; m < nm; ++m)
    if (targets.segment<3>(3 * m).allFinite() && markers[m].weight > 0.0) ++present;
  if (present == 0) {
    out.message = "no marker with a position and a positive weight";
    out.max_residual_m = std::numeric_limits<double>::quiet_NaN();
    return out;
  }
  double step = std::numeric_limits<double>::infinity();
  for (int it = 0;; ++it) {
    setPositions(model, ws, out.q);
    kinematicResiduals(model, ws, phi);
    out.max_residual_m = phi.size() ? phi.cwiseAbs().maxCoeff() : 0.0;
    out.iterations = it;
    if (step <= o.step_tolerance && out.max_residual_m <= o.constraint_tolerance_m) {
      out.converged = true;
      break;
    }
    if (it == o.max_iterations || !std::isfinite(out.max_residual_m)) break;
    constraintJacobian(model, ws);
    K.setZero();
    rhs.setZero();
    out.objective_m2 = 0.0;
    for (int m = 0; m < nm; ++m) {
      const Vec3 x = targets.segment<3>(3 * m);
      if (!x.allFinite() || markers[m].weight <= 0.0) continue;
      const BodyFrame& f = ws.frames[static_cast<std::size_t>(markers[m].body)];
      const Vec3 e = f.pointToGlobal(markers[m].p_B) - x;
      out.objective_m2 += markers[m].weight * e.squaredNorm();
      Eigen::Matrix<double, 3, 6> J;
      J.leftCols<3>().setIdentity();
      J.rightCols<3>() = -f.R_GB * skew(markers[m].p_B);
      const int c = 6 * markers[m].body;
      K.block<6, 6>(c, c) += markers[m].weight * J.transpose() * J;
      rhs.segment<6>(c) -= markers[m].weight * J.transpose() * e;
    }
    for (const auto& target : o.pose_targets) {
      const double r = target->residual(ws, out.q, gradient);
      out.objective_m2 += target->weight() * r * r;
      K.topLeftCorner(nv, nv).noalias() += target->weight() * gradient * gradient.transpose();
      rhs.head(nv) -= target->weight() * r * gradient;
    }
    for (int j = 0; j < nv; ++j) K(j, j) += o.damping * D[j];
    // A force element's row (zero in the kinematic Jacobian) gets a unit diagonal: its
    // multiplier is 0 and it moves nothing.
    const Eigen::MatrixXd Jc(kinematicJacobian(model, ws));
    K.topRightCorner(nv, nc) = Jc.transpose();
    K.bottomLeftCorner(nc, nv) = Jc;
    K.diagonal().tail(nc) += forceElementRowIndicator(model);
    rhs.tail(nc) = -phi;
    Eigen::VectorXd delta = Eigen::PartialPivLU<Eigen::MatrixXd>(K).solve(rhs).head(nv);
    if (!delta.allFinite()) {
      out.message = "singular marker-fit system";
      break;
    }
    // Newton decrement: the decrease of the objective the step promises. Directions the
    // markers cannot see (curvature μD only) carry round-off steps that never vanish; the
    // decrement weighs them by their tiny curvature and so ignores them.
    const double decrement = delta.dot(K.topLeftCorner(nv, nv) * delta);
    const double decrement_limit = o.decrement_tolerance + o.relative_decrement_tolerance * out.objective_m2;
    if (decrement <= decrement_limit && out.max_residual_m <= o.constraint_tolerance_m) {
      out.converged = true;
      break;
    }
    double scale = 1.0;
    for (int i = 0; i < model.bodyCount(); ++i) {
      scale = std::min(scale, 0.05 / std::max(0.05, delta.segment<3>(6 * i).norm()));
      scale = std::min(scale, 0.2 / std::max(0.2, delta.segment<3>(6 * i + 3).norm()));
    }
    delta *= scale;
    step = delta.cwiseAbs().maxCoeff();
    integratePositions(model, out.q, delta);
  }
  if (!out.converged && out.message.empty()) {
    std::ostringstream m;
    m << "the marker fit did not converge in " << out.iterations << " iterations (last step " << step
      << ", max constraint residual " << out.max_residual_m << " m)";
    out.message = m.str();
  }
  setPositions(model, ws, out.q);
  out.error_m = Eigen::VectorXd::Constant(nm, std::numeric_limits<double>::quiet_NaN());
  for (int m = 0; m < nm; ++m) {
    const Vec3 x = targets.segment<3>(3 * m);
    if (x.allFinite())
      out.error_m[m] = (ws.frames[static_cast<std::size_t>(markers[m].body)].pointToGlobal(markers[m].p_B) - x).norm();
  }
  return out;
}

}  // namespace girdle::motion
