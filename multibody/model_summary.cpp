#include "multibody/model_summary.hpp"

#include "multibody/assembly.hpp"
#include "multibody/kinematic_analysis.hpp"

namespace girdle {

ModelSummary summariseModel(const Model& model) {
  ModelSummary s;
  s.name = model.name();
  s.bodies = model.bodyCount();
  s.coordinates = model.positionCoordinateCount();
  s.constraints = model.kinematicConstraintCount() + model.bodyCount();
  s.velocity_constraints = model.kinematicConstraintCount();
  s.force_element_rows = model.forceElementRowCount();
  for (const auto& c : model.constraints())
    if (!c->constrainsMotion()) s.force_elements.push_back(c->name());
  s.total_mass_kg = model.totalMass();
  s.warnings = model.warnings();

  Workspace ws(model);
  const Eigen::VectorXd q = model.referencePositions();
  setPositions(model, ws, q);
  s.jacobian_rank = constraintJacobianRank(model, ws);
  // Each body's normalisation is independent of the other constraints (its Jacobian row
  // is orthogonal to the velocity space), so it always adds one to the rank.
  s.dof = s.coordinates - (s.jacobian_rank + s.bodies);
  if (s.jacobian_rank < s.velocity_constraints)
    s.warnings.push_back(std::to_string(s.velocity_constraints - s.jacobian_rank) +
                         " redundant constraint row(s): multipliers are not unique");

  Eigen::VectorXd phi;
  kinematicResiduals(model, ws, phi);
  const Eigen::VectorXd norm = normalisationResiduals(model, q);
  s.reference_residual_m = std::max(phi.size() ? phi.cwiseAbs().maxCoeff() : 0.0, norm.cwiseAbs().maxCoeff());
  for (int k = 0; k < static_cast<int>(model.constraints().size()); ++k) {
    const Constraint& c = model.constraint(k);
    s.gaps.push_back(
        {c.name(), std::string(c.kind()), phi.segment(model.rowOffset(k), c.rows()).cwiseAbs().maxCoeff()});
  }
  return s;
}

}  // namespace girdle
