// Quintic Bézier corners and curves (muscles/quintic_bezier.hpp): control points of a corner
// worked out by hand, the curve's value at u = ½ from the Bernstein weights (1, 5, 10, 10, 5,
// 1)/32, end slopes and zero end curvature, the x → u inversion, dy/dx and d²y/dx² against
// central differences, C² joins and the straight extensions, and refused corners.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "muscles/quintic_bezier.hpp"

using namespace girdle;

namespace {

// (0, 0) with slope 0 to (2, 2) with slope 2: the tangent lines y = 0 and y = 2 + 2 (x − 2)
// meet at C = (1, 0).
QuinticBezierSegment simpleCorner(double c) { return quinticBezierCorner(0.0, 0.0, 0.0, 2.0, 2.0, 2.0, c); }

}  // namespace

TEST(QuinticBezier, CornerControlPointsByHand) {
  const QuinticBezierSegment s = simpleCorner(0.5);
  // P1 = P2 = E0 + ½ (C − E0) = (0.5, 0); P3 = P4 = E1 + ½ (C − E1) = (1.5, 1).
  const double x[6] = {0.0, 0.5, 0.5, 1.5, 1.5, 2.0}, y[6] = {0.0, 0.0, 0.0, 1.0, 1.0, 2.0};
  for (int i = 0; i < 6; ++i) {
    EXPECT_DOUBLE_EQ(s.x[i], x[i]) << i;
    EXPECT_DOUBLE_EQ(s.y[i], y[i]) << i;
  }
  // u = ½: x = (0 + 5·0.5 + 10·0.5 + 10·1.5 + 5·1.5 + 2)/32 = 1, y = (10 + 5 + 2)/32 = 17/32.
  const BezierPoint mid = evaluateBezier(s, 0.5);
  EXPECT_DOUBLE_EQ(mid.x, 1.0);
  EXPECT_DOUBLE_EQ(mid.y, 17.0 / 32.0);
  const QuinticBezierCurve curve(&s, 1, 0.0, 2.0);
  EXPECT_NEAR(curve.evaluate(1.0).value, 17.0 / 32.0, 1e-15);
}

TEST(QuinticBezier, EndSlopesAndZeroEndCurvature) {
  for (double c : {0.1, 0.5, 0.9, 1.0}) {
    const QuinticBezierSegment s = quinticBezierCorner(0.3, 0.2, 0.4, 1.7, 1.1, 3.0, c);
    const QuinticBezierCurve curve(&s, 1, 0.4, 3.0);
    // The slopes from the control points themselves, not from the extension slopes given.
    EXPECT_NEAR(evaluateBezier(s, 0.0).dy / evaluateBezier(s, 0.0).dx, 0.4, 1e-13) << c;
    EXPECT_NEAR(evaluateBezier(s, 1.0).dy / evaluateBezier(s, 1.0).dx, 3.0, 1e-13) << c;
    EXPECT_NEAR(curve.evaluate(0.3).value, 0.2, 1e-15);
    EXPECT_NEAR(curve.evaluate(1.7).value, 1.1, 1e-15);
    EXPECT_NEAR(curve.evaluate(0.3).derivative, 0.4, 1e-13) << c;
    EXPECT_NEAR(curve.evaluate(1.7).derivative, 3.0, 1e-13) << c;
    // P2 − 2P1 + P0 is parallel to the end tangent, so d²y/dx² vanishes at both ends.
    EXPECT_NEAR(curve.secondDerivative(0.3), 0.0, 1e-10) << c;
    EXPECT_NEAR(curve.secondDerivative(1.7), 0.0, 1e-10) << c;
  }
}

TEST(QuinticBezier, InversionRecoversX) {
  const QuinticBezierSegment s = quinticBezierCorner(-1.0, 0.0, 0.0, 0.0, 1.0, 5.0, 0.58);
  const QuinticBezierCurve curve(&s, 1, 0.0, 5.0);
  for (int k = 0; k <= 1000; ++k) {
    const double x = -1.0 + k / 1000.0;
    const double u = curve.parameterOf(0, x);
    EXPECT_GE(u, 0.0);
    EXPECT_LE(u, 1.0);
    EXPECT_NEAR(evaluateBezier(s, u).x, x, 1e-14) << x;
  }
  // u increases with x (x(u) strictly increasing).
  double previous = -1.0;
  for (int k = 0; k <= 100; ++k) {
    const double u = curve.parameterOf(0, -1.0 + k / 100.0);
    EXPECT_GT(u, previous);
    previous = u;
  }
}

