// Smooth closed-form Hill curves of De Groote, Kinney, Rao & Fregly (2016), "Evaluation of
// direct collocation optimal control problem formulations for solving the muscle redundancy
// problem", Ann Biomed Eng 44:2922–2936 (supplement), as used by girdle by default.
//
// Theory (l̃ = l_M/L0 normalised fibre length, ṽ = v_M/(v_max) normalised fibre velocity,
// v_max = 10 L0/s by default, lengthening positive, all curves dimensionless):
//   active force–length, a sum of three Gaussian-like bumps
//     f_L(l̃) = Σ_{i=1..3} b1i · exp(−½ (l̃ − b2i)² / (b3i + b4i l̃)²),
//     f_L'(l̃) = −Σ g_i (l̃ − b2i)(b3i + b2i b4i)/(b3i + b4i l̃)³;
//   force–velocity (an inverse-hyperbolic-sine fit)
//     f_V(ṽ) = d1 · asinh(d2 ṽ + d3) + d4 = d1 ln((d2 ṽ + d3) + sqrt((d2 ṽ + d3)² + 1)) + d4,
//     f_V'(ṽ) = d1 d2 / sqrt((d2 ṽ + d3)² + 1),   inverse ṽ = (sinh((f − d4)/d1) − d3)/d2;
//   passive force–length
//     f_PE(l̃) = (exp(kPE (l̃ − 1)/e0) − 1)/(exp(kPE) − 1),  kPE = 4, e0 = 0.6,
//     f_PE'(l̃) = kPE/e0 · exp(kPE (l̃ − 1)/e0)/(exp(kPE) − 1).
// All three are C∞. Their known blemishes, kept on purpose because they are the published
// curves: with the original constants f_L(1) = 0.99943, f_V(0) = 1.00212, f_V(−1) = 0.01084
// and f_V < 0 for ṽ < −1.0333; f_PE(1) = 0 and f_PE < 0 for l̃ < 1 (down to −1/(e⁴ − 1) =
// −0.0187 as l̃ → −∞). muscle_force.hpp clamps f_V at zero; f_PE is used as it is.
// The second bump's width b32 + b42 l̃ vanishes at l̃ = 0.14947; there the bump is taken as
// zero (its limit), never NaN.
//
// Constants (see reference/muscle-curves.md §4.2):
//   original()        — the constants of De Groote's own code (simtk.org optcntrlmuscle), as
//                       quoted in the reference (b11 = 0.814483478343008, d1 = −0.318323436899127, …).
//   openSimAdjusted() — OpenSim's DeGrooteFregly2016Muscle: b11 = 0.8150671134243542 so that
//                       f_L(1) = 1, and d1 = −0.3211346127989808, d2 = −8.149, d3 = −0.374,
//                       d4 = 0.8825327733249912 so that f_V passes through (−1, 0) and (0, 1).
//                       OpenSim also shifts its passive curve to be zero at l̃ = 0.2; that
//                       change is NOT reproduced here (the passive curve is the original one).
#pragma once

#include <array>

#include "muscles/curve_value.hpp"

namespace girdle {

struct DeGroote2016Curves {
  /// active[i] = {b1i, b2i, b3i, b4i} of bump i (amplitude, centre, width, width slope).
  std::array<std::array<double, 4>, 3> active{{
      {0.814483478343008, 1.055033428970575, 0.162384573599574, 0.063303448465465},
      {0.433004984392647, 0.716775413397760, -0.029947116970696, 0.200356847296188},
      {0.1, 1.0, 0.35355339059327373, 0.0},  // b33 = 0.5·sqrt(0.5)
  }};
  /// {d1, d2, d3, d4} of the force–velocity curve.
  std::array<double, 4> force_velocity{-0.318323436899127, -8.149156043475250, -0.374121508647863, 0.885644059915004};
  double passive_shape = 4.0;          ///< kPE (dimensionless)
  double passive_strain_at_one = 0.6;  ///< e0: fibre strain at which f_PE = 1

  /// The constants of De Groote's code (the default; the same as DeGroote2016Curves{}).
  static DeGroote2016Curves original() { return {}; }
  /// OpenSim's adjusted active and force–velocity constants (see the header comment).
  static DeGroote2016Curves openSimAdjusted();
};

CurveValue deGrooteActiveForceLength(const DeGroote2016Curves& c, double norm_fibre_length);
CurveValue deGrooteForceVelocity(const DeGroote2016Curves& c, double norm_fibre_velocity);
CurveValue deGrootePassiveForceLength(const DeGroote2016Curves& c, double norm_fibre_length);
/// Inverse of the force–velocity curve: the ṽ at which f_V(ṽ) = f (defined for every f).
double deGrooteFibreVelocityFromMultiplier(const DeGroote2016Curves& c, double force_velocity_multiplier);

}  // namespace girdle
