// OpenSim's Millard 2012 curves (muscles/millard2012_curves.hpp) with OpenSim's default
// parameters: the corner values that define them (f_L(1) = 1, f_V(0) = 1, f_V(−1) = 0,
// f_V(1) = the eccentric multiplier, f_PE(1 + e1) = 1, f_PE = 0 below 1 + e0, minimum_value
// outside the active range), the value at the u = ½ point of several corners worked out by hand
// from the corner geometry (tangent-line intersection, control points, Bernstein weights
// (1, 5, 10, 10, 5, 1)/32), exact derivatives against central differences, C¹ and C² at every
// segment join, a file's parameters overriding the defaults, and refused parameters.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "multibody/model_error.hpp"
#include "muscles/millard2012_curves.hpp"

using namespace girdle;

namespace {

using Curve = std::function<CurveValue(double)>;

Millard2012CurveParameters dampedDefaults() {
  Millard2012CurveParameters p;
  p.active_force_length.minimum_value = 0.0;  // what OpenSim's damped (default) muscle uses
  return p;
}

double joinX(const QuinticBezierCurve& bezier, std::size_t i) {
  return i < bezier.segmentCount() ? bezier.segment(i).x[0] : bezier.xEnd();
}

// dy/dx and d²y/dx² against central differences on a grid; the second derivative not within
// 2h of a join, where the third derivative jumps and the difference quotient is off by O(h).
void expectDerivativesMatch(const Curve& f, const QuinticBezierCurve& bezier, double lo, double hi) {
  const double h = 1e-6;
  int checked = 0;
  for (int k = 0; k <= 2000; ++k) {
    const double x = lo + (hi - lo) * k / 2000.0;
    const double fd = (f(x + h).value - f(x - h).value) / (2 * h);
    EXPECT_NEAR(f(x).derivative, fd, 2e-7 * std::max(1.0, std::abs(fd))) << "at " << x;
    bool near_join = false;
    for (std::size_t i = 0; i <= bezier.segmentCount(); ++i)
      near_join = near_join || std::abs(x - joinX(bezier, i)) < 2 * h;
    if (near_join) continue;
    const double fd2 = (f(x + h).derivative - f(x - h).derivative) / (2 * h);
    EXPECT_NEAR(bezier.secondDerivative(x), fd2, 2e-5 * std::max(1.0, std::abs(fd2))) << "at " << x;
    ++checked;
  }
  EXPECT_GT(checked, 1000);
}

// Value, slope and curvature agree on both sides of every segment join and of both ends, to
// what a step of 2e across the join changes them by.
void expectC2Joins(const Curve& f, const QuinticBezierCurve& bezier) {
  const double e = 1e-9;
  for (std::size_t i = 0; i <= bezier.segmentCount(); ++i) {
    const double x = joinX(bezier, i);
    const CurveValue left = f(x - e), right = f(x + e);
    EXPECT_NEAR(left.value, right.value, 1e-14 + 2.01 * e * std::abs(f(x).derivative)) << "join at " << x;
    EXPECT_NEAR(left.derivative, right.derivative, 1e-6) << "join at " << x;
    EXPECT_NEAR(bezier.secondDerivative(x - e), bezier.secondDerivative(x + e), 1e-4) << "join at " << x;
  }
}

}  // namespace

TEST(Millard2012Curves, ActiveForceLengthCornerValues) {
  for (double minimum : {0.0, 0.1}) {
    Millard2012CurveParameters p;
    p.active_force_length.minimum_value = minimum;
    const Millard2012Curves c(p);
    EXPECT_NEAR(c.activeForceLength(1.0).value, 1.0, 1e-15);
    EXPECT_NEAR(c.activeForceLength(1.0).derivative, 0.0, 1e-13);
    // minimum_value at both ends and outside [l0, l3] (flat), honoured for 0 and 0.1.
    for (double l : {0.0, 0.3, 0.4441, 1.8123, 2.0, 3.0}) {
      EXPECT_NEAR(c.activeForceLength(l).value, minimum, 1e-14) << l;
      EXPECT_NEAR(c.activeForceLength(l).derivative, 0.0, 1e-12) << l;
    }
    // The join points: y1 = 1 − 0.8616 (0.95 − 0.73) = 0.810448.
    EXPECT_NEAR(c.activeForceLength(0.58705).value, 0.405224, 1e-14);  // B = (l0 + l1)/2
    EXPECT_NEAR(c.activeForceLength(0.58705).derivative, 1.25 * 0.810448 / 0.2859, 1e-11);
    EXPECT_NEAR(c.activeForceLength(0.84).value, 0.905224, 1e-14);  // Cp
    EXPECT_NEAR(c.activeForceLength(0.84).derivative, 0.8616, 1e-11);
    EXPECT_NEAR(c.activeForceLength(1.43115).value, 0.5, 1e-14);  // E
    EXPECT_NEAR(c.activeForceLength(1.43115).derivative, -1.0 / 0.7123, 1e-11);
  }
}

