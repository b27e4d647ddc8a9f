// The Millard 2012 curves of the OpenSim 3.0 development versions (2012), with which
// OpenSim computed std_Millard2012EquilibriumMuscle_arm26_StaticOptimization_*.sto: OpenSim's
// own test still compares today's Millard2012EquilibriumMuscle with those files, at 0.04 and
// 5 N (Applications/Analyze/tests/testStaticOptimization.cpp) rather than the 0.025 and 4 N
// of Thelen2003Muscle, because its curves have changed since. Built here from girdle's quintic
// Bézier corners (muscles/quintic_bezier.hpp) by the rules of those versions, read from the
// opensim-core history (girdle's own code):
//   ActiveForceLengthCurve defaults min_norm_active_fiber_length 0.47 − 0.0259,
//     transition_norm_fiber_length 0.6259, max_norm_active_fiber_length 1.57 + 0.0259,
//     shallow_ascending_slope 0.8616, curviness 1 (c = 0.9); the factory of the time takes the
//     shoulder half-width δ = 0.0259 (today 0.05), puts the steep-limb midpoint at
//     l0 + δ + ½(l1 − l0 − δ) with slope y1/(l1 − l0 − δ) (today without δ and with a factor
//     1.25) and the descending midpoint at 1 + δ + ½((l3 − δ) − (1 + δ));
//   ForceVelocityInverseCurve defaults min_concentric_slope 0.1, isometric_slope 5,
//     min_eccentric_slope 0.1, max_eccentric_velocity_force_multiplier 1.8,
//     concentric_curviness 0.4, eccentric_curviness 0.9, from which the muscle built its
//     force–velocity curve of two corners, (−1, 0) slope 0.1 → (0, 1) slope 5 → (1, 1.8)
//     slope 0.1 (today four corners through ±0.9).
// The passive curve does not enter the static optimisation (its force is not applied), so
// today's default is used for it.
#pragma once

#include "muscles/millard2012_curves.hpp"

namespace girdle::test {

inline Millard2012Curves millard2012OpenSim30Curves() {
  const double l0 = 0.47 - 0.0259, l1 = 0.6259, l2 = 1.0, l3 = 1.57 + 0.0259, s = 0.8616, ymin = 0.1;
  const double c = millardCornerCurviness(1.0), delta = 0.0259 * l2, ls = l2 - delta;
  const double y1 = 1.0 - s * (ls - l1);
  const double xb = l0 + delta + 0.5 * (l1 - (l0 + delta)), yb = 0.5 * y1, sb = y1 / (l1 - (l0 + delta));
  const double xc = l1 + 0.5 * (ls - l1), yc = y1 + 0.5 * (1.0 - y1);
  const double xe = (l2 + delta) + 0.5 * ((l3 - delta) - (l2 + delta)), se = -1.0 / ((l3 - delta) - (l2 + delta));
  const QuinticBezierSegment active[] = {
      quinticBezierCorner(l0, ymin, 0.0, xb, yb, sb, c), quinticBezierCorner(xb, yb, sb, xc, yc, s, c),
      quinticBezierCorner(xc, yc, s, l2, 1.0, 0.0, c), quinticBezierCorner(l2, 1.0, 0.0, xe, 0.5, se, c),
      quinticBezierCorner(xe, 0.5, se, l3, ymin, 0.0, c)};
  const double slope_c = 0.1, slope_iso = 5.0, slope_e = 0.1, f_ecc = 1.8;
  const QuinticBezierSegment velocity[] = {
      quinticBezierCorner(-1.0, 0.0, slope_c, 0.0, 1.0, slope_iso, millardCornerCurviness(0.4)),
      quinticBezierCorner(0.0, 1.0, slope_iso, 1.0, f_ecc, slope_e, millardCornerCurviness(0.9))};
  const Millard2012Curves today;
  return Millard2012Curves::fromCurves(QuinticBezierCurve(active, 5, 0.0, 0.0),
                                       QuinticBezierCurve(velocity, 2, slope_c, slope_e),
                                       today.fiberForceLengthCurve());
}

}  // namespace girdle::test
