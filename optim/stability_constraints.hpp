// Builders of the joint-stability requirements of Quental et al. (2012) eq. (6), and of a
// ligament's pull-only bound, as rows and bounds of one SharingFrame; the geometry and the
// signs are in joint_stability.hpp.
//
//   addGlenohumeralStability     9 rows on λ_GH: the 8 edges of the stability polygon,
//                                −σ (τ_d + th_d n)·λ_GH ≤ 0, and the compression
//                                −σ n·λ_GH ≤ −c_min.
//   addScapulothoracicCompression  the bound λ_ST ≤ −N_min / s (λ < 0 is compression).
//   addLigamentTension          the bound λ ≥ 0 on a ligament's row (it can only pull).
//
// The first two record their spec in the frame (SharingFrame::glenohumeral,
// ::scapulothoracic) so that the post-processing can report margins and contact forces.
#pragma once

#include "optim/sharing_problem.hpp"

namespace girdle {

/// Adds the GH stability rows for a frame with `muscle_count` activation columns before λ.
/// Returns the index of the first added row. Throws SharingProblemError if the multiplier
/// offset does not leave room for 3 multipliers, σ is not ±1 or c_min < 0.
int addGlenohumeralStability(SharingFrame& frame, int muscle_count, const GlenohumeralStabilitySpec& spec);

/// Bounds the ST multiplier: λ ≤ −N_min/s (tightening an existing upper bound only).
/// Throws SharingProblemError if the row is out of range, s ≤ 0 or N_min < 0.
void addScapulothoracicCompression(SharingFrame& frame, const ScapulothoracicContactSpec& spec);

/// Bounds a ligament's multiplier, its tension (multibody/ligament_constraint.hpp): λ ≥ 0
/// (tightening an existing lower bound only). Throws SharingProblemError for a row out of range.
void addLigamentTension(SharingFrame& frame, int multiplier_row);

}  // namespace girdle
