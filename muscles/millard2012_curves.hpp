// The Hill curves of OpenSim's Millard2012EquilibriumMuscle (Millard, Uchida, Seth & Delp
// 2013, J Biomech Eng 135:021005): active force–length, force–velocity and passive (fibre)
// force–length, each a chain of quintic Bézier corners (muscles/quintic_bezier.hpp) placed
// from the parameters that OpenSim's ActiveForceLengthCurve, ForceVelocityCurve and
// FiberForceLengthCurve objects carry, by the rules of OpenSim's SmoothSegmentedFunctionFactory
// (read from its documentation and source; girdle's code and wording are its own). With the
// same parameters the curves are OpenSim's: the corners are closed-form, and OpenSim's x → u
// inversion converges to the same root (here to 1e-15 in u), so values agree to rounding.
//
// Notation: l̃ = l_M/L0, ṽ = v_M/(vmax L0) (lengthening positive). A corner (x0, y0, s0) →
// (x1, y1, s1) with curviness c is the segment of quintic_bezier.hpp; a user curviness k
// ∈ [0, 1] becomes c = 0.1 + 0.8 k. Outside its first and last points each curve continues
// as the straight line with its end value and slope. Every curve is C² (quintic_bezier.hpp).
//
// Active force–length f_L(l̃). Parameters (OpenSim defaults): l0 = min_norm_active_fiber_length
// (0.47 − 0.0259 = 0.4441), l1 = transition_norm_fiber_length (0.73), l3 =
// max_norm_active_fiber_length (1.8123), s = shallow_ascending_slope (0.8616), ymin =
// minimum_value (0.1); the optimum l2 = 1 and k = 1 (c = 0.9) are fixed. With the shoulder
// half-width δ = 0.05 l2 and ls = l2 − δ:
//   y1  = 1 − s (ls − l1)                      value where the shallow ascending limb begins
//   A   = (l0, ymin),                slope 0
//   B   = (l0 + ½(l1 − l0), ½ y1),   slope 1.25 y1/(l1 − l0)      steep ascending limb
//   Cp  = (l1 + ½(ls − l1), y1 + ½(1 − y1)), slope s               shallow ascending limb
//   D   = (1, 1),                    slope 0                        the optimum
//   E   = (l2 + δ + ½(l3 − l2 − δ), ½), slope −1/((l3 − δ) − (l2 + δ))   descending limb
//   F   = (l3, ymin),                slope 0
// five corners A→B→Cp→D→E→F, ymin outside [l0, l3]. (B and E take y = 0 as the foot, not
// ymin, as OpenSim does.) Defaults: B = (0.58705, 0.405224) slope 3.54339, Cp = (0.84,
// 0.905224) slope 0.8616, E = (1.43115, 0.5) slope −1.403903.
// Valid when 0 ≤ l0, l0 + √ε < l1, l1 + √ε < 1, 1 + √ε < l3, ymin ≥ 0,
// 0 ≤ s < (1 − ymin)/(1 − l1).
//
// Force–velocity f_V(ṽ). Parameters: sC = concentric_slope_at_vmax (0), sCn =
// concentric_slope_near_vmax (0.25), sI = isometric_slope (5), sE = eccentric_slope_at_vmax (0),
// sEn = eccentric_slope_near_vmax (0.15), fE = max_eccentric_velocity_force_multiplier (1.4),
// kC = concentric_curviness (0.6), kE = eccentric_curviness (0.9). Points
//   (−1, 0) slope sC;  (−0.9, 0.05 (sCn + sC)) slope sCn;  (0, 1) slope sI;
//   (0.9, fE − 0.05 (sEn + sE)) slope sEn;  (1, fE) slope sE,
// four corners, the two concentric ones with cC, the two eccentric ones with cE; outside,
// 0 + sC (ṽ + 1) and fE + sE (ṽ − 1). f_V(0) = 1, f_V(−1) = 0, f_V(1) = fE.
// Valid when fE > 1, 0 ≤ sC < 1, sC < sCn ≤ 1, sI > 1, 0 ≤ sE < fE − 1, sE ≤ sEn < fE − 1,
// kC, kE ∈ [0, 1].
//
// Passive force–length f_PE(l̃). Parameters: e0 = strain_at_zero_force (0), e1 =
// strain_at_one_norm_force (0.7), and the optional kLow = stiffness_at_low_force, kIso =
// stiffness_at_one_norm_force, k = curviness, all three given or none (then kLow = 0.2, kIso =
// 2/(e1 − e0), k = 0.75, OpenSim's fitted defaults). With xZ = 1 + e0, xI = 1 + e1,
// Δ = min(0.1/kIso, 0.1 (xI − xZ)), the toe point (xZ + Δ, kLow Δ/2):
//   (xZ, 0) slope 0 → (xZ + Δ, kLow Δ/2) slope kLow → (xI, 1) slope kIso,
// zero below xZ, 1 + kIso (l̃ − xI) beyond xI. f_PE(xI) = 1. Defaults: kIso = 2.857143,
// Δ = 0.035, toe (1.035, 0.0035).
// Valid when e1 > e0, kIso > 1/(e1 − e0), 0 < kLow < 1/(e1 − e0), k ∈ [0, 1].
//
// What a Millard2012EquilibriumMuscle changes in these parameters before it builds the curves
// (damped or classic model) is in muscles/millard2012_muscle.hpp.
#pragma once