TEST(QuinticBezier, DerivativesMatchCentralDifferences) {
  const QuinticBezierSegment segments[] = {quinticBezierCorner(0.0, 0.0, 0.0, 1.0, 0.4, 1.2, 0.7),
                                           quinticBezierCorner(1.0, 0.4, 1.2, 2.0, 2.0, 2.5, 0.7)};
  const QuinticBezierCurve curve(segments, 2, 0.0, 2.5);
  const double h = 1e-6;
  for (int k = 0; k <= 300; ++k) {
    const double x = -0.5 + 3.0 * k / 300.0;
    if (std::abs(x) < 2 * h || std::abs(x - 1.0) < 2 * h || std::abs(x - 2.0) < 2 * h) continue;
    const double fd1 = (curve.evaluate(x + h).value - curve.evaluate(x - h).value) / (2 * h);
    const double fd2 = (curve.evaluate(x + h).derivative - curve.evaluate(x - h).derivative) / (2 * h);
    EXPECT_NEAR(curve.evaluate(x).derivative, fd1, 1e-8) << x;
    EXPECT_NEAR(curve.secondDerivative(x), fd2, 1e-6 * std::max(1.0, std::abs(fd2))) << x;
  }
}

TEST(QuinticBezier, JoinsAreC2AndExtensionsStraight) {
  const QuinticBezierSegment segments[] = {quinticBezierCorner(0.0, 0.0, 0.0, 1.0, 0.4, 1.2, 0.7),
                                           quinticBezierCorner(1.0, 0.4, 1.2, 2.0, 2.0, 2.5, 0.3)};
  const QuinticBezierCurve curve(segments, 2, 0.0, 2.5);
  const double e = 1e-9;
  for (double join : {0.0, 1.0, 2.0}) {
    EXPECT_NEAR(curve.evaluate(join - e).value, curve.evaluate(join + e).value, 1e-8) << join;
    EXPECT_NEAR(curve.evaluate(join - e).derivative, curve.evaluate(join + e).derivative, 1e-7) << join;
    EXPECT_NEAR(curve.secondDerivative(join - e), curve.secondDerivative(join + e), 1e-5) << join;
  }
  // Beyond the ends: the end value plus the end slope times the distance.
  EXPECT_NEAR(curve.evaluate(-3.0).value, 0.0, 1e-15);
  EXPECT_NEAR(curve.evaluate(-3.0).derivative, 0.0, 1e-15);
  EXPECT_NEAR(curve.evaluate(3.0).value, 2.0 + 2.5, 1e-12);
  EXPECT_NEAR(curve.evaluate(3.0).derivative, 2.5, 1e-12);
  EXPECT_EQ(curve.segmentOf(0.5), 0u);
  EXPECT_EQ(curve.segmentOf(1.5), 1u);
}

TEST(QuinticBezier, RefusesCornersThatAreNotCShaped) {
  // Both slopes steeper than the chord's: the tangent lines meet beyond E1 in x (an S).
  EXPECT_THROW(quinticBezierCorner(0.0, 0.0, 3.0, 1.0, 1.0, 3.5, 0.5), std::invalid_argument);
  // C = (−0.1, 5) left of E0 though the triangle is C-shaped: x(u) would not be monotone.
  EXPECT_THROW(quinticBezierCorner(0.0, 0.0, -50.0, 1.0, 10.0, 5.0 / 1.1, 0.5), std::invalid_argument);
  EXPECT_THROW(quinticBezierCorner(1.0, 0.0, 0.0, 1.0, 1.0, 1.0, 0.5), std::invalid_argument);  // no extent
  EXPECT_THROW(quinticBezierCorner(0.0, 0.0, 0.0, 1.0, 1.0, 2.0, 0.0), std::invalid_argument);  // c = 0
  EXPECT_THROW(quinticBezierCorner(0.0, 0.0, 0.0, 1.0, 1.0, 2.0, 1.5), std::invalid_argument);
  const QuinticBezierSegment a = simpleCorner(0.5), b = quinticBezierCorner(2.5, 2.0, 2.0, 3.0, 3.5, 4.0, 0.5);
  const QuinticBezierSegment gap[] = {a, b};
  EXPECT_THROW(QuinticBezierCurve(gap, 2, 0.0, 4.0), std::invalid_argument);  // b does not start where a ends
}
