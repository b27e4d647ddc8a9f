// OpenSim's arm26 static optimisation (tests/test_opensim_arm26_so.cpp: six Thelen2003
// muscles with their wrap objects, Σ a², 61 frames from 0.25 to 0.75 s of the IK motion
// filtered at 6 Hz), per frame and as one NLP over all frames, in frames per second.
//
// BM_Arm26StaticOptimisationBuild: the problem build (paths with OpenSim's wrap rules, Hill
// states, equations of motion) for all frames. BM_Arm26StaticOptimisationSolve/<mode>: the
// solve alone (Ipopt). BM_Arm26StaticOptimisationAnalysis/<mode>: build, solve and
// post-processing (analyseSharing, what `girdle solve` runs). Counters: frames,
// frames_per_s (wall), frames_per_cpu_s (process CPU, the better measure on a shared
// machine), status (1 = every frame optimal).
#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>

#include "io/osim_muscle_reader.hpp"
#include "io/storage.hpp"
#include "motion/opensim_motion.hpp"
#include "optim/model_sharing_problem.hpp"
#include "optim/sharing_analysis.hpp"
#include "optim/sharing_solver.hpp"

using namespace girdle;

namespace {

const std::string kDir = std::string(GIRDLE_SOURCE_DIR) + "/tests/data/opensim-arm26/";

struct Arm26 {
  OsimModel osim = readOsimFile(kDir + "arm26.osim");
  MusculoskeletalModel model = [this] {
    std::vector<std::string> w;
    return MusculoskeletalModel(osim.model, readOsimMusclesFile(kDir + "arm26.osim", osim, {}, w));
  }();
  motion::Motion motion =
      motion::openSimCoordinateMotion(osim, readStorage(kDir + "arm26_InverseKinematics.mot"), {6.0, 0.25, 0.75});
};

const Arm26& arm26() {
  static const Arm26 a;
  return a;
}

AnalysisOptions soOptions(SharingMode mode) {
  AnalysisOptions o;
  o.mode = mode;
  o.objective = ObjectiveKind::kActivationPower;
  o.coupling = o.stability = o.reserves = o.passive = false;
  return o;
}

ModelProblemOptions problemOptions() {
  ModelProblemOptions p;
  p.objective.kind = ObjectiveKind::kActivationPower;
  p.glenohumeral_stability = p.scapulothoracic_compression = false;
  p.reserves = false;
  p.exclude_passive_force = true;
  p.coupling.activation_dynamics = false;
  return p;
}

MotionFrames framesOf(const motion::Motion& m) { return {m.time, m.q, m.v, m.vdot, {}}; }

double cpuSeconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

/// Runs `once` (returning whether it succeeded) for every benchmark iteration and reports
/// frames per wall and per CPU second.
template <class Once>
void measure(benchmark::State& state, int frames, Once once) {
  double wall = 0.0, cpu = 0.0;
  long n = 0;
  bool ok = true;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpuSeconds();
    ok = once() && ok;
    cpu += cpuSeconds() - c0;
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++n;
  }
  state.counters["frames"] = frames;
  state.counters["frames_per_s"] = frames * static_cast<double>(n) / wall;
  state.counters["frames_per_cpu_s"] = frames * static_cast<double>(n) / cpu;
  state.counters["status"] = ok ? 1.0 : 0.0;
}

void BM_Arm26StaticOptimisationBuild(benchmark::State& state) {
  const Arm26& a = arm26();
  const MotionFrames frames = framesOf(a.motion);
  measure(state, a.motion.frames(), [&] {
    benchmark::DoNotOptimize(buildSharingProblem(a.model, frames, problemOptions()));
    return true;
  });
}

void BM_Arm26StaticOptimisationSolve(benchmark::State& state) {
  const Arm26& a = arm26();
  const SharingProblem p = buildSharingProblem(a.model, framesOf(a.motion), problemOptions()).problem;
  SolverOptions o;
  o.mode = state.range(0) ? SharingMode::kGlobal : SharingMode::kPerFrame;
  measure(state, p.frameCount(), [&] { return solveSharing(p, o).success(); });
}

void BM_Arm26StaticOptimisationAnalysis(benchmark::State& state) {
  const Arm26& a = arm26();
  const AnalysisOptions o = soOptions(state.range(0) ? SharingMode::kGlobal : SharingMode::kPerFrame);
  measure(state, a.motion.frames(), [&] { return analyseSharing(a.model, a.motion, o).failed_frames.empty(); });
}

}  // namespace

BENCHMARK(BM_Arm26StaticOptimisationBuild)->Unit(benchmark::kMillisecond);
// Argument: 0 = per frame, 1 = global.
BENCHMARK(BM_Arm26StaticOptimisationSolve)->Arg(0)->Arg(1)->ArgNames({"global"})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Arm26StaticOptimisationAnalysis)->Arg(0)->Arg(1)->ArgNames({"global"})->Unit(benchmark::kMillisecond);
