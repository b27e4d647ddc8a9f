// Hill curves: values at known points (numbers worked out by hand from the closed forms, see
// the comments), exact derivatives against central differences, and Thelen's explicit
// force–velocity inverse against its forward relation.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

#include "muscles/muscle_curves.hpp"

using namespace girdle;

namespace {

// Central difference of a curve's value; h chosen for ~1e-10 truncation + rounding error.
double centralDifference(const std::function<CurveValue(double)>& f, double x, double h = 1e-6) {
  return (f(x + h).value - f(x - h).value) / (2.0 * h);
}

std::vector<double> grid(double lo, double hi, int n) {
  std::vector<double> out;
  for (int k = 0; k <= n; ++k) out.push_back(lo + (hi - lo) * k / n);
  return out;
}

// Checks f' against a central difference at every x of xs not within `gap` of a kink.
void expectDerivativeMatches(const std::function<CurveValue(double)>& f, const std::vector<double>& xs,
                             const std::vector<double>& kinks = {}, double gap = 1e-4, double tol = 2e-7) {
  int checked = 0;
  for (double x : xs) {
    bool near_kink = false;
    for (double k : kinks) near_kink = near_kink || std::abs(x - k) < gap;
    if (near_kink) continue;
    const double analytic = f(x).derivative, numeric = centralDifference(f, x);
    EXPECT_NEAR(analytic, numeric, tol * std::max(1.0, std::abs(analytic))) << "at x = " << x;
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

}  // namespace

// ----------------------------------------------------------------------------------------
// De Groote 2016
// ----------------------------------------------------------------------------------------

TEST(HillCurvesDeGroote, ValuesAtKnownPoints) {
  const DeGroote2016Curves c = DeGroote2016Curves::original();
  // f_L(1): bump 1 = 0.814483·exp(−½·0.055033²/0.225688²) = 0.790628, bump 2 =
  // 0.433005·exp(−½·0.283225²/0.170409²) = 0.108815, bump 3 = 0.1 → 0.999433.
  EXPECT_NEAR(deGrooteActiveForceLength(c, 1.0).value, 0.999433461432387, 1e-12);
  EXPECT_NEAR(deGrooteActiveForceLength(c, 1.0).value, 1.0, 6e-4);
  EXPECT_NEAR(deGrooteActiveForceLength(c, 0.5).value, 0.05410239435611827, 1e-12);
  EXPECT_NEAR(deGrooteActiveForceLength(c, 1.5).value, 0.22601773495855676, 1e-12);
  // f_V(0) = d1·asinh(d3) + d4 = −0.318323·(−0.365906) + 0.885644 = 1.002119.
  EXPECT_NEAR(deGrooteForceVelocity(c, 0.0).value, 1.002119219337135, 1e-12);
  EXPECT_NEAR(deGrooteForceVelocity(c, 0.0).value, 1.0, 2.2e-3);
  // f_V(−1) = d1·asinh(−d2 + d3) + d4 = d1·asinh(7.775035) + d4 = 0.010835 ≈ 0.
  EXPECT_NEAR(deGrooteForceVelocity(c, -1.0).value, 0.01083547581045885, 1e-12);
  EXPECT_NEAR(deGrooteForceVelocity(c, -1.0).value, 0.0, 0.011);
  EXPECT_NEAR(deGrooteForceVelocity(c, 1.0).value, 1.789482662814847, 1e-12);
  // f_PE: 0 at l̃ = 1, 1 at l̃ = 1 + e0, (e^{4/3} − 1)/(e^4 − 1) at 1.2, negative below 1.
  EXPECT_NEAR(deGrootePassiveForceLength(c, 1.0).value, 0.0, 1e-15);
  EXPECT_NEAR(deGrootePassiveForceLength(c, 1.6).value, 1.0, 1e-14);
  EXPECT_NEAR(deGrootePassiveForceLength(c, 1.2).value, (std::exp(4.0 / 3.0) - 1.0) / (std::exp(4.0) - 1.0), 1e-15);
  // Zero, not the published exponential's −0.018, below optimal length: fibres cannot push.
  EXPECT_EQ(deGrootePassiveForceLength(c, 0.5).value, 0.0);
  EXPECT_EQ(deGrootePassiveForceLength(c, 0.5).derivative, 0.0);
  EXPECT_EQ(deGrootePassiveForceLength(c, -50.0).value, 0.0);
}

TEST(HillCurvesDeGroote, OpenSimAdjustedConstantsPassThroughTheAnchors) {
  const DeGroote2016Curves c = DeGroote2016Curves::openSimAdjusted();
  EXPECT_NEAR(deGrooteActiveForceLength(c, 1.0).value, 1.0, 1e-12);
  EXPECT_NEAR(deGrooteForceVelocity(c, 0.0).value, 1.0, 1e-12);
  EXPECT_NEAR(deGrooteForceVelocity(c, -1.0).value, 0.0, 1e-12);
  // OpenSim's own test: calcForceVelocityMultiplier(1) ≈ 1.794 (to 1e-3).
  EXPECT_NEAR(deGrooteForceVelocity(c, 1.0).value, 1.794, 1e-3);
}

TEST(HillCurvesDeGroote, DerivativesMatchCentralDifferences) {
  for (const DeGroote2016Curves& c : {DeGroote2016Curves::original(), DeGroote2016Curves::openSimAdjusted()}) {
    expectDerivativeMatches([&](double l) { return deGrooteActiveForceLength(c, l); }, grid(0.3, 2.0, 171));
    expectDerivativeMatches([&](double v) { return deGrooteForceVelocity(c, v); }, grid(-1.5, 1.5, 151));
    expectDerivativeMatches([&](double l) { return deGrootePassiveForceLength(c, l); }, grid(0.2, 2.0, 91), {1.0});
  }
}

TEST(HillCurvesDeGroote, VanishingBumpWidthGivesNoNaN) {
  const DeGroote2016Curves c;
  const double l = -c.active[1][2] / c.active[1][3];  // b32 + b42 l̃ = 0 at l̃ = 0.14947
  EXPECT_NEAR(l, 0.14947, 1e-5);
  for (double x : {l, std::nextafter(l, 0.0), std::nextafter(l, 1.0)}) {
    const CurveValue f = deGrooteActiveForceLength(c, x);
    EXPECT_TRUE(std::isfinite(f.value) && std::isfinite(f.derivative)) << x;
    EXPECT_GE(f.value, 0.0);
  }
}

TEST(HillCurvesDeGroote, ForceVelocityInverseAndMonotonicity) {
  const DeGroote2016Curves c;
  double previous = -1e300;
  for (double v : grid(-1.2, 1.2, 48)) {
    const double f = deGrooteForceVelocity(c, v).value;
    EXPECT_GT(f, previous);
    previous = f;
    EXPECT_NEAR(deGrooteFibreVelocityFromMultiplier(c, f), v, 1e-12);
  }
  // The zero crossing (where muscle_force.hpp starts clamping): ṽ = (sinh(−d4/d1) − d3)/d2.
  const double v0 = deGrooteFibreVelocityFromMultiplier(c, 0.0);
  EXPECT_NEAR(v0, -1.0333031180716123, 1e-10);
  EXPECT_NEAR(deGrooteForceVelocity(c, v0).value, 0.0, 1e-14);
}

// ----------------------------------------------------------------------------------------
// Thelen 2003 (OpenSim 4)
// ----------------------------------------------------------------------------------------

TEST(HillCurvesThelen, DefaultsAreOpenSim4s) {
  const Thelen2003Curves c;
  EXPECT_EQ(c.active_shape, 0.45);
  EXPECT_EQ(c.passive_shape, 5.0);
  EXPECT_EQ(c.passive_strain_at_one, 0.6);
  EXPECT_EQ(c.af, 0.25);
  EXPECT_EQ(c.flen, 1.4);
  EXPECT_EQ(c.fv_linear_extrap_threshold, 0.95);
  EXPECT_EQ(c.fv_activation, 1.0);
  // Derived: c = 2 + 2/Af = 10; F̂* = 0.95·1.4 = 1.33; u* = 0.4·0.33/(10·0.07) = 33/175;
  // s* = 0.4²/(10·0.07²) = 160/49.
  EXPECT_DOUBLE_EQ(c.eccentricShape(), 10.0);
  EXPECT_DOUBLE_EQ(c.extrapolationForce(), 1.33);
  EXPECT_NEAR(c.extrapolationVelocity(), 33.0 / 175.0, 1e-14);
  EXPECT_NEAR(c.extrapolationSlope(), 160.0 / 49.0, 1e-12);
}

TEST(HillCurvesThelen, ValuesAtKnownPoints) {
  const Thelen2003Curves c;
  EXPECT_DOUBLE_EQ(thelenActiveForceLength(c, 1.0).value, 1.0);
  EXPECT_NEAR(thelenActiveForceLength(c, 1.3).value, std::exp(-0.2), 1e-15);  // 0.09/0.45 = 0.2
  EXPECT_NEAR(thelenActiveForceLength(c, 0.7).value, std::exp(-0.2), 1e-15);
  // f_PE(1 + ε0M) = 1; f_PE(1.3) = (e^2.5 − 1)/(e^5 − 1) = 0.0758582; zero at and below 1.
  EXPECT_NEAR(thelenPassiveForceLength(c, 1.6).value, 1.0, 1e-14);
  EXPECT_NEAR(thelenPassiveForceLength(c, 1.3).value, 0.07585818002124355, 1e-14);
  EXPECT_EQ(thelenPassiveForceLength(c, 1.0).value, 0.0);
  EXPECT_EQ(thelenPassiveForceLength(c, 0.6).value, 0.0);
  // f_V at a = 1 (u = ṽ): (1 + u)/(1 − 4u) concentric, (0.4 + 14u)/(0.4 + 10u) eccentric,
  // 1.33 + (u − 33/175)·49/160 beyond u*.
  auto fv = [&](double v) { return thelenForceVelocity(c, v, 1.0).value; };
  EXPECT_DOUBLE_EQ(fv(0.0), 1.0);
  EXPECT_DOUBLE_EQ(fv(-1.0), 0.0);
  EXPECT_DOUBLE_EQ(fv(-2.0), 0.0);
  EXPECT_NEAR(fv(-0.5), 1.0 / 6.0, 1e-15);
  EXPECT_NEAR(fv(-0.2), 4.0 / 9.0, 1e-15);
  EXPECT_NEAR(fv(0.1), 9.0 / 7.0, 1e-15);
  EXPECT_NEAR(fv(0.5), 1.425375, 1e-12);
  EXPECT_NEAR(fv(1.0), 1.5785, 1e-12);
  // Activation dependence: V(0.2) = 0.4, so ṽ = −0.2 is u = −0.5.
  EXPECT_NEAR(thelenForceVelocity(c, -0.2, 0.2).value, 1.0 / 6.0, 1e-15);
}

TEST(HillCurvesThelen, Arm26ConstantsOfTheOpenSimPeerModel) {
  // shared/peers/opensim-arm26/arm26.osim sets Af = 0.3, Flen = 1.8, KshapeActive = 0.5,
  // KshapePassive = 4, FmaxMuscleStrain = 0.6 on all six muscles. Then c = 2 + 2/0.3 = 26/3,
  // d = 0.8, F̂* = 0.95·1.8 = 1.71, u* = 0.8·0.71/((26/3)·0.09) = 0.568/0.78.
  Thelen2003Curves c;
  c.af = 0.3;
  c.flen = 1.8;
  c.active_shape = 0.5;
  c.passive_shape = 4.0;
  EXPECT_NEAR(c.extrapolationVelocity(), 0.568 / 0.78, 1e-14);
  EXPECT_NEAR(thelenActiveForceLength(c, 1.5).value, std::exp(-0.5), 1e-15);
  EXPECT_NEAR(thelenPassiveForceLength(c, 1.3).value, (std::exp(2.0) - 1.0) / (std::exp(4.0) - 1.0), 1e-15);
  EXPECT_NEAR(thelenPassiveForceLength(c, 1.6).value, 1.0, 1e-14);
  EXPECT_NEAR(thelenForceVelocity(c, 0.1, 1.0).value, 2.36 / (0.8 + 26.0 / 30.0), 1e-14);  // = 1.416
  EXPECT_NEAR(thelenForceVelocity(c, -0.5, 1.0).value, 0.5 / (1.0 + 0.5 / 0.3), 1e-15);    // = 0.1875
  for (double f : grid(0.0, 2.5, 100))
    EXPECT_NEAR(thelenForceVelocity(c, thelenFibreVelocityFromMultiplier(c, f, 1.0).value, 1.0).value, f, 1e-12);
}

TEST(HillCurvesThelen, DerivativesMatchCentralDifferencesAwayFromKinks) {
  const Thelen2003Curves c;
  expectDerivativeMatches([&](double l) { return thelenActiveForceLength(c, l); }, grid(0.2, 2.0, 91));
  expectDerivativeMatches([&](double l) { return thelenPassiveForceLength(c, l); }, grid(0.5, 2.0, 76), {1.0});
  for (double a : {1.0, 0.5, 0.05}) {
    const double scale = 0.25 + 0.75 * a;
    // Kinks of f_V at u = −1 and u = 0; C1 (so no gap needed) at u*.
    expectDerivativeMatches([&](double v) { return thelenForceVelocity(c, v, a); },
                            grid(-1.5 * scale, 1.5 * scale, 151), {-scale, 0.0});
    expectDerivativeMatches([&](double f) { return thelenFibreVelocityFromMultiplier(c, f, a); }, grid(-0.5, 2.0, 101),
                            {0.0, 1.0});
  }
}

TEST(HillCurvesThelen, ForceVelocityKinksAndContinuity) {
  const Thelen2003Curves c;
  const double e = 1e-9;
  auto fv = [&](double u) { return thelenForceVelocity(c, u, 1.0); };
  // C0 at u = −1, 0, u*; C1 at u*; slopes 0.2 → 0 at −1 and 5 → 10 at 0.
  for (double u : {-1.0, 0.0, c.extrapolationVelocity()}) EXPECT_NEAR(fv(u - e).value, fv(u + e).value, 1e-7) << u;
  EXPECT_NEAR(fv(c.extrapolationVelocity() - e).derivative, fv(c.extrapolationVelocity() + e).derivative, 1e-6);
  EXPECT_NEAR(fv(-1.0 + e).derivative, 0.2, 1e-7);
  EXPECT_EQ(fv(-1.0 - e).derivative, 0.0);
  EXPECT_NEAR(fv(-e).derivative, 5.0, 1e-6);
  EXPECT_NEAR(fv(+e).derivative, 10.0, 1e-6);
  EXPECT_NEAR(fv(0.0).derivative, 5.0, 1e-12);  // left derivative at the kink
  EXPECT_NEAR(fv(5.0).derivative, 49.0 / 160.0, 1e-12);
}

TEST(HillCurvesThelen, ExplicitInverseRoundTripsWithTheForwardRelation) {
  const Thelen2003Curves c;
  for (double a : {1.0, 0.6, 0.2, 0.01}) {
    // Force → velocity → force over the whole range, extrapolated ends included.
    for (double f : grid(0.0, 2.5, 250)) {
      const double v = thelenFibreVelocityFromMultiplier(c, f, a).value;
      EXPECT_NEAR(thelenForceVelocity(c, v, a).value, f, 1e-12) << "a = " << a << ", f_V = " << f;
    }
    // Velocity → force → velocity where the inverse is one-to-one (u > −1).
    const double scale = 0.25 + 0.75 * a;
    for (double u : grid(-0.999, 3.0, 200)) {
      const double f = thelenForceVelocity(c, u * scale, a).value;
      EXPECT_NEAR(thelenFibreVelocityFromMultiplier(c, f, a).value, u * scale, 1e-12);
    }
    // Derivatives of a function and its inverse multiply to one (away from the kinks).
    for (double u : {-0.7, -0.3, 0.05, 0.15, 0.6, 2.0}) {
      const CurveValue f = thelenForceVelocity(c, u * scale, a);
      EXPECT_NEAR(f.derivative * thelenFibreVelocityFromMultiplier(c, f.value, a).derivative, 1.0, 1e-12);
    }
  }
}

TEST(HillCurvesThelen, ExplicitInverseAgreesWithNewtonOnTheForwardRelation) {
  // OpenSim's calcfvInv solves calcdlceN(F̂) = ṽ by Newton's method from F̂ = 1. Do the same
  // here (to 1e-14 instead of OpenSim's 1e-6) and compare with the closed form.
  const Thelen2003Curves c;
  for (double v : grid(-0.95, 1.5, 49)) {
    double f = 1.0;
    for (int it = 0; it < 100; ++it) {
      const CurveValue g = thelenFibreVelocityFromMultiplier(c, f, 1.0);
      if (std::abs(g.value - v) < 1e-14) break;
      f -= (g.value - v) / g.derivative;
    }
    EXPECT_NEAR(thelenForceVelocity(c, v, 1.0).value, f, 1e-12) << "v = " << v;
  }
}

// ----------------------------------------------------------------------------------------
// Family selection
// ----------------------------------------------------------------------------------------

TEST(HillCurvesFamily, DispatchAndNames) {
  const MuscleCurves d;  // default
  EXPECT_EQ(d.family(), CurveFamily::kDeGroote2016);
  ASSERT_NE(d.deGroote(), nullptr);
  EXPECT_EQ(d.thelen(), nullptr);
  EXPECT_EQ(d.activeForceLength(1.1).value, deGrooteActiveForceLength(DeGroote2016Curves{}, 1.1).value);
  EXPECT_EQ(d.forceVelocity(-0.3).value, deGrooteForceVelocity(DeGroote2016Curves{}, -0.3).value);
  EXPECT_EQ(d.passiveForceLength(1.3).value, deGrootePassiveForceLength(DeGroote2016Curves{}, 1.3).value);

  Thelen2003Curves tc;
  tc.fv_activation = 0.5;
  const MuscleCurves t = MuscleCurves::thelen2003(tc);
  EXPECT_EQ(t.family(), CurveFamily::kThelen2003);
  ASSERT_NE(t.thelen(), nullptr);
  EXPECT_EQ(t.forceVelocity(-0.3).value, thelenForceVelocity(tc, -0.3, 0.5).value);
  EXPECT_EQ(t.passiveForceLength(1.3).value, thelenPassiveForceLength(tc, 1.3).value);

  for (CurveFamily f : {CurveFamily::kDeGroote2016, CurveFamily::kThelen2003})
    EXPECT_EQ(curveFamilyFromName(curveFamilyName(f)), f);
  EXPECT_FALSE(curveFamilyFromName("millard2012").has_value());
}
