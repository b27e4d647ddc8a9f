// Cost per frame of the muscle part of the Quental 2012 model (models/quental2012.yaml, 37
// segments) as the force-sharing problem needs it: every segment's length, its generalised
// force of a unit tension (one column of the 42 × 37 matrix −∂L/∂v), its lengthening velocity
// and its fibre state (l̃, ṽ). "One pose" is the reference pose; "abduction" cycles through the
// 141 frames of the default abduction (motion/abduction.hpp), whose poses wrap differently.
// Baseline in the same run: the same 42 × 37 matrix by central differences of the lengths over
// the 42 velocity coordinates (84 evaluations of all paths), what one pays without the
// envelope-theorem derivative. Report µs per frame and the analytic/baseline ratio.
#include <benchmark/benchmark.h>

#include <vector>

#include "geometry/path_evaluation.hpp"
#include "io/builtin_models.hpp"
#include "motion/abduction.hpp"
#include "multibody/assembly.hpp"
#include "muscles/muscle_state.hpp"
#include "muscles/musculoskeletal_model.hpp"

using namespace girdle;

namespace {

struct ModelFixture {
  MusculoskeletalModel model = loadMusculoskeletalModel("quental2012");
  const Model& skeleton = model.skeleton();
  motion::Motion abduction = motion::generateAbduction(skeleton, motion::AbductionOptions{});
  Workspace ws{skeleton};
  std::vector<PathState> states;
  Eigen::MatrixXd forces = Eigen::MatrixXd::Zero(skeleton.velocityCoordinateCount(), model.segmentCount());
  std::vector<MuscleState> fibres = std::vector<MuscleState>(static_cast<std::size_t>(model.segmentCount()));
};

ModelFixture& fixture() {
  static ModelFixture f;
  return f;
}

/// q and v of frame k: k < 0 is the reference pose at rest.
void setFrame(ModelFixture& f, int k) {
  if (k < 0) {
    setPositions(f.skeleton, f.ws, f.skeleton.referencePositions());
    setVelocities(f.skeleton, f.ws, Eigen::VectorXd::Zero(f.skeleton.velocityCoordinateCount()));
  } else {
    setPositions(f.skeleton, f.ws, f.abduction.q.col(k));
    setVelocities(f.skeleton, f.ws, f.abduction.v.col(k));
  }
}

/// Everything per frame: lengths, unit-tension forces (matrix columns), velocities, fibre states.
void fullFrame(ModelFixture& f) {
  evaluateMusclePaths(f.model, f.ws.frames, f.states);
  f.forces.setZero();
  for (int i = 0; i < f.model.segmentCount(); ++i) {
    const PathState& s = f.states[static_cast<std::size_t>(i)];
    addUnitTensionForce(s, 1.0, f.forces.col(i));
    f.fibres[static_cast<std::size_t>(i)] =
        muscleState(f.model.segment(i).parameters, s.length, lengtheningVelocity(s, f.ws.twists));
  }
}

/// The force matrix by central differences of every segment's length over the 6n coordinates.
void finiteDifferenceFrame(ModelFixture& f) {
  const int n = f.skeleton.bodyCount();
  const double h = 1e-6;
  std::vector<BodyFrame> moved = f.ws.frames;
  std::vector<PathState> plus, minus;
  for (int b = 0; b < n; ++b)
    for (int j = 0; j < 6; ++j) {
      const BodyFrame& f0 = f.ws.frames[static_cast<std::size_t>(b)];
      Vec3 dr = Vec3::Zero(), dw = Vec3::Zero();
      (j < 3 ? dr : dw)[j % 3] = h;
      moved[static_cast<std::size_t>(b)] = BodyFrame::fromPose(f0.r_GB_G + dr, integrateRotation(f0.p_GB, dw));
      evaluateMusclePaths(f.model, moved, plus);
      moved[static_cast<std::size_t>(b)] = BodyFrame::fromPose(f0.r_GB_G - dr, integrateRotation(f0.p_GB, -dw));
      evaluateMusclePaths(f.model, moved, minus);
      moved[static_cast<std::size_t>(b)] = f0;
      for (int i = 0; i < f.model.segmentCount(); ++i)
        f.forces(6 * b + j, i) =
            -(plus[static_cast<std::size_t>(i)].length - minus[static_cast<std::size_t>(i)].length) / (2.0 * h);
    }
}

void BM_ModelPaths_OnePose_LengthsForcesStates(benchmark::State& state) {
  ModelFixture& f = fixture();
  setFrame(f, -1);
  for (auto _ : state) {
    fullFrame(f);
    benchmark::DoNotOptimize(f.forces.data());
  }
  state.counters["segments"] = f.model.segmentCount();
}

void BM_ModelPaths_OnePose_LengthsOnly(benchmark::State& state) {
  ModelFixture& f = fixture();
  setFrame(f, -1);
  for (auto _ : state) {
    evaluateMusclePaths(f.model, f.ws.frames, f.states);
    benchmark::DoNotOptimize(f.states.data());
  }
}

void BM_ModelPaths_OnePose_FiniteDifferenceBaseline(benchmark::State& state) {
  ModelFixture& f = fixture();
  setFrame(f, -1);
  for (auto _ : state) {
    finiteDifferenceFrame(f);
    benchmark::DoNotOptimize(f.forces.data());
  }
}

void BM_ModelPaths_Abduction_LengthsForcesStates(benchmark::State& state) {
  ModelFixture& f = fixture();
  int k = 0;
  for (auto _ : state) {
    setFrame(f, k);  // included: a frame of the sharing problem starts from q and v
    fullFrame(f);
    benchmark::DoNotOptimize(f.forces.data());
    k = (k + 1) % f.abduction.frames();
  }
  state.counters["frames"] = f.abduction.frames();
}

void BM_ModelPaths_Abduction_FiniteDifferenceBaseline(benchmark::State& state) {
  ModelFixture& f = fixture();
  int k = 0;
  for (auto _ : state) {
    setFrame(f, k);
    finiteDifferenceFrame(f);
    benchmark::DoNotOptimize(f.forces.data());
    k = (k + 1) % f.abduction.frames();
  }
}

BENCHMARK(BM_ModelPaths_OnePose_LengthsForcesStates)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ModelPaths_OnePose_LengthsOnly)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ModelPaths_OnePose_FiniteDifferenceBaseline)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ModelPaths_Abduction_LengthsForcesStates)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ModelPaths_Abduction_FiniteDifferenceBaseline)->Unit(benchmark::kMicrosecond);

}  // namespace
