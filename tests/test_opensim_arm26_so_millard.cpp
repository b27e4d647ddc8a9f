// Static optimisation of OpenSim's arm26 with its muscles as Millard2012EquilibriumMuscles,
// built as opensim-core's testStaticOptimization builds it (Object::renameType of every
// Thelen2003Muscle; the reader supplies the Millard defaults: fiber_damping 0.1, so the damped
// model, ActiveForceLengthCurve minimum_value 0, the default curve objects), against
// std_Millard2012EquilibriumMuscle_arm26_StaticOptimization_{activation,force}.sto, per frame
// and global (problem and comparison: tests/opensim_arm26_so_fixture.hpp).
//
// Those reference files were computed by an OpenSim 3.0 development version whose default
// Millard curves differ from today's (tests/millard2012_opensim30_curves.hpp); OpenSim's own
// test therefore compares today's Millard2012EquilibriumMuscle with them at 0.04 activation
// and 5 N, not at Thelen's 0.025 and 4 N. So:
//   · with today's curves (what girdle imports), per-column RMS within OpenSim's own 0.04 and
//     5 N for this class;
//   · with the curves of the version that wrote the files, rebuilt from the same quintic
//     Bézier corners, within 0.025 and 4 N, and the force per unit activation F̂ that OpenSim
//     stored (force / activation) equal to girdle's F0 f_L f_V cos α to a small fraction of F0;
//   · the De Groote 2016 stand-in used before misses OpenSim's activations by more than 0.025.
#include <cmath>
#include <iostream>

#include "millard2012_opensim30_curves.hpp"
#include "muscles/muscle_force.hpp"
#include "opensim_arm26_so_fixture.hpp"

using namespace girdle;
using namespace girdle::test;

namespace {

constexpr double kActivationTolerance = 0.025;               // testStaticOptimization, Thelen2003Muscle
constexpr double kForceTolerance = 4.0;                      // N
constexpr double kOpenSimMillardActivationTolerance = 0.04;  // testStaticOptimization, Millard2012EquilibriumMuscle
constexpr double kOpenSimMillardForceTolerance = 5.0;        // N

const Arm26& arm26() {
  static const Arm26 a("Millard2012EquilibriumMuscle");
  return a;
}

// The arm26 Millard model with every segment's curves replaced.
MusculoskeletalModel withCurves(const MuscleCurves& curves) {
  std::vector<MuscleSegment> segments = arm26().model.segments();
  for (MuscleSegment& s : segments) s.parameters.curves = curves;
  return MusculoskeletalModel(arm26().osim.model, segments);
}

const MusculoskeletalModel& openSim30Model() {
  static const MusculoskeletalModel m = withCurves(MuscleCurves::millard2012(millard2012OpenSim30Curves()));
  return m;
}

}  // namespace

TEST(OpenSimArm26Millard, ImportedWithTodaysDampedCurves) {
  for (const MuscleSegment& s : arm26().model.segments()) {
    const Millard2012Curves* m = s.parameters.curves.millard();
    ASSERT_NE(m, nullptr) << s.name;
    ASSERT_NE(m->parameters(), nullptr);
    EXPECT_EQ(m->parameters()->active_force_length.minimum_value, 0.0) << s.name;
    EXPECT_DOUBLE_EQ(m->parameters()->active_force_length.transition_norm_fiber_length, 0.73);
    EXPECT_DOUBLE_EQ(s.parameters.min_activation, 1e-5);  // the file's min_control
  }
}

TEST(OpenSimArm26Millard, StaticOptimizationPerFrame) {
  checkArm26AgainstOpenSim(arm26(), arm26().model, SharingMode::kPerFrame, "per-frame",
                           kOpenSimMillardActivationTolerance, kOpenSimMillardForceTolerance);
}

TEST(OpenSimArm26Millard, StaticOptimizationGlobal) {
  checkArm26AgainstOpenSim(arm26(), arm26().model, SharingMode::kGlobal, "global", kOpenSimMillardActivationTolerance,
                           kOpenSimMillardForceTolerance);
}

