// Muscle–tendon parameters of one Hill-type muscle (one path segment of the model) with a
// rigid tendon, and their validation.
//
// Theory: the rigid-tendon Hill muscle (DESIGN §2.3) is described by
//   F0    max_isometric_force         N     force of the fully active fibre at l̃ = 1, ṽ = 0
//   L0    optimal_fibre_length        m     fibre length of peak active force
//   LTs   tendon_slack_length         m     tendon length (constant: rigid tendon); may be 0
//   α0    pennation_at_optimal        rad   pennation at l_M = L0, in [0, π/2); the fibre
//                                           width w = L0 sin α0 stays constant
//   vmax  max_contraction_velocity    L0/s  maximum shortening velocity, in optimal fibre
//                                           lengths per second (default 10); m/s = vmax·L0
//   PCSA  pcsa                        m²    physiological cross-sectional area (energy cost)
//   V     volume                      m³    muscle volume (energy cost)
//   τact, τdeact                      s     activation / deactivation time constants
//                                           (defaults 0.015 / 0.050, Thelen 2003 in OpenSim 4)
//   a_min, a_max                      –     activation bounds, 0 ≤ a_min < a_max ≤ 1 (default
//                                           [0, 1]; OpenSim's Thelen2003Muscle uses a_min = 0.01,
//                                           kThelenMinimumActivation)
//   curves                                  the Hill curve family and constants
// When the PCSA and volume are not measured, the project's rule (reference/muscle-parameters.md,
// "Decided" 5) is PCSA = F0/σ with σ = 0.33 MPa and V = PCSA·L0: pcsaAndVolumeFromSpecificTension.
//
// Validation throws ModelError naming the muscle and the field, e.g.
//   "muscle DLTa, field 'optimal_fibre_length': L0 must be positive and finite (got -0.1 m)".
#pragma once

#include <string>

#include "muscles/muscle_curves.hpp"

namespace girdle {

/// OpenSim Thelen2003Muscle's minimum_activation.
inline constexpr double kThelenMinimumActivation = 0.01;
/// σ = F0/PCSA of the project's parameter rule (33 N/cm², Garner & Pandy 2003 values).
inline constexpr double kDefaultSpecificTension_Pa = 0.33e6;

struct MuscleParameters {
  std::string name;
  double max_isometric_force = 0.0;           ///< F0 (N)
  double optimal_fibre_length = 0.0;          ///< L0 (m)
  double tendon_slack_length = 0.0;           ///< LTs (m)
  double pennation_at_optimal = 0.0;          ///< α0 (rad)
  double max_contraction_velocity = 10.0;     ///< vmax (L0/s)
  double pcsa = 0.0;                          ///< PCSA (m²)
  double volume = 0.0;                        ///< V (m³)
  double activation_time_constant = 0.015;    ///< τact (s)
  double deactivation_time_constant = 0.050;  ///< τdeact (s)
  double min_activation = 0.0;                ///< a_min
  double max_activation = 1.0;                ///< a_max
  MuscleCurves curves{};                      ///< default De Groote 2016

  /// w = L0 sin α0 (m), the constant fibre width of the pennation model.
  double fibreWidth() const;
  /// vmax·L0 (m/s).
  double maxContractionVelocity_m_per_s() const { return max_contraction_velocity * optimal_fibre_length; }
};

/// Throws ModelError (element "muscle <name>", the field, the problem) at the first invalid
/// field: F0, L0, vmax, PCSA, V, τact, τdeact positive and finite; LTs finite and ≥ 0;
/// α0 finite in [0, π/2); 0 ≤ a_min < a_max ≤ 1; the curve constants (Thelen: γ, kPE, ε0M,
/// Af > 0, Flen > 1, 1/Flen < fv_linear_extrap_threshold < 1, 0 < fv_activation ≤ 1;
/// De Groote: finite, kPE ≠ 0, e0 > 0, d1·d2 > 0 so that f_V increases; Millard 2012: checked
/// when its curves are built, millard2012_curves.hpp).
void validate(const MuscleParameters& p);

struct PcsaAndVolume {
  double pcsa = 0.0;    ///< m²
  double volume = 0.0;  ///< m³
};
/// PCSA = F0/σ, V = PCSA·L0 (σ in Pa).
PcsaAndVolume pcsaAndVolumeFromSpecificTension(double max_isometric_force, double optimal_fibre_length,
                                               double specific_tension_Pa = kDefaultSpecificTension_Pa);

}  // namespace girdle
