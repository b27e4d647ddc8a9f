// Muscle power and work: sign convention, analytic work of a sinusoidal length change at a
// constant force, positive + negative = net, zero-crossing splitting, input errors.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "muscles/muscle_work.hpp"

using namespace girdle;

namespace {

struct Series {
  std::vector<double> t, force, velocity;
};

// l_MT(t) = l̄ + A sin(ωt) at constant tension F over [0, T], n intervals.
Series sinusoid(double F, double A, double omega, double T, int n) {
  Series s;
  for (int k = 0; k <= n; ++k) {
    const double t = T * k / n;
    s.t.push_back(t);
    s.force.push_back(F);
    s.velocity.push_back(A * omega * std::cos(omega * t));
  }
  return s;
}

}  // namespace

TEST(MuscleWork, PowerIsPositiveWhenShortening) {
  EXPECT_EQ(musclePower(100.0, -0.2), 20.0);  // concentric
  EXPECT_EQ(musclePower(100.0, 0.2), -20.0);  // eccentric
  EXPECT_EQ(musclePower(100.0, 0.0), 0.0);
}

TEST(MuscleWork, SinusoidAtConstantForceMatchesAnalyticWork) {
  // W_net = −F (l(T) − l(0)) = −F A sin(ωT). Over one period: W_pos = 2 A F (the muscle
  // shortens by 2A while t ∈ (π/2ω, 3π/2ω)), W_neg = −2 A F, W_net = 0.
  const double F = 250.0, A = 0.015, omega = 2.0 * std::numbers::pi / 1.6, period = 1.6;
  const Series one = sinusoid(F, A, omega, period, 4000);
  const WorkSummary w = muscleWork(one.t, one.force, one.velocity, "DELTm");
  EXPECT_NEAR(w.positive, 2.0 * A * F, 1e-6 * 2.0 * A * F);
  EXPECT_NEAR(w.negative, -2.0 * A * F, 1e-6 * 2.0 * A * F);
  EXPECT_NEAR(w.net, 0.0, 1e-9);
  // A quarter and a bit: T = 0.55 period. Lengthening for t < period/4, then shortening.
  const double T = 0.55 * period;
  const Series part = sinusoid(F, A, omega, T, 5000);
  const WorkSummary wp = muscleWork(part.t, part.force, part.velocity);
  EXPECT_NEAR(wp.net, -F * A * std::sin(omega * T), 1e-6 * A * F);
  EXPECT_NEAR(wp.negative, -F * A, 1e-6 * A * F);                             // l̄ → l̄ + A
  EXPECT_NEAR(wp.positive, F * (A - A * std::sin(omega * T)), 1e-6 * A * F);  // l̄ + A → l(T)
  // Trapezoidal error is O(h²): halving the step divides it by about four.
  auto netError = [&](int n) {
    const Series s = sinusoid(F, A, omega, T, n);
    return std::abs(muscleWork(s.t, s.force, s.velocity).net + F * A * std::sin(omega * T));
  };
  const double e1 = netError(100), e2 = netError(200);
  EXPECT_NEAR(e1 / e2, 4.0, 0.2);
}

TEST(MuscleWork, PositivePlusNegativeIsNetForArbitrarySeries) {
  // Uneven steps, power changing sign within intervals.
  std::vector<double> t{0.0, 0.1, 0.15, 0.4, 0.41, 0.7, 1.0, 1.3};
  std::vector<double> p{3.0, -2.0, -1.0, 4.0, 0.0, -5.0, 2.0, 2.0};
  const WorkSummary w = integrateWork(t, p);
  double trapezoid = 0.0;
  for (std::size_t k = 0; k + 1 < t.size(); ++k) trapezoid += 0.5 * (t[k + 1] - t[k]) * (p[k] + p[k + 1]);
  EXPECT_NEAR(w.net, trapezoid, 1e-15);
  EXPECT_NEAR(w.positive + w.negative, w.net, 1e-15);
  EXPECT_GE(w.positive, 0.0);
  EXPECT_LE(w.negative, 0.0);
  // First interval by hand: P goes 3 → −2 over 0.1 s, zero at 0.06 s:
  // positive ½·0.06·3 = 0.09, negative ½·0.04·(−2) = −0.04.
  const WorkSummary first = integrateWork(std::vector<double>{0.0, 0.1}, std::vector<double>{3.0, -2.0});
  EXPECT_NEAR(first.positive, 0.09, 1e-15);
  EXPECT_NEAR(first.negative, -0.04, 1e-15);
}

TEST(MuscleWork, DegenerateAndInvalidInputs) {
  EXPECT_EQ(integrateWork(std::vector<double>{}, std::vector<double>{}).net, 0.0);
  EXPECT_EQ(integrateWork(std::vector<double>{0.5}, std::vector<double>{7.0}).net, 0.0);
  EXPECT_THROW(integrateWork(std::vector<double>{0.0, 1.0}, std::vector<double>{1.0}), std::invalid_argument);
  EXPECT_THROW(integrateWork(std::vector<double>{0.0, 0.0}, std::vector<double>{1.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(integrateWork(std::vector<double>{0.0, 1.0}, std::vector<double>{1.0, NAN}), std::invalid_argument);
  try {
    muscleWork(std::vector<double>{1.0, 0.5}, std::vector<double>{1.0, 1.0}, std::vector<double>{0.0, 0.0}, "TRIlong");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("TRIlong"), std::string::npos) << e.what();
  }
}
