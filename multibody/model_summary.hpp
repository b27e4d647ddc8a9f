// The facts a user checks first about a model: counts of bodies, coordinates,
// constraints and degrees of freedom (in Quental et al.'s convention, normalisation
// included), the constraint Jacobian's rank, and how well the reference pose assembles.
#pragma once

#include <string>
#include <vector>

#include "multibody/model.hpp"

namespace girdle {

struct ConstraintGap {
  std::string name;
  std::string kind;
  double max_residual = 0.0;  // max |Φ_k| at the reference pose (m; rad for orientation rows)
};

struct ModelSummary {
  std::string name;
  int bodies = 0;
  int coordinates = 0;                      // 7 per body
  int constraints = 0;                      // position-level, normalisation included, force elements not
  int velocity_constraints = 0;             // rows of Φ_v that constrain the motion
  int force_element_rows = 0;               // rows of force elements (a ligament of free length): not constraints
  std::vector<std::string> force_elements;  // their names
  int jacobian_rank = 0;
  int dof = 0;                        // coordinates − constraints, using the rank (so redundancy shows)
  double reference_residual_m = 0.0;  // max |Φ| at the reference pose, normalisation included
  double total_mass_kg = 0.0;
  std::vector<ConstraintGap> gaps;
  std::vector<std::string> warnings;
};

ModelSummary summariseModel(const Model& model);

}  // namespace girdle
