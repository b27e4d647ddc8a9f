// Hill curves of Thelen (2003), "Adjustment of muscle mechanics model parameters to simulate
// dynamic contractions in older adults", J Biomech Eng 125:70–77, exactly as OpenSim 4
// implements them in Thelen2003Muscle (opensim-core OpenSim/Actuators/Thelen2003Muscle.cpp:
// calcfal, calcfpe, calcdlceN, calcfvInv, calcActiveFiberForceAlongTendon), so that girdle's
// results can be compared with OpenSim's. Formulas re-derived here, no code copied.
//
// Notation: l̃ = l_M/L0, ṽ = v_M/v_max (v_max = 10 L0/s; lengthening positive), a activation.
// OpenSim 4 defaults (constructProperties): γ = KshapeActive = 0.45, kPE = KshapePassive = 5,
// ε0M = FmaxMuscleStrain = 0.6, Af = 0.25, Flen = 1.4 (was 1.8 before OpenSim 4),
// fv_linear_extrap_threshold = 0.95, minimum_activation = 0.01, τact = 0.015 s,
// τdeact = 0.050 s (the last three live in MuscleParameters). FmaxTendonStrain (0.04) only
// shapes the compliant tendon, which a rigid-tendon model does not have.
//
// Active force–length:  f_L = exp(−(l̃ − 1)²/γ),  f_L' = −2 (l̃ − 1)/γ · f_L.   f_L(1) = 1.
// Passive force–length (OpenSim sets it to zero below the optimal length):
//   f_PE = (exp(kPE (l̃ − 1)/ε0M) − 1)/(exp(kPE) − 1) for l̃ > 1, 0 otherwise; f_PE(1 + ε0M) = 1.
//   Kink at l̃ = 1: the slope jumps from 0 to kPE/(ε0M (e^kPE − 1)) = 0.05653 (defaults);
//   the derivative returned at l̃ = 1 is the left one (0).
//
// Force–velocity. Thelen writes the fibre velocity as a function of the force. With
// F̂ = f_V (the active fibre force over a·f_L·F0), V(a) = 0.25 + 0.75 a and u = ṽ/V(a):
//   concentric, 0 < F̂ ≤ 1:        u = (F̂ − 1)/(1 + F̂/Af)
//   eccentric,  1 < F̂ < F̂*:       u = (Flen − 1)(F̂ − 1)/((2 + 2/Af)(Flen − F̂))
// with F̂* = fv_linear_extrap_threshold · Flen (= 1.33). Outside (F̂ ≤ 0 or F̂ ≥ F̂*) OpenSim
// extends the curve by its tangent at the last valid point (calcdlceN's "linear
// extrapolation"): u = −1 + (1 + 1/Af) F̂ below, u = u* + s* (F̂ − F̂*) above, with
// u* = u(F̂*) = 0.188571 and s* = du/dF̂(F̂*) = (Flen − 1)²/((2 + 2/Af)(Flen − F̂*)²) = 3.265306
// (defaults). Without the extrapolation the eccentric branch would approach the asymptote Flen
// only as u → ∞ and the inverse would be ill-conditioned; with it f_V grows linearly
// (slope 1/s* = 0.30625 per unit u) and is unbounded.
// Its explicit inverse (what a rigid-tendon model needs: the kinematics give ṽ, the force
// follows), with c = 2 + 2/Af and d = Flen − 1:
//   u ≤ −1:          f_V = 0                       (OpenSim clamps calcfvInv's result at 0)
//   −1 < u ≤ 0:      f_V = (1 + u)/(1 − u/Af)       f_V' = (1 + 1/Af)/(1 − u/Af)²
//   0 < u < u*:      f_V = (d + c Flen u)/(d + c u) f_V' = c d (Flen − 1)/(d + c u)²
//   u ≥ u*:          f_V = F̂* + (u − u*)/s*        f_V' = 1/s*
// and df_V/dṽ = f_V'/V(a). f_V(0) = 1, f_V(−1) = 0. The curve is C0 everywhere and C1 at u*,
// but has kinks at u = −1 (slope 1/(1 + 1/Af) = 0.2 → 0) and at u = 0 (slope 1 + 1/Af = 5 on
// the concentric side, c = 10 on the eccentric side: Thelen's choice of (2 + 2/Af) makes the
// eccentric slope twice the concentric one). At a kink the derivative returned is the left one.
// OpenSim inverts the curve by Newton iteration to 1e-6 in ṽ; this inverse is exact.
//
// The activation in V(a): Thelen's f_V depends on a. Force–activation linearity, which the
// sharing problem needs, holds only when V is evaluated at a fixed activation. OpenSim's
// static optimisation does exactly that: StaticOptimizationTarget computes each muscle's
// force per unit activation with calcInextensibleTendonActiveFiberForce(s, 1.0), i.e. V = 1.
// Thelen2003Curves::fv_activation (default 1) is that fixed activation.
#pragma once

#include "muscles/curve_value.hpp"

namespace girdle {

struct Thelen2003Curves {
  double active_shape = 0.45;                ///< γ, KshapeActive
  double passive_shape = 5.0;                ///< kPE, KshapePassive
  double passive_strain_at_one = 0.6;        ///< ε0M, FmaxMuscleStrain
  double af = 0.25;                          ///< Af, force–velocity shape factor
  double flen = 1.4;                         ///< Flen, eccentric force asymptote (F̂ → Flen)
  double fv_linear_extrap_threshold = 0.95;  ///< F̂* / Flen where the linear extension starts; in (1/Flen, 1)
  double fv_activation = 1.0;                ///< the fixed a in V(a) used by MuscleCurves::forceVelocity; in (0, 1]

  /// OpenSim 4's defaults (the same as Thelen2003Curves{}).
  static Thelen2003Curves openSim4() { return {}; }

  // Derived constants of the force–velocity curve (see the header comment).
  double eccentricShape() const { return 2.0 + 2.0 / af; }                         ///< c = 2 + 2/Af
  double extrapolationForce() const { return fv_linear_extrap_threshold * flen; }  ///< F̂*
  double extrapolationVelocity() const;                                            ///< u* = u(F̂*)
  double extrapolationSlope() const;                                               ///< s* = du/dF̂ at F̂*
};

CurveValue thelenActiveForceLength(const Thelen2003Curves& c, double norm_fibre_length);
CurveValue thelenPassiveForceLength(const Thelen2003Curves& c, double norm_fibre_length);

/// f_V(ṽ) at activation a in V(a): the explicit inverse of Thelen's relation (header comment).
CurveValue thelenForceVelocity(const Thelen2003Curves& c, double norm_fibre_velocity, double activation);

/// Thelen's own direction: the normalised fibre velocity ṽ at which a fibre at activation a
/// develops the force–velocity multiplier f_V (OpenSim calcdlceN divided by a·f_L, which it
/// does not depend on), with d ṽ/d f_V. Defined for every f_V (linear extension outside).
CurveValue thelenFibreVelocityFromMultiplier(const Thelen2003Curves& c, double force_velocity_multiplier,
                                             double activation);

}  // namespace girdle