TEST(Millard2012Curves, ActiveForceLengthByHandAtCornerMidpoints) {
  const Millard2012Curves c(dampedDefaults());
  // Corner Cp → D: (0.84, 0.905224) slope 0.8616 to (1, 1) slope 0; the tangents meet at
  // (0.95, 1); c = 0.9 gives P1 = P2 = (0.939, 0.9905224), P3 = P4 = (0.955, 1); at u = ½
  // x = (0.84 + 15·0.939 + 15·0.955 + 1)/32 = 0.9453125, y = (0.905224 + 15·0.9905224 + 15 + 1)/32.
  EXPECT_NEAR(c.activeForceLength(0.9453125).value, (0.905224 + 15 * 0.9905224 + 16.0) / 32.0, 1e-14);
  // Corner D → E: (1, 1) slope 0 to (1.43115, 0.5) slope −1/0.7123; the tangents meet at
  // (1.43115 − 0.5·0.7123, 1) = (1.075, 1); P1 = P2 = (1.0675, 1), P3 = P4 = (1.110615, 0.95);
  // at u = ½ y = (1 + 15 + 15·0.95 + 0.5)/32 = 0.9609375.
  const double x_de = (1.0 + 15 * 1.0675 + 15 * 1.110615 + 1.43115) / 32.0;
  EXPECT_NEAR(c.activeForceLength(x_de).value, 0.9609375, 1e-14);
}

TEST(Millard2012Curves, ForceVelocityCornerValues) {
  const Millard2012Curves c(dampedDefaults());
  EXPECT_NEAR(c.forceVelocity(0.0).value, 1.0, 1e-15);
  EXPECT_NEAR(c.forceVelocity(0.0).derivative, 5.0, 1e-12);
  EXPECT_NEAR(c.forceVelocity(-1.0).value, 0.0, 1e-15);
  EXPECT_NEAR(c.forceVelocity(1.0).value, 1.4, 1e-15);
  EXPECT_NEAR(c.forceVelocity(-0.9).value, 0.05 * 0.25, 1e-15);  // 0.05 (sCn + sC)
  EXPECT_NEAR(c.forceVelocity(-0.9).derivative, 0.25, 1e-12);
  EXPECT_NEAR(c.forceVelocity(0.9).value, 1.4 - 0.05 * 0.15, 1e-15);
  EXPECT_NEAR(c.forceVelocity(0.9).derivative, 0.15, 1e-12);
  // Beyond ±vmax: the end values with the end slopes (0 by default).
  EXPECT_NEAR(c.forceVelocity(-1.5).value, 0.0, 1e-15);
  EXPECT_NEAR(c.forceVelocity(2.0).value, 1.4, 1e-15);
  // Corner (0, 1) slope 5 → (0.9, 1.3925) slope 0.15, c = 0.1 + 0.8·0.9 = 0.82: the tangents
  // meet at xc = (1.3925 − 1 − 0.15·0.9)/(5 − 0.15) = 0.2575/4.85 = 0.0530928, yc = 1 + 5 xc;
  // P1 = P2 = 0.82 (xc, yc − 1) + (0, 1), P3 = P4 = (0.9, 1.3925) + 0.82 (xc − 0.9, yc − 1.3925).
  const double xc = 0.2575 / 4.85, yc = 1.0 + 5.0 * xc, k = 0.82;
  const double x_mid = (0.0 + 15 * (k * xc) + 15 * (0.9 + k * (xc - 0.9)) + 0.9) / 32.0;
  const double y_mid = (1.0 + 15 * (1.0 + k * (yc - 1.0)) + 15 * (1.3925 + k * (yc - 1.3925)) + 1.3925) / 32.0;
  EXPECT_NEAR(x_mid, 0.144877577, 1e-9);
  EXPECT_NEAR(c.forceVelocity(x_mid).value, y_mid, 1e-14);
  EXPECT_NEAR(y_mid, 1.249458199, 1e-9);
}

