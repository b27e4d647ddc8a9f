// Muscle force: linear in activation with a known passive part; tendon force = fibre force·cos α;
// values at the optimum for both curve families; the f_V clamp.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "muscles/muscle_force.hpp"

using namespace girdle;

namespace {

MuscleParameters muscle(const MuscleCurves& curves, double alpha0_deg) {
  MuscleParameters p;
  p.name = "TEST";
  p.max_isometric_force = 1000.0;
  p.optimal_fibre_length = 0.1;
  p.tendon_slack_length = 0.2;
  p.pennation_at_optimal = alpha0_deg * std::numbers::pi / 180.0;
  p.pcsa = 1000.0 / 0.33e6;
  p.volume = p.pcsa * 0.1;
  p.curves = curves;
  return p;
}

// Path length at which the fibre has normalised length lt.
double pathLengthFor(const MuscleParameters& p, double lt) {
  const double lm = lt * p.optimal_fibre_length, w = p.fibreWidth();
  return p.tendon_slack_length + std::sqrt(lm * lm - w * w);
}

}  // namespace

TEST(MuscleForce, ThelenAtOptimumGivesF0) {
  const MuscleParameters p = muscle(MuscleCurves::thelen2003(), 0.0);
  const MuscleForce f = muscleForce(p, muscleState(p, 0.3, 0.0));  // l̃ = 1, ṽ = 0
  ASSERT_EQ(f.status, MuscleStatus::kOk);
  EXPECT_DOUBLE_EQ(f.active_force_length, 1.0);
  EXPECT_DOUBLE_EQ(f.force_velocity, 1.0);
  EXPECT_EQ(f.passive_force_length, 0.0);
  EXPECT_NEAR(f.tendonForce(1.0), 1000.0, 1e-9);
  EXPECT_NEAR(f.tendonForce(0.25), 250.0, 1e-9);
  // Passive at l̃ = 1 + ε0M is exactly F0.
  const MuscleForce stretched = muscleForce(p, muscleState(p, pathLengthFor(p, 1.6), 0.0));
  EXPECT_NEAR(stretched.passive_fibre_force, 1000.0, 1e-9);
  EXPECT_NEAR(stretched.tendonForce(0.0), 1000.0, 1e-9);
}

TEST(MuscleForce, DeGrooteAtOptimumGivesItsCurveValues) {
  const MuscleParameters p = muscle(MuscleCurves{}, 0.0);
  const MuscleForce f = muscleForce(p, muscleState(p, 0.3, 0.0));
  // F0·f_L(1)·f_V(0) = 1000·0.999433461·1.002119219 (hand values of test_hill_curves.cpp).
  EXPECT_NEAR(f.active_fibre_coefficient, 1000.0 * 0.999433461432387 * 1.002119219337135, 1e-9);
  EXPECT_NEAR(f.passive_fibre_force, 0.0, 1e-12);
}

TEST(MuscleForce, LinearInActivationAndTendonForceIsFibreForceTimesCosAlpha) {
  for (const MuscleCurves& curves : {MuscleCurves{}, MuscleCurves::thelen2003()}) {
    const MuscleParameters p = muscle(curves, 25.0);
    for (double lt : {0.7, 1.0, 1.25, 1.5}) {
      for (double v : {-0.4, 0.0, 0.3}) {  // m/s of the path
        const MuscleState s = muscleState(p, pathLengthFor(p, lt), v);
        ASSERT_TRUE(s.ok());
        EXPECT_NEAR(s.norm_fibre_length, lt, 1e-12);
        const MuscleForce f = muscleForce(p, s);
        const double F0 = p.max_isometric_force;
        const double fl = curves.activeForceLength(lt).value, fv = curves.forceVelocity(s.norm_fibre_velocity).value,
                     fpe = curves.passiveForceLength(lt).value;
        for (double a : {0.0, 0.3, 1.0}) {
          // The DESIGN §2.3 formula, term by term.
          const double expected = a * F0 * fl * fv * s.cos_pennation + F0 * fpe * s.cos_pennation;
          EXPECT_NEAR(f.tendonForce(a), expected, 1e-9 * F0);
          EXPECT_NEAR(f.tendonForce(a), f.fibreForce(a) * s.cos_pennation, 1e-12 * F0);
          EXPECT_NEAR(f.contractileForce(a), a * F0 * fl * fv, 1e-9 * F0);
        }
        // Active part linear with the stated coefficient, passive part known.
        EXPECT_NEAR(f.tendonForce(0.7) - f.tendonForce(0.2), 0.5 * f.active_tendon_coefficient, 1e-9 * F0);
        EXPECT_NEAR(f.tendonForce(0.0), f.passive_tendon_force, 1e-12);
        EXPECT_NEAR(f.active_tendon_coefficient, f.active_fibre_coefficient * s.cos_pennation, 1e-12);
        EXPECT_NEAR(f.passive_tendon_force, f.passive_fibre_force * s.cos_pennation, 1e-12);
        EXPECT_FALSE(f.velocity_beyond_vmax);
      }
    }
  }
}

TEST(MuscleForce, ShorteningFasterThanTheCurveAllowsGivesNoActiveForce) {
  // vmax·L0 = 1 m/s; De Groote's f_V crosses zero at ṽ = −1.0333.
  const MuscleParameters p = muscle(MuscleCurves{}, 0.0);
  const MuscleForce fast = muscleForce(p, muscleState(p, 0.3, -1.1));
  EXPECT_TRUE(fast.velocity_beyond_vmax);
  EXPECT_EQ(fast.force_velocity, 0.0);
  EXPECT_EQ(fast.active_tendon_coefficient, 0.0);
  const MuscleForce slower = muscleForce(p, muscleState(p, 0.3, -1.0));
  EXPECT_FALSE(slower.velocity_beyond_vmax);
  EXPECT_NEAR(slower.force_velocity, 0.01083547581045885, 1e-12);
  // Thelen: f_V is already 0 for ṽ ≤ −1 and no flag is needed.
  const MuscleParameters t = muscle(MuscleCurves::thelen2003(), 0.0);
  const MuscleForce tf = muscleForce(t, muscleState(t, 0.3, -1.5));
  EXPECT_EQ(tf.force_velocity, 0.0);
  EXPECT_FALSE(tf.velocity_beyond_vmax);
}

TEST(MuscleForce, ThelenActiveCoefficientIsOpenSimsStaticOptimisationForce) {
  // OpenSim SO: calcInextensibleTendonActiveFiberForce(s, 1.0) = F0 · f_L · fvInv(a = 1) · cos α
  // with v_M = cos α · v_MT. Recompute that chain independently here.
  const Thelen2003Curves c;
  const MuscleParameters p = muscle(MuscleCurves::thelen2003(c), 12.0);
  const double lmt = 0.29, vmt = 0.15;
  const double w = 0.1 * std::sin(12.0 * std::numbers::pi / 180.0);
  const double lm = std::sqrt((lmt - 0.2) * (lmt - 0.2) + w * w);
  const double cos_a = (lmt - 0.2) / lm;
  const double fal = std::exp(-(lm / 0.1 - 1.0) * (lm / 0.1 - 1.0) / 0.45);
  const double u = cos_a * vmt / (10.0 * 0.1);  // eccentric, below u*
  const double fv = (0.4 + 14.0 * u) / (0.4 + 10.0 * u);
  const MuscleForce f = muscleForce(p, muscleState(p, lmt, vmt));
  EXPECT_NEAR(f.active_tendon_coefficient, 1000.0 * fal * fv * cos_a, 1e-9);
}
