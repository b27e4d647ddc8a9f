// Assembly in joint coordinates: the coordinate values nearest a given set at which extra
// constraints hold — loop closures such as OpenSim's PointConstraint, which a joint tree
// does not satisfy by construction.
//
// Gauss–Newton with minimum-norm steps, x ← x − J⁺ Φ(x), J = Φ_v T(x) (T: the Cartesian
// tangents of the coordinates, composeState with unit rates), over the unlocked coordinates
// only, as OpenSim's assembler moves the free coordinates least. Stops when the largest
// |Φ| is below `tolerance` or the step is below 1e-14.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "multibody/constraint.hpp"
#include "multibody/joint_coordinates.hpp"
#include "multibody/model.hpp"

namespace girdle {

struct CoordinateAssembly {
  Eigen::VectorXd values;
  double residual = 0.0;  // largest |Φ| at `values`
  int iterations = 0;
};

/// `model` provides the bodies; `constraints` are evaluated on the poses composed from
/// the coordinates (their body indices are the model's).
CoordinateAssembly assembleCoordinates(const Model& model, const JointCoordinates& joints,
                                       const std::vector<std::shared_ptr<const Constraint>>& constraints,
                                       const Eigen::VectorXd& start, double tolerance = 1e-12);

/// The largest |Φ| of `constraints` at the given coordinate values.
double constraintResidualAt(const Model& model, const JointCoordinates& joints,
                            const std::vector<std::shared_ptr<const Constraint>>& constraints,
                            const Eigen::VectorXd& x);

}  // namespace girdle
