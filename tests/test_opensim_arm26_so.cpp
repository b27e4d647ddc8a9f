// Static optimisation of OpenSim's arm26 (arm26.osim: six Thelen2003Muscles, wrap objects)
// against the reference of opensim-core's testStaticOptimization, per frame and global, with
// its tolerances for this class: 0.025 (activation) and 4 N (force) RMS per column. The
// problem and the comparison: tests/opensim_arm26_so_fixture.hpp.
#include "opensim_arm26_so_fixture.hpp"

using namespace girdle;
using namespace girdle::test;

namespace {

constexpr double kActivationTolerance = 0.025;
constexpr double kForceTolerance = 4.0;  // N

const Arm26& arm26() {
  static const Arm26 a("Thelen2003Muscle");
  return a;
}

}  // namespace

TEST(OpenSimArm26, StaticOptimizationPerFrame) {
  checkArm26AgainstOpenSim(arm26(), arm26().model, SharingMode::kPerFrame, "per-frame", kActivationTolerance,
                           kForceTolerance);
}

TEST(OpenSimArm26, StaticOptimizationGlobal) {
  checkArm26AgainstOpenSim(arm26(), arm26().model, SharingMode::kGlobal, "global", kActivationTolerance,
                           kForceTolerance);
}