TEST(OpenSimArm26Millard, StaticOptimizationWithTheReferenceCurvesPerFrame) {
  checkArm26AgainstOpenSim(arm26(), openSim30Model(), SharingMode::kPerFrame, "OpenSim 3.0 curves, per-frame",
                           kActivationTolerance, kForceTolerance);
}

TEST(OpenSimArm26Millard, StaticOptimizationWithTheReferenceCurvesGlobal) {
  checkArm26AgainstOpenSim(arm26(), openSim30Model(), SharingMode::kGlobal, "OpenSim 3.0 curves, global",
                           kActivationTolerance, kForceTolerance);
}

// OpenSim's F̂ = force/activation of the std files, frame by frame, against girdle's
// F0 f_L f_V cos α at the same musculotendon lengths and velocities: equal to 0.5 % of F0 RMS
// with the reference version's curves (where the path is girdle's own evaluation of
// OpenSim's wraps, BIClong and TRIlong, the paths' small differences show), and not with
// today's curves, which differ from them by several per cent of F0.
TEST(OpenSimArm26Millard, ForcePerUnitActivationIsOpenSims) {
  const SharingAnalysis a =
      analyseSharing(arm26().model, arm26().motion, openSimStaticOptimisation(SharingMode::kPerFrame));
  const Table act = readStorage(kArm26Dir + "std_Millard2012EquilibriumMuscle_arm26_StaticOptimization_activation.sto");
  const Table force = readStorage(kArm26Dir + "std_Millard2012EquilibriumMuscle_arm26_StaticOptimization_force.sto");
  const Millard2012Curves reference = millard2012OpenSim30Curves();
  double worst_reference = 0.0, worst_today = 0.0;
  for (std::size_t m = 0; m < arm26().model.segments().size(); ++m) {
    const MuscleParameters& today = arm26().model.segments()[m].parameters;
    MuscleParameters then = today;
    then.curves = MuscleCurves::millard2012(reference);
    const auto column = act.findColumn(today.name);
    ASSERT_TRUE(column.has_value()) << today.name;
    double sum_reference = 0.0, sum_today = 0.0;
    for (int f = 0; f < a.frames(); ++f) {
      const int row = act.nearestRow(a.time[f]);
      const double f_hat = force.data(row, *column) / act.data(row, *column);
      const Eigen::Index i = static_cast<Eigen::Index>(m);
      const MuscleState s = muscleState(today, a.musculotendon_length_m(i, f), a.musculotendon_velocity_m_s(i, f));
      sum_reference += std::pow(muscleForce(then, s).active_tendon_coefficient - f_hat, 2);
      sum_today += std::pow(muscleForce(today, s).active_tendon_coefficient - f_hat, 2);
    }
    const double rms_reference = std::sqrt(sum_reference / a.frames()) / today.max_isometric_force;
    const double rms_today = std::sqrt(sum_today / a.frames()) / today.max_isometric_force;
    std::cout << "[ F-hat vs OpenSim ] " << today.name << ": RMS " << rms_reference * 100
              << " % of F0 with the reference version's curves, " << rms_today * 100 << " % with today's\n";
    EXPECT_LT(rms_reference, 0.005) << today.name;
    worst_reference = std::max(worst_reference, rms_reference);
    worst_today = std::max(worst_today, rms_today);
  }
  EXPECT_GT(worst_today, 0.05);
  EXPECT_LT(worst_reference, worst_today / 10);
}

// The comparison sees the curves: the same muscles with girdle's De Groote 2016 curves (the
// closed-form stand-in used before) miss OpenSim's activations by more than 0.025.
TEST(OpenSimArm26Millard, ReferenceSeesTheCurves) {
  const WorstRms w = checkArm26AgainstOpenSim(arm26(), withCurves(MuscleCurves::deGroote2016()), SharingMode::kPerFrame,
                                              "De Groote stand-in", 0.0, 0.0, false);
  std::cout << "[ De Groote stand-in vs std_Millard2012EquilibriumMuscle ] worst RMS: activation " << w.activation
            << ", force " << w.force << " N\n";
  EXPECT_GT(w.activation, kActivationTolerance);
}