TEST(Millard2012Curves, PassiveForceLengthCornerValues) {
  const Millard2012Curves c(dampedDefaults());
  // Defaults: e0 = 0, e1 = 0.7, kIso = 2/0.7, kLow = 0.2, curviness 0.75 (c = 0.7),
  // Δ = min(0.1/kIso, 0.1·0.7) = 0.035, toe point (1.035, 0.2·0.0175 = 0.0035).
  EXPECT_NEAR(c.passiveForceLength(1.7).value, 1.0, 1e-15);
  EXPECT_NEAR(c.passiveForceLength(1.7).derivative, 2.0 / 0.7, 1e-11);
  EXPECT_NEAR(c.passiveForceLength(1.035).value, 0.0035, 1e-15);
  EXPECT_NEAR(c.passiveForceLength(1.035).derivative, 0.2, 1e-12);
  for (double l : {0.3, 0.9}) {
    EXPECT_EQ(c.passiveForceLength(l).value, 0.0) << l;
    EXPECT_EQ(c.passiveForceLength(l).derivative, 0.0) << l;
  }
  // At 1 + e0 itself the corner's own slope, zero to the rounding of its tangent intersection.
  EXPECT_NEAR(c.passiveForceLength(1.0).value, 0.0, 1e-16);
  EXPECT_NEAR(c.passiveForceLength(1.0).derivative, 0.0, 1e-15);
  EXPECT_NEAR(c.passiveForceLength(2.0).value, 1.0 + (2.0 / 0.7) * 0.3, 1e-12);  // straight beyond 1 + e1
  // Corner (1, 0) slope 0 → (1.035, 0.0035) slope 0.2: the tangents meet at (1.0175, 0);
  // P1 = P2 = (1.01225, 0), P3 = P4 = (1.02275, 0.00105); at u = ½ x = 1.0175 and
  // y = (15·0.00105 + 0.0035)/32 = 0.0006015625.
  EXPECT_NEAR(c.passiveForceLength(1.0175).value, 0.0006015625, 1e-15);
  // Corner (1.035, 0.0035) slope 0.2 → (1.7, 1) slope 2/0.7: xc = 1.375026882, yc = 0.071505376;
  // at u = ½ (x, y) = (1.3724395161, 0.2194019657).
  EXPECT_NEAR(c.passiveForceLength(1.3724395161290324).value, 0.2194019657258065, 1e-13);
  // strain_at_zero_force moves the whole curve: zero below 1 + e0.
  Millard2012CurveParameters shifted = dampedDefaults();
  shifted.fiber_force_length.strain_at_zero_force = 0.1;
  const Millard2012Curves s(shifted);
  EXPECT_EQ(s.passiveForceLength(1.09).value, 0.0);
  EXPECT_GT(s.passiveForceLength(1.11).value, 0.0);
  EXPECT_NEAR(s.passiveForceLength(1.7).value, 1.0, 1e-15);
  EXPECT_NEAR(s.passiveForceLength(1.7).derivative, 2.0 / 0.6, 1e-11);  // kIso = 2/(e1 − e0)
}

TEST(Millard2012Curves, DerivativesExactAndJoinsC2) {
  const Millard2012Curves c(dampedDefaults());
  const Curve fl = [&](double x) { return c.activeForceLength(x); };
  const Curve fv = [&](double x) { return c.forceVelocity(x); };
  const Curve fpe = [&](double x) { return c.passiveForceLength(x); };
  expectDerivativesMatch(fl, c.activeForceLengthCurve(), 0.2, 2.1);
  expectDerivativesMatch(fv, c.forceVelocityCurve(), -1.3, 1.3);
  expectDerivativesMatch(fpe, c.fiberForceLengthCurve(), 0.8, 2.0);
  expectC2Joins(fl, c.activeForceLengthCurve());
  expectC2Joins(fv, c.forceVelocityCurve());
  expectC2Joins(fpe, c.fiberForceLengthCurve());
  EXPECT_EQ(c.activeForceLengthCurve().segmentCount(), 5u);
  EXPECT_EQ(c.forceVelocityCurve().segmentCount(), 4u);
  EXPECT_EQ(c.fiberForceLengthCurve().segmentCount(), 2u);
}

