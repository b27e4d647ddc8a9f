// Fibre state from the path: constant-thickness pennation geometry, fibre velocity through the
// pennation, normalisation, slack and invalid inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "muscles/muscle_force.hpp"
#include "muscles/muscle_state.hpp"

using namespace girdle;

namespace {

MuscleParameters pennated(double alpha0_deg = 20.0) {
  MuscleParameters p;
  p.name = "INFSP";
  p.max_isometric_force = 1075.8;
  p.optimal_fibre_length = 0.0755;
  p.tendon_slack_length = 0.0308;
  p.pennation_at_optimal = alpha0_deg * std::numbers::pi / 180.0;
  p.pcsa = 1075.8 / 0.33e6;
  p.volume = p.pcsa * p.optimal_fibre_length;
  return p;
}

}  // namespace

TEST(MuscleState, PennationIsAlpha0AtOptimalFibreLength) {
  const MuscleParameters p = pennated();
  const double a0 = p.pennation_at_optimal;
  const MuscleState s = muscleState(p, p.tendon_slack_length + p.optimal_fibre_length * std::cos(a0), 0.0);
  ASSERT_EQ(s.status, MuscleStatus::kOk);
  EXPECT_NEAR(s.fibre_length, p.optimal_fibre_length, 1e-15);
  EXPECT_NEAR(s.norm_fibre_length, 1.0, 1e-14);
  EXPECT_NEAR(s.pennation, a0, 1e-14);
  EXPECT_NEAR(s.cos_pennation, std::cos(a0), 1e-15);
  EXPECT_NEAR(s.sin_pennation, std::sin(a0), 1e-15);
  EXPECT_TRUE(s.isInWorkingRange());
}

TEST(MuscleState, ConstantThicknessGeometry) {
  const MuscleParameters p = pennated(25.0);
  const double w = p.fibreWidth();
  for (double x : {0.01, 0.05, 0.0755, 0.12}) {
    const MuscleState s = muscleState(p, p.tendon_slack_length + x, 0.0);
    ASSERT_TRUE(s.ok());
    EXPECT_NEAR(s.fibre_length, std::sqrt(x * x + w * w), 1e-15);
    EXPECT_NEAR(s.fibre_length * s.sin_pennation, w, 1e-15);  // constant width
    EXPECT_NEAR(s.fibre_length * s.cos_pennation, x, 1e-15);  // rigid tendon
    EXPECT_NEAR(s.fibre_length_along_tendon, x, 1e-15);
    EXPECT_NEAR(s.cos_pennation * s.cos_pennation + s.sin_pennation * s.sin_pennation, 1.0, 1e-15);
  }
  // Longer fibre → smaller pennation.
  EXPECT_LT(muscleState(p, 0.15, 0.0).pennation, muscleState(p, 0.08, 0.0).pennation);
}

TEST(MuscleState, ParallelFibreTakesThePathMinusTheTendon) {
  const MuscleParameters p = pennated(0.0);
  const MuscleState s = muscleState(p, 0.1, -0.2);
  ASSERT_TRUE(s.ok());
  EXPECT_NEAR(s.fibre_length, 0.1 - 0.0308, 1e-16);
  EXPECT_EQ(s.cos_pennation, 1.0);
  EXPECT_EQ(s.pennation, 0.0);
  EXPECT_EQ(s.fibre_velocity, -0.2);
  // ṽ = v_M/(10 L0/s · L0) = −0.2/0.755.
  EXPECT_NEAR(s.norm_fibre_velocity, -0.2 / 0.755, 1e-15);
}

