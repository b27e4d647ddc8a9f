// Static optimisation of OpenSim's arm26 (arm26.osim: six Thelen2003Muscles, wrap objects)
// against the reference of opensim-core's testStaticOptimization (data and origin:
// tests/data/opensim-arm26/README.md).
//
// OpenSim's problem (peer README): at each frame minimise Σ a² with a in [min_control,
// max_control], subject to the equations of motion with each muscle's force a · F̂,
// F̂ = F0 f_L f_V cos α at the rigid-tendon fibre state, passive force excluded, no
// reserves; frames 0.25 to 0.75 s of the IK motion filtered at 6 Hz
// (motion/opensim_motion.hpp). girdle solves the same problem with its sharing solver,
// per frame and as one NLP over all frames (without activation-dynamics coupling the two
// are the same problem, so both must match). Comparison: OpenSim's per-column RMS (N − 1),
// tolerances 0.025 (activation) and 4 N (force), as testStaticOptimization.
#include <gtest/gtest.h>

#include "io/osim_muscle_reader.hpp"
#include "io/storage.hpp"
#include "motion/opensim_motion.hpp"
#include "opensim_compare.hpp"
#include "optim/sharing_analysis.hpp"

using namespace girdle;

namespace {

const std::string kDir = std::string(GIRDLE_TEST_DATA) + "/opensim-arm26/";
constexpr double kActivationTolerance = 0.025;
constexpr double kForceTolerance = 4.0;  // N

struct Arm26 {
  OsimModel osim = readOsimFile(kDir + "arm26.osim");
  MusculoskeletalModel model = load(osim);
  motion::Motion motion = motion::openSimCoordinateMotion(
      osim, readStorage(kDir + "arm26_InverseKinematics.mot"), {6.0, 0.25, 0.75}, "arm26_InverseKinematics.mot");

  static MusculoskeletalModel load(const OsimModel& osim) {
    std::vector<std::string> warnings;
    return MusculoskeletalModel(osim.model, readOsimMusclesFile(kDir + "arm26.osim", osim, {}, warnings));
  }
};

const Arm26& arm26() {
  static const Arm26 a;
  return a;
}

AnalysisOptions openSimStaticOptimisation(SharingMode mode) {
  AnalysisOptions o;
  o.mode = mode;
  o.objective = ObjectiveKind::ActivationPower;  // exponent 2
  o.coupling = false;
  o.stability = false;
  o.reserves = false;
  o.passive = false;
  return o;
}

Table resultTable(const SharingAnalysis& a, const Eigen::MatrixXd& by_frame) {
  Table t;
  t.labels = {"time"};
  t.labels.insert(t.labels.end(), a.segment_names.begin(), a.segment_names.end());
  t.data.resize(a.frames(), static_cast<Eigen::Index>(t.labels.size()));
  t.data.col(0) = a.time;
  t.data.rightCols(by_frame.rows()) = by_frame.transpose();
  return t;
}

void checkAgainstOpenSim(SharingMode mode, const char* name) {
  const Arm26& arm = arm26();
  ASSERT_EQ(arm.motion.frames(), 61);  // k = 90 ... 150 of OpenSim's grid
  EXPECT_NEAR(arm.motion.time[0], 0.2499997, 1e-6);
  const SharingAnalysis a = analyseSharing(arm.model, arm.motion, openSimStaticOptimisation(mode));
  ASSERT_TRUE(a.failed_frames.empty()) << name << ": " << a.failed_frames.size() << " frames failed";
  EXPECT_LT(a.summary.max_equation_residual, 1e-6);
  const Table act = resultTable(a, a.solution.activations), force = resultTable(a, a.forces.tendon);
  writeStorage(::testing::TempDir() + std::string("girdle_arm26_so_") + name + "_activation.sto", act,
               "Static Optimization");
  reportAndCheck(std::string("std_Thelen2003Muscle_arm26_StaticOptimization_activation.sto (") + name + ")",
                 compareWithStandard(act, readStorage(kDir + "std_Thelen2003Muscle_arm26_StaticOptimization_activation.sto")),
                 kActivationTolerance);
  reportAndCheck(std::string("std_Thelen2003Muscle_arm26_StaticOptimization_force.sto (") + name + ")",
                 compareWithStandard(force, readStorage(kDir + "std_Thelen2003Muscle_arm26_StaticOptimization_force.sto")),
                 kForceTolerance);
}

}  // namespace

TEST(OpenSimArm26, StaticOptimizationPerFrame) { checkAgainstOpenSim(SharingMode::PerFrame, "per-frame"); }

TEST(OpenSimArm26, StaticOptimizationGlobal) { checkAgainstOpenSim(SharingMode::Global, "global"); }