TEST(Millard2012Curves, MonotoneWhereTheyShouldBe) {
  const Millard2012Curves c(dampedDefaults());
  double previous = -1.0;
  for (int k = 0; k <= 400; ++k) {  // f_V increases over [−1, 1]
    const double v = -1.0 + k / 200.0, f = c.forceVelocity(v).value;
    EXPECT_GE(f, previous - 1e-15) << v;
    previous = f;
  }
  previous = -1.0;
  for (int k = 0; k <= 400; ++k) {  // f_L rises to 1 at l̃ = 1
    const double l = 0.4441 + (1.0 - 0.4441) * k / 400.0, f = c.activeForceLength(l).value;
    EXPECT_GE(f, previous - 1e-15) << l;
    EXPECT_LE(f, 1.0 + 1e-15) << l;
    previous = f;
  }
}

TEST(Millard2012Curves, FileParametersOverrideDefaults) {
  Millard2012CurveParameters p = dampedDefaults();
  p.force_velocity.max_eccentric_velocity_force_multiplier = 1.8;
  p.force_velocity.isometric_slope = 3.0;
  p.active_force_length.max_norm_active_fiber_length = 1.6;
  p.fiber_force_length.strain_at_one_norm_force = 0.6;
  p.fiber_force_length.stiffness_at_low_force = 0.3;
  p.fiber_force_length.stiffness_at_one_norm_force = 5.0;
  p.fiber_force_length.curviness = 0.5;
  const Millard2012Curves c(p);
  EXPECT_NEAR(c.forceVelocity(1.0).value, 1.8, 1e-15);
  EXPECT_NEAR(c.forceVelocity(0.0).derivative, 3.0, 1e-12);
  EXPECT_NEAR(c.activeForceLength(1.6).value, 0.0, 1e-15);
  EXPECT_GT(c.activeForceLength(1.55).value, 0.0);
  EXPECT_NEAR(c.passiveForceLength(1.6).value, 1.0, 1e-15);
  EXPECT_NEAR(c.passiveForceLength(1.6).derivative, 5.0, 1e-11);
  // Δ = min(0.1/5, 0.06) = 0.02: toe (1.02, 0.3·0.01).
  EXPECT_NEAR(c.passiveForceLength(1.02).value, 0.003, 1e-15);
  EXPECT_NEAR(c.passiveForceLength(1.02).derivative, 0.3, 1e-12);
}

TEST(Millard2012Curves, RefusesParametersOpenSimRefuses) {
  const auto fieldOf = [](const std::function<void(Millard2012CurveParameters&)>& edit) {
    Millard2012CurveParameters p;
    edit(p);
    try {
      Millard2012Curves c(p);
    } catch (const ModelError& e) {
      return e.field();
    }
    return std::string("accepted");
  };
  EXPECT_EQ(fieldOf([](auto& p) { p.active_force_length.transition_norm_fiber_length = 1.0; }),
            "ActiveForceLengthCurve.transition_norm_fiber_length");
  EXPECT_EQ(fieldOf([](auto& p) { p.active_force_length.shallow_ascending_slope = 4.0; }),
            "ActiveForceLengthCurve.shallow_ascending_slope");
  EXPECT_EQ(fieldOf([](auto& p) { p.active_force_length.minimum_value = -0.1; }),
            "ActiveForceLengthCurve.minimum_value");
  EXPECT_EQ(fieldOf([](auto& p) { p.force_velocity.max_eccentric_velocity_force_multiplier = 1.0; }),
            "ForceVelocityCurve.max_eccentric_velocity_force_multiplier");
  EXPECT_EQ(fieldOf([](auto& p) { p.force_velocity.isometric_slope = 0.9; }), "ForceVelocityCurve.isometric_slope");
  EXPECT_EQ(fieldOf([](auto& p) { p.force_velocity.eccentric_curviness = 1.2; }),
            "ForceVelocityCurve.eccentric_curviness");
  EXPECT_EQ(fieldOf([](auto& p) { p.fiber_force_length.strain_at_one_norm_force = -0.1; }),
            "FiberForceLengthCurve.strain_at_one_norm_force");
  EXPECT_EQ(fieldOf([](auto& p) { p.fiber_force_length.stiffness_at_low_force = 0.2; }), "FiberForceLengthCurve");
  EXPECT_EQ(fieldOf([](auto&) {}), "accepted");
}