TEST(MuscleState, FibreVelocityAndPennationRateMatchTimeDerivatives) {
  // l_MT(t) = l̄ + A sin(ωt): compare v_M and α̇ with central differences of l_M(t), α(t).
  const MuscleParameters p = pennated(30.0);
  const double lbar = 0.1, A = 0.02, omega = 3.0, h = 1e-6;
  auto lmt = [&](double t) { return lbar + A * std::sin(omega * t); };
  auto vmt = [&](double t) { return A * omega * std::cos(omega * t); };
  for (double t : {0.0, 0.3, 0.9, 1.4, 2.2}) {
    const MuscleState s = muscleState(p, lmt(t), vmt(t));
    const MuscleState sp = muscleState(p, lmt(t + h), vmt(t + h)), sm = muscleState(p, lmt(t - h), vmt(t - h));
    ASSERT_TRUE(s.ok() && sp.ok() && sm.ok());
    EXPECT_NEAR(s.fibre_velocity, (sp.fibre_length - sm.fibre_length) / (2 * h), 1e-9);
    EXPECT_NEAR(s.pennation_rate, (sp.pennation - sm.pennation) / (2 * h), 1e-8);
    EXPECT_NEAR(s.fibre_velocity, s.cos_pennation * s.musculotendon_velocity, 1e-16);
    EXPECT_NEAR(s.norm_fibre_velocity, s.fibre_velocity / (10.0 * p.optimal_fibre_length), 1e-15);
    EXPECT_NEAR(s.norm_fibre_length, s.fibre_length / p.optimal_fibre_length, 1e-15);
  }
}

TEST(MuscleState, SlackPathGivesStatusAndZeroForceWithoutNaN) {
  for (double alpha0_deg : {0.0, 20.0}) {
    const MuscleParameters p = pennated(alpha0_deg);
    for (double lmt : {p.tendon_slack_length, p.tendon_slack_length - 0.01, 0.0, -1.0}) {
      const MuscleState s = muscleState(p, lmt, -0.5);
      EXPECT_EQ(s.status, MuscleStatus::kSlack) << lmt;
      EXPECT_FALSE(s.ok());
      EXPECT_FALSE(s.isInWorkingRange());
      for (double m : {s.fibre_length, s.fibre_velocity, s.norm_fibre_length, s.norm_fibre_velocity, s.cos_pennation,
                       s.sin_pennation, s.pennation, s.pennation_rate})
        EXPECT_TRUE(std::isfinite(m));
      EXPECT_NEAR(s.fibre_length_along_tendon, lmt - p.tendon_slack_length, 1e-16);
      EXPECT_EQ(s.fibre_velocity, 0.0);
      const MuscleForce f = muscleForce(p, s);
      EXPECT_EQ(f.status, MuscleStatus::kSlack);
      EXPECT_EQ(f.tendonForce(1.0), 0.0);
      EXPECT_EQ(f.fibreForce(1.0), 0.0);
      EXPECT_EQ(f.active_tendon_coefficient, 0.0);
      EXPECT_EQ(f.passive_tendon_force, 0.0);
    }
  }
  // Just taut: Ok, and for a pennated muscle the force vanishes continuously (cos α → 0).
  const MuscleParameters p = pennated(20.0);
  const MuscleState taut = muscleState(p, p.tendon_slack_length + 1e-9, 0.0);
  ASSERT_TRUE(taut.ok());
  EXPECT_LT(taut.cos_pennation, 1e-6);
  EXPECT_LT(std::abs(muscleForce(p, taut).tendonForce(1.0)), 1e-3);
}

TEST(MuscleState, NonFiniteInputsAreReported) {
  const MuscleParameters p = pennated();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (auto [l, v] :
       {std::pair{nan, 0.0}, std::pair{0.1, nan}, std::pair{std::numeric_limits<double>::infinity(), 0.0}}) {
    const MuscleState s = muscleState(p, l, v);
    EXPECT_EQ(s.status, MuscleStatus::kNonFinite);
    EXPECT_EQ(s.fibre_length, 0.0);
    EXPECT_EQ(muscleForce(p, s).tendonForce(1.0), 0.0);
  }
  EXPECT_EQ(muscleStatusName(MuscleStatus::kSlack), "slack");
}
