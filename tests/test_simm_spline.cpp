// OpenSim's SimmSpline (multibody/simm_spline.hpp) on cases computed by hand: the line through
// two points, the parabola through three, the cubic through four (FMM's end conditions make
// the spline that cubic), a cubic polynomial reproduced from six uneven knots, OpenSim's linear
// extrapolation with the end slopes; derivatives against central differences and C²
// continuity at the knots; OpenSim's function wrappers (coordinate_function.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "multibody/coordinate_function.hpp"
#include "multibody/simm_spline.hpp"

using namespace girdle;

namespace {

double central(const SimmSpline& s, double x, double h = 1e-6) { return (s.value(x + h) - s.value(x - h)) / (2.0 * h); }
double centralSecond(const SimmSpline& s, double x, double h = 1e-6) {
  return (s.derivative(x + h) - s.derivative(x - h)) / (2.0 * h);
}

}  // namespace

// Two points: the straight line, extrapolated with the same slope on both sides (the
// LatissimusDorsi points of the thoracoscapular model are all of this kind).
TEST(SimmSpline, TwoPointsAreALine) {
  const SimmSpline s({0.0, 3.14159}, {-0.098615, -0.106769});
  const double slope = (-0.106769 + 0.098615) / 3.14159;
  for (const double x : {-1.0, 0.0, 0.7, 2.0, 3.14159, 4.0}) {
    EXPECT_NEAR(s.value(x), -0.098615 + slope * x, 1e-15) << x;
    EXPECT_NEAR(s.derivative(x), slope, 1e-15) << x;
    EXPECT_EQ(s.secondDerivative(x), 0.0) << x;
  }
}

// Three points: the end rows ask for equal curvature over each end interval, so the spline is
// the parabola through them: y = 1 + 2x − 3x² through x = 0, 0.5, 2.
TEST(SimmSpline, ThreePointsAreTheParabola) {
  auto p = [](double x) { return 1.0 + 2.0 * x - 3.0 * x * x; };
  const SimmSpline s({0.0, 0.5, 2.0}, {p(0.0), p(0.5), p(2.0)});
  for (const double x : {0.0, 0.1, 0.5, 1.3, 2.0}) {
    EXPECT_NEAR(s.value(x), p(x), 1e-13) << x;
    EXPECT_NEAR(s.derivative(x), 2.0 - 6.0 * x, 1e-12) << x;
    EXPECT_NEAR(s.secondDerivative(x), -6.0, 1e-12) << x;
  }
}

// Four points (0,0), (1,1), (2,0), (3,1): the third derivatives at the ends are those of the
// cubic through all four, p(x) = (2/3) x³ − 3 x² + (10/3) x (solved by hand), so the spline is
// p: p(0.5) = 1, p'(0) = 10/3, p'(3) = 18 − 18 + 10/3 = 10/3, p''(x) = 4x − 6.
TEST(SimmSpline, FourPointsAreTheirCubic) {
  const SimmSpline s({0.0, 1.0, 2.0, 3.0}, {0.0, 1.0, 0.0, 1.0});
  auto p = [](double x) { return 2.0 / 3.0 * x * x * x - 3.0 * x * x + 10.0 / 3.0 * x; };
  EXPECT_NEAR(s.value(0.5), 1.0, 1e-14);
  for (const double x : {0.0, 0.25, 1.0, 1.5, 2.2, 3.0}) {
    EXPECT_NEAR(s.value(x), p(x), 1e-13) << x;
    EXPECT_NEAR(s.derivative(x), 2.0 * x * x - 6.0 * x + 10.0 / 3.0, 1e-12) << x;
    EXPECT_NEAR(s.secondDerivative(x), 4.0 * x - 6.0, 1e-12) << x;
  }
  // Outside: OpenSim's linear extrapolation with the end slopes, second derivative 0.
  EXPECT_NEAR(s.value(-0.5), -0.5 * 10.0 / 3.0, 1e-13);
  EXPECT_NEAR(s.value(4.0), 1.0 + 10.0 / 3.0, 1e-13);
  EXPECT_NEAR(s.derivative(-2.0), 10.0 / 3.0, 1e-13);
  EXPECT_NEAR(s.derivative(5.0), 10.0 / 3.0, 1e-13);
  EXPECT_EQ(s.secondDerivative(-0.5), 0.0);
  EXPECT_EQ(s.secondDerivative(3.5), 0.0);
}

