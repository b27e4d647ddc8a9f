// Force of a rigid-tendon Hill muscle, split the way the force-sharing problem needs it:
// a part linear in the activation a and a passive part known from the motion.
//
// Theory (DESIGN §2.3; Zajac 1989; reference/muscle-curves.md §4):
//   fibre force    F_M = a · F0 f_L(l̃) f_V(ṽ) + F0 f_PE(l̃)
//   tendon force   F_T = F_M cos α = a · F0 f_L f_V cos α + F0 f_PE cos α
// (rigid tendon: the tendon force is the force along the path, the musculotendon tension).
// Split:
//   active_fibre_coefficient  = F0 f_L f_V          (N per unit activation, along the fibre)
//   passive_fibre_force       = F0 f_PE             (N, along the fibre)
//   active_tendon_coefficient = F0 f_L f_V cos α    (N per unit activation, along the tendon)
//   passive_tendon_force      = F0 f_PE cos α       (N, along the tendon)
// so F_T(a) = a·active_tendon_coefficient + passive_tendon_force: linear in a with known
// coefficients, because f_V does not depend on a (De Groote 2016 never does; Thelen 2003 is
// evaluated at the fixed activation Thelen2003Curves::fv_activation = 1, as OpenSim's static
// optimisation does). The contractile-element force is F_CE(a) = a·active_fibre_coefficient.
//
// f_V is clamped at 0 (velocity_beyond_vmax set): a fibre shortening faster than the curve
// allows develops no active force, and an active coefficient must never be negative (it would
// let the muscle push). De Groote's f_V crosses zero at ṽ = −1.0333 (original constants);
// Thelen's f_V is already 0 for ṽ ≤ −V(a). f_PE is used as the curve gives it: the De Groote
// passive curve is slightly negative (≥ −0.0187) below l̃ = 1; see degroote2016_curves.hpp.
// A Slack or NonFinite state gives zero force (all members 0).
// Units: N; the multipliers are dimensionless.
#pragma once

#include "muscles/muscle_state.hpp"

namespace girdle {

struct MuscleForce {
  MuscleStatus status = MuscleStatus::kNonFinite;
  bool velocity_beyond_vmax = false;       ///< f_V was negative and has been set to 0
  double active_force_length = 0.0;        ///< f_L(l̃)
  double force_velocity = 0.0;             ///< f_V(ṽ), ≥ 0
  double passive_force_length = 0.0;       ///< f_PE(l̃)
  double cos_pennation = 0.0;              ///< cos α
  double active_fibre_coefficient = 0.0;   ///< F0 f_L f_V (N per unit a)
  double passive_fibre_force = 0.0;        ///< F0 f_PE (N)
  double active_tendon_coefficient = 0.0;  ///< F0 f_L f_V cos α (N per unit a)
  double passive_tendon_force = 0.0;       ///< F0 f_PE cos α (N)

  /// Contractile-element (active fibre) force a·F0 f_L f_V (N).
  double contractileForce(double activation) const { return activation * active_fibre_coefficient; }
  /// Fibre force F_M(a) (N).
  double fibreForce(double activation) const { return activation * active_fibre_coefficient + passive_fibre_force; }
  /// Tendon (musculotendon) force F_T(a) = F_M(a) cos α (N).
  double tendonForce(double activation) const { return activation * active_tendon_coefficient + passive_tendon_force; }
};

/// The force terms of muscle p in fibre state s (s from muscleState(p, …)).
MuscleForce muscleForce(const MuscleParameters& p, const MuscleState& s);

}  // namespace girdle
