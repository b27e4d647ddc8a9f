// What a Millard2012EquilibriumMuscle changes in its properties (muscles/millard2012_muscle.hpp):
// the damped model (the default) zeroes ActiveForceLengthCurve minimum_value and the slopes at
// vmax; the classic model (undamped, elastic tendon) raises them; the muscles OpenSim refuses
// are refused.
#include <gtest/gtest.h>

#include <string>

#include "multibody/model_error.hpp"
#include "muscles/millard2012_muscle.hpp"

using namespace girdle;

namespace {

std::string refusedField(const Millard2012MuscleProperties& p) {
  try {
    millard2012MuscleInUse(p);
  } catch (const ModelError& e) {
    return e.field();
  }
  return "accepted";
}

}  // namespace

TEST(Millard2012Muscle, DampedDefaultZeroesTheMinimumValue) {
  const Millard2012MuscleInUse m = millard2012MuscleInUse({});
  EXPECT_TRUE(m.damped);
  EXPECT_EQ(m.curves.active_force_length.minimum_value, 0.0);
  EXPECT_EQ(m.curves.force_velocity.concentric_slope_at_vmax, 0.0);
  ASSERT_EQ(m.changes.size(), 1u);
  EXPECT_EQ(m.changes[0], "ActiveForceLengthCurve minimum_value 0.1 -> 0");
  EXPECT_DOUBLE_EQ(m.minimum_activation, 0.01);
  // A rigid tendon without damping is the damped branch too; positive slopes at vmax go to 0.
  Millard2012MuscleProperties rigid;
  rigid.fiber_damping = 0.0;
  rigid.ignore_tendon_compliance = true;
  rigid.curves.force_velocity.eccentric_slope_at_vmax = 0.05;
  const Millard2012MuscleInUse r = millard2012MuscleInUse(rigid);
  EXPECT_TRUE(r.damped);
  EXPECT_EQ(r.curves.force_velocity.eccentric_slope_at_vmax, 0.0);
  EXPECT_EQ(r.changes.size(), 2u);
}

TEST(Millard2012Muscle, ClassicModelRaisesFloorAndSlopes) {
  Millard2012MuscleProperties p;
  p.fiber_damping = 0.0005;  // below 0.001: undamped
  p.curves.active_force_length.minimum_value = 0.0;
  const Millard2012MuscleInUse m = millard2012MuscleInUse(p);
  EXPECT_FALSE(m.damped);
  EXPECT_DOUBLE_EQ(m.curves.active_force_length.minimum_value, 0.1);
  EXPECT_DOUBLE_EQ(m.curves.force_velocity.concentric_slope_at_vmax, 0.125);  // ½·0.25
  EXPECT_DOUBLE_EQ(m.curves.force_velocity.eccentric_slope_at_vmax, 0.075);   // ½·0.15
  EXPECT_EQ(m.changes.size(), 3u);
  // The raised slopes still build valid curves, f_V now rising beyond ±vmax.
  const Millard2012Curves c(m.curves);
  EXPECT_NEAR(c.forceVelocity(-1.0).derivative, 0.125, 1e-12);
  EXPECT_NEAR(c.forceVelocity(1.1).value, 1.4 + 0.075 * 0.1, 1e-14);
}

TEST(Millard2012Muscle, RefusesWhatOpenSimRefuses) {
  Millard2012MuscleProperties classic;
  classic.fiber_damping = 0.0;
  classic.minimum_activation = 0.0;
  classic.min_control = 0.0;
  EXPECT_EQ(refusedField(classic), "minimum_activation");
  Millard2012MuscleProperties below;
  below.minimum_activation = 0.05;  // min_control keeps its default 0.01
  EXPECT_EQ(refusedField(below), "min_control");
  Millard2012MuscleProperties negative;
  negative.minimum_activation = -0.1;
  EXPECT_EQ(refusedField(negative), "minimum_activation");
  Millard2012MuscleProperties ok;
  ok.minimum_activation = 0.0;
  ok.min_control = 1e-5;  // arm26 with its Thelen values
  EXPECT_EQ(refusedField(ok), "accepted");
}
