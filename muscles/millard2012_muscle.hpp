// What OpenSim's Millard2012EquilibriumMuscle does with its properties before it uses them
// (its extendFinalizeFromProperties, read from the opensim-core source; girdle's own code),
// so that a muscle read from a file gets the curves and activation bound OpenSim would use.
//
// The muscle has two formulations, chosen by fiber_damping (default 0.1; below 0.001 it is
// taken as 0) and ignore_tendon_compliance (default false):
//   classic model  (fiber_damping < 0.001 and an elastic tendon): Millard's Eq. 6, which
//                  divides by a·f_L and inverts f_V. OpenSim then requires
//                  minimum_activation ≥ 0.01, raises ActiveForceLengthCurve minimum_value
//                  to 0.1 when lower, and raises concentric_slope_at_vmax and
//                  eccentric_slope_at_vmax to half their "near vmax" slopes when lower;
//   damped model   (every other case, the default): Millard's Eq. 8. OpenSim then clamps
//                  minimum_activation to [0, 1] and sets minimum_value, concentric_slope_at_vmax
//                  and eccentric_slope_at_vmax to 0 where they are positive.
// In both, min_control must not be below minimum_activation (OpenSim refuses the model
// otherwise), and the default min_control is 0.01: OpenSim sets it from the default
// minimum_activation when the object is constructed, before the file's values are read, so
// a file's minimum_activation does not move it.
//
// fiber_damping itself adds β·ṽ·F0 to the fibre force in OpenSim's forward dynamics. girdle's
// muscle force has no damping term: OpenSim's static optimisation, which overrides each
// muscle's force by a·F̂ (F̂ = F0 f_L f_V cos α), does not use it either.
#pragma once

#include <string>
#include <vector>

#include "muscles/millard2012_curves.hpp"

namespace girdle {

/// Defaults of Millard2012EquilibriumMuscle (OpenSim 4).
inline constexpr double kMillardDefaultFiberDamping = 0.1;
inline constexpr double kMillardDefaultMinimumActivation = 0.01;
inline constexpr double kMillardDefaultMinControl = 0.01;
/// Below this damping OpenSim switches to the classic (undamped) model.
inline constexpr double kMillardMinNonzeroDamping = 0.001;

struct Millard2012MuscleProperties {
  double fiber_damping = kMillardDefaultFiberDamping;
  bool ignore_tendon_compliance = false;
  double minimum_activation = kMillardDefaultMinimumActivation;
  double min_control = kMillardDefaultMinControl;
  Millard2012CurveParameters curves;  ///< as the file gives them
};

struct Millard2012MuscleInUse {
  bool damped = true;                 ///< the damped model (Eq. 8) rather than the classic one
  double minimum_activation = 0.0;    ///< after OpenSim's clamp
  Millard2012CurveParameters curves;  ///< after OpenSim's changes
  std::vector<std::string> changes;   ///< one line per changed parameter ("minimum_value 0.1 -> 0")
};

/// OpenSim's choice of model and its changes to the curve parameters (header comment).
/// Throws ModelError (element "Millard2012EquilibriumMuscle", field minimum_activation or
/// min_control) where OpenSim refuses the muscle.
Millard2012MuscleInUse millard2012MuscleInUse(const Millard2012MuscleProperties& properties);

}  // namespace girdle