#include <optional>

#include "muscles/curve_value.hpp"
#include "muscles/quintic_bezier.hpp"

namespace girdle {

/// The properties of OpenSim's three curve objects, under OpenSim's names, with its defaults.
struct Millard2012CurveParameters {
  struct ActiveForceLength {
    double min_norm_active_fiber_length = 0.47 - 0.0259;
    double transition_norm_fiber_length = 0.73;
    double max_norm_active_fiber_length = 1.8123;
    double shallow_ascending_slope = 0.8616;
    double minimum_value = 0.1;
  };
  struct ForceVelocity {
    double concentric_slope_at_vmax = 0.0;
    double concentric_slope_near_vmax = 0.25;
    double isometric_slope = 5.0;
    double eccentric_slope_at_vmax = 0.0;
    double eccentric_slope_near_vmax = 0.15;
    double max_eccentric_velocity_force_multiplier = 1.4;
    double concentric_curviness = 0.6;
    double eccentric_curviness = 0.9;
  };
  struct FiberForceLength {
    double strain_at_zero_force = 0.0;
    double strain_at_one_norm_force = 0.7;
    std::optional<double> stiffness_at_low_force;  ///< all three optional values given, or none
    std::optional<double> stiffness_at_one_norm_force;
    std::optional<double> curviness;
    double stiffnessAtLowForceInUse() const { return stiffness_at_low_force.value_or(0.2); }
    double stiffnessAtOneNormForceInUse() const {
      return stiffness_at_one_norm_force.value_or(2.0 / (strain_at_one_norm_force - strain_at_zero_force));
    }
    double curvinessInUse() const { return curviness.value_or(0.75); }
  };
  ActiveForceLength active_force_length;
  ForceVelocity force_velocity;
  FiberForceLength fiber_force_length;
};

/// OpenSim's scaling of a user curviness k ∈ [0, 1] to the corner curviness c = 0.1 + 0.8 k.
inline double millardCornerCurviness(double k) { return 0.1 + 0.8 * k; }

class Millard2012Curves {
 public:
  /// OpenSim's default curve objects (minimum_value 0.1: before any damped-model change).
  Millard2012Curves() : Millard2012Curves(Millard2012CurveParameters{}) {}
  /// Builds the three curves. Throws ModelError (element "Millard2012 curves", field e.g.
  /// "ActiveForceLengthCurve.shallow_ascending_slope") for parameters outside the ranges of
  /// the header comment or corners that are not C-shaped.
  explicit Millard2012Curves(const Millard2012CurveParameters& parameters);
  /// Curves placed by other rules than the ones above, e.g. those of the OpenSim 3.0
  /// development versions that computed OpenSim's Millard reference results (the peer test
  /// rebuilds them); parameters() is then nullptr.
  static Millard2012Curves fromCurves(const QuinticBezierCurve& active_force_length,
                                      const QuinticBezierCurve& force_velocity,
                                      const QuinticBezierCurve& fiber_force_length);

  /// The parameters the curves were built from; nullptr for fromCurves.
  const Millard2012CurveParameters* parameters() const { return parameters_ ? &*parameters_ : nullptr; }
  const QuinticBezierCurve& activeForceLengthCurve() const { return active_; }
  const QuinticBezierCurve& forceVelocityCurve() const { return force_velocity_; }
  const QuinticBezierCurve& fiberForceLengthCurve() const { return passive_; }

  CurveValue activeForceLength(double norm_fibre_length) const { return active_.evaluate(norm_fibre_length); }
  CurveValue forceVelocity(double norm_fibre_velocity) const { return force_velocity_.evaluate(norm_fibre_velocity); }
  CurveValue passiveForceLength(double norm_fibre_length) const { return passive_.evaluate(norm_fibre_length); }

 private:
  Millard2012Curves(const QuinticBezierCurve& a, const QuinticBezierCurve& v, const QuinticBezierCurve& p)
      : active_(a), force_velocity_(v), passive_(p) {}
  std::optional<Millard2012CurveParameters> parameters_;
  QuinticBezierCurve active_, force_velocity_, passive_;
};

}  // namespace girdle