// A cubic polynomial sampled at six uneven knots is reproduced exactly (FMM's property), and
// continued outside the knots by its end tangents.
TEST(SimmSpline, ReproducesACubicFromUnevenKnots) {
  auto p = [](double x) { return 0.5 - x + 2.0 * x * x - 0.7 * x * x * x; };
  auto dp = [](double x) { return -1.0 + 4.0 * x - 2.1 * x * x; };
  const std::vector<double> x = {-1.0, -0.3, 0.4, 1.1, 2.0, 2.2};
  std::vector<double> y;
  for (const double v : x) y.push_back(p(v));
  const SimmSpline s(x, y);
  for (double v = -1.0; v <= 2.2; v += 0.05) {
    EXPECT_NEAR(s.value(v), p(v), 1e-12) << v;
    EXPECT_NEAR(s.derivative(v), dp(v), 1e-11) << v;
    EXPECT_NEAR(s.secondDerivative(v), 4.0 - 4.2 * v, 1e-10) << v;
  }
  EXPECT_NEAR(s.value(-1.5), p(-1.0) - 0.5 * dp(-1.0), 1e-12);
  EXPECT_NEAR(s.value(3.0), p(2.2) + 0.8 * dp(2.2), 1e-12);
}

// General data (not a polynomial): interpolation, derivatives against central differences,
// value, slope and curvature continuous across every interior knot.
TEST(SimmSpline, DerivativesAgreeWithFiniteDifferencesAndAreContinuous) {
  std::vector<double> x, y;
  for (int i = 0; i < 7; ++i) {
    x.push_back(0.3 * i + 0.05 * i * i);
    y.push_back(std::sin(2.0 * x.back()) + 0.2 * x.back());
  }
  const SimmSpline s(x, y);
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(s.value(x[i]), y[i], 1e-14) << i;
  for (double v = 0.01; v < x.back(); v += 0.037) {
    EXPECT_NEAR(s.derivative(v), central(s, v), 1e-8) << v;
    EXPECT_NEAR(s.secondDerivative(v), centralSecond(s, v), 1e-7) << v;
  }
  const double e = 1e-9;
  for (std::size_t i = 1; i + 1 < x.size(); ++i) {
    EXPECT_NEAR(s.value(x[i] - e), s.value(x[i] + e), 1e-8) << i;
    EXPECT_NEAR(s.derivative(x[i] - e), s.derivative(x[i] + e), 1e-7) << i;
    EXPECT_NEAR(s.secondDerivative(x[i] - e), s.secondDerivative(x[i] + e), 1e-6) << i;
  }
}

TEST(SimmSpline, RefusesBadKnots) {
  EXPECT_THROW(SimmSpline({0.0}, {1.0}), std::invalid_argument);
  EXPECT_THROW(SimmSpline({0.0, 1.0}, {1.0}), std::invalid_argument);
  EXPECT_THROW(SimmSpline({0.0, 1.0, 1.0}, {1.0, 2.0, 3.0}), std::invalid_argument);
  EXPECT_THROW(SimmSpline({0.0, 2.0, 1.0}, {1.0, 2.0, 3.0}), std::invalid_argument);
  EXPECT_THROW(SimmSpline({0.0, NAN}, {1.0, 2.0}), std::invalid_argument);
}

// MultiplierFunction(SimmSpline), nested scales, LinearFunction and Constant.
TEST(CoordinateFunction, OpenSimFunctions) {
  const CoordinateFunction f =
      CoordinateFunction::spline(SimmSpline({0.0, 3.14159}, {0.101016, 0.114972})).scaled(1.0652527801472091);
  const double slope = (0.114972 - 0.101016) / 3.14159 * 1.0652527801472091;
  EXPECT_NEAR(f.value(1.0), 1.0652527801472091 * 0.101016 + slope, 1e-15);
  EXPECT_NEAR(f.derivative(2.0), slope, 1e-15);
  EXPECT_NEAR(f.scaled(2.0).value(0.0), 2.0 * 1.0652527801472091 * 0.101016, 1e-15);
  const CoordinateFunction g = CoordinateFunction::linear(2.0, -1.0).scaled(0.5);
  EXPECT_DOUBLE_EQ(g.value(3.0), 2.5);
  EXPECT_DOUBLE_EQ(g.derivative(3.0), 1.0);
  const CoordinateFunction c = CoordinateFunction::constant(0.25);
  EXPECT_DOUBLE_EQ(c.value(9.0), 0.25);
  EXPECT_EQ(c.derivative(9.0), 0.0);
  EXPECT_TRUE(c.isConstant());
}
