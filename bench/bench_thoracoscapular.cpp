// The thoracoscapular subject model (Seth et al. 2019; tests/data/thoracoscapular/) and one of
// its measured trials at 100 Hz (ABD01, 1091 frames, 10.9 s; tests/data/thoracoscapular-forces/),
// as `girdle solve --model TSM_subject_noWeight.osim --motion ABD01.mot --objective activation2
// --lowpass-hz 6` runs them (issue 20):
//   BM_TsmImport                  the skeleton, the 33 muscles and 17 actuators read from the .osim;
//   BM_TsmTrialAnalysis/<global>  the whole static optimisation of the trial (motion from the
//                                 coordinates, OpenSim's 6 Hz filter, problem build, solve),
//                                 per frame (0) and global (1).
// Compare with BM_SharingQuentalModes/20 (the default Quental job) in the same run; the
// counters give the ratio to the trial's duration.
#include <benchmark/benchmark.h>

#include "io/builtin_models.hpp"
#include "io/osim_reader.hpp"
#include "io/storage.hpp"
#include "motion/opensim_motion.hpp"
#include "optim/sharing_analysis.hpp"

using namespace girdle;

namespace {

const std::string kModel = std::string(GIRDLE_SOURCE_DIR) + "/tests/data/thoracoscapular/TSM_subject_noWeight.osim";
const std::string kTrial = std::string(GIRDLE_SOURCE_DIR) + "/tests/data/thoracoscapular-forces/ABD01.mot";

void BM_TsmImport(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(loadMusculoskeletalModel(kModel));
}

void BM_TsmTrialAnalysis(benchmark::State& state) {
  const MusculoskeletalModel model = loadMusculoskeletalModel(kModel);
  const OsimModel osim = readOsimFile(kModel);
  const Table coordinates = readStorage(kTrial);
  AnalysisOptions o;
  o.mode = state.range(0) ? SharingMode::kGlobal : SharingMode::kPerFrame;
  o.objective = ObjectiveKind::kActivationPower;
  o.coupling = o.stability = o.reserves = o.passive = false;
  bool ok = true;
  double duration = 0.0;
  int frames = 0;
  for (auto _ : state) {
    motion::OpenSimMotionOptions mo;
    mo.lowpass_hz = 6.0;
    const motion::Motion m = motion::openSimCoordinateMotion(osim, coordinates, mo, kTrial);
    const SharingAnalysis a = analyseSharing(model, m, o);
    ok = ok && a.failed_frames.empty();
    frames = m.frames();
    duration = m.time[m.frames() - 1] - m.time[0];
  }
  state.counters["frames"] = frames;
  state.counters["trial_s"] = duration;
  state.counters["status"] = ok ? 1.0 : 0.0;
}

}  // namespace

BENCHMARK(BM_TsmImport)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK(BM_TsmTrialAnalysis)->Arg(0)->Arg(1)->ArgNames({"global"})->Unit(benchmark::kMillisecond)->Iterations(2);
