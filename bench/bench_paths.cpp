// Cost per frame of the muscle paths of the built-in Quental 2012 model (all 37 segments of
// Table 5, read from the model file) at the reference pose: length, points and statuses
// (evaluatePath) plus the generalised force of a unit tension (unitTensionForce). Single
// segments represent each obstacle type. The baseline in the same run is the generalised
// force by central differences of the length over the 6n velocity coordinates (what one pays
// without the envelope-theorem derivative); report analytic/baseline ratios.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "geometry/path_evaluation.hpp"
#include "io/builtin_models.hpp"
#include "multibody/assembly.hpp"

using namespace girdle;

namespace {

struct Fixture {
  MusculoskeletalModel model = loadMusculoskeletalModel("quental2012");
  Workspace ws{model.skeleton()};
  Fixture() { setPositions(model.skeleton(), ws, model.skeleton().referencePositions()); }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

// One per obstacle type: via points only, sphere (+ cylinder), cylinder, stub, double
// cylinder on one body, double cylinder on two bodies.
const std::vector<std::string> kRepresentative = {"LVS", "BICl", "SRAs", "DLTa", "TRClg", "LTDt"};

BodyFrame moved(const BodyFrame& f, const Vec3& dr, const Vec3& dw) {
  return BodyFrame::fromPose(f.r_GB_G + dr, integrateRotation(f.p_GB, dw));
}

// −∂L/∂v by central differences over every velocity coordinate.
Eigen::VectorXd finiteDifferenceForce(const PathDefinition& path, const std::vector<BodyFrame>& frames) {
  const int n = static_cast<int>(frames.size());
  Eigen::VectorXd g(6 * n);
  const double h = 1e-6;
  std::vector<BodyFrame> f = frames;
  for (int b = 0; b < n; ++b)
    for (int j = 0; j < 6; ++j) {
      Vec3 dr = Vec3::Zero(), dw = Vec3::Zero();
      (j < 3 ? dr : dw)[j % 3] = h;
      f[b] = moved(frames[b], dr, dw);
      const double lp = evaluatePath(path, f).length;
      f[b] = moved(frames[b], -dr, -dw);
      const double lm = evaluatePath(path, f).length;
      f[b] = frames[b];
      g[6 * b + j] = -(lp - lm) / (2.0 * h);
    }
  return g;
}

// The segment by name, resolved when the benchmark runs (not at static initialisation); its
// obstacle statuses at the pose go into the label.
int segmentIndex(benchmark::State& state, const std::string& name) {
  Fixture& fx = fixture();
  const auto k = fx.model.findSegment(name);
  if (!k) {
    state.SkipWithError(("no segment " + name).c_str());
    return -1;
  }
  std::string label;
  for (const ObstacleState& o : evaluatePath(fx.model.segment(*k).path, fx.ws.frames).obstacles)
    label += (label.empty() ? "" : ", ") + std::string(toString(o.status));
  state.SetLabel(label.empty() ? "via points only" : label);
  return *k;
}

void analytic(benchmark::State& state, const std::string& name) {
  const int segment = segmentIndex(state, name);
  if (segment < 0) return;
  Fixture& fx = fixture();
  const PathDefinition& path = fx.model.segment(segment).path;
  for (auto _ : state) {
    const PathState s = evaluatePath(path, fx.ws.frames);
    std::vector<BodyForceBlock> f = unitTensionForce(s);
    benchmark::DoNotOptimize(f.data());
  }
}

void lengthOnly(benchmark::State& state, const std::string& name) {
  const int segment = segmentIndex(state, name);
  if (segment < 0) return;
  Fixture& fx = fixture();
  const PathDefinition& path = fx.model.segment(segment).path;
  for (auto _ : state) {
    const PathState s = evaluatePath(path, fx.ws.frames);
    benchmark::DoNotOptimize(s.length);
  }
}

void baseline(benchmark::State& state, const std::string& name) {
  const int segment = segmentIndex(state, name);
  if (segment < 0) return;
  Fixture& fx = fixture();
  const PathDefinition& path = fx.model.segment(segment).path;
  for (auto _ : state) {
    Eigen::VectorXd g = finiteDifferenceForce(path, fx.ws.frames);
    benchmark::DoNotOptimize(g.data());
  }
}

void BM_AllSegments_Analytic(benchmark::State& state) {
  Fixture& fx = fixture();
  const int n = fx.model.skeleton().velocityCoordinateCount();
  Eigen::VectorXd g(n);
  for (auto _ : state) {
    g.setZero();
    for (const MuscleSegment& m : fx.model.segments()) addUnitTensionForce(evaluatePath(m.path, fx.ws.frames), 1.0, g);
    benchmark::DoNotOptimize(g.data());
  }
  state.counters["segments"] = fx.model.segmentCount();
}

void BM_AllSegments_FiniteDifferenceBaseline(benchmark::State& state) {
  Fixture& fx = fixture();
  const int n = fx.model.skeleton().velocityCoordinateCount();
  Eigen::VectorXd g(n);
  for (auto _ : state) {
    g.setZero();
    for (const MuscleSegment& m : fx.model.segments()) g += finiteDifferenceForce(m.path, fx.ws.frames);
    benchmark::DoNotOptimize(g.data());
  }
  state.counters["segments"] = fx.model.segmentCount();
}

BENCHMARK(BM_AllSegments_Analytic)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AllSegments_FiniteDifferenceBaseline)->Unit(benchmark::kMicrosecond);

const int kRegistered = [] {
  for (const std::string& name : kRepresentative) {
    benchmark::RegisterBenchmark(("BM_Path_LengthAndForce/" + name).c_str(), analytic, name)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("BM_Path_LengthOnly/" + name).c_str(), lengthOnly, name)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("BM_Path_FiniteDifferenceBaseline/" + name).c_str(), baseline, name)
        ->Unit(benchmark::kMicrosecond);
  }
  return 0;
}();

}  // namespace
