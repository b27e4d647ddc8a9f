// The whole default abduction of Quental et al. 2012 (141 frames, 13° → 109° in 7 s at 20 Hz):
// from the prescribed angles to consistent q, v, v̇ (BM_AbductionDefault). Baselines in the same
// run, so the figure can be reported as a ratio:
//   * BM_AbductionPosesOnly: the 141 pose projections alone (guess → Φ = 0), no derivatives;
//   * BM_AbductionProjectedRates: poses plus the naive derivatives (project the prescribed
//     rates: one fit per frame instead of three);
//   * BM_OneFrameProjection: one pose projection (the unit of work).
// Also a landmark-driven motion of the same abduction (141 frames, 9 markers; BM_MarkerMotion)
// against its own baseline, one marker fit per frame without derivatives (BM_MarkerFitsOnly).
#include <benchmark/benchmark.h>

#include "io/builtin_models.hpp"
#include "motion/abduction.hpp"
#include "motion/consistent_kinematics.hpp"
#include "motion/marker_fit.hpp"
#include "motion/measured_motion.hpp"

using namespace girdle;
using namespace girdle::motion;

namespace {

const Model& model() {
  static const Model m = loadModel("quental2012");
  return m;
}

struct AbductionFixture {
  ShoulderKinematics sk{model()};
  AbductionOptions options;
  AbductionPath path{sk, options};
  Eigen::VectorXd times = frameTimes(options.duration_s, options.rate_hz);
  Eigen::VectorXd weights = shoulderWeights(sk, abductionWeights(options));
};

AbductionFixture& abduction() {
  static AbductionFixture f;
  return f;
}

void BM_AbductionDefault(benchmark::State& state) {
  for (auto _ : state) {
    const Motion m = generateAbduction(model(), AbductionOptions{});
    benchmark::DoNotOptimize(m.vdot.data());
  }
  state.counters["frames"] = 141;
}
BENCHMARK(BM_AbductionDefault)->Unit(benchmark::kMillisecond);

void BM_AbductionProjectedRates(benchmark::State& state) {
  AbductionOptions o;
  o.kinematics.derivatives = DerivativeMethod::kProjectedPrescribed;
  for (auto _ : state) {
    const Motion m = generateAbduction(model(), o);
    benchmark::DoNotOptimize(m.vdot.data());
  }
}
BENCHMARK(BM_AbductionProjectedRates)->Unit(benchmark::kMillisecond);

void BM_AbductionPosesOnly(benchmark::State& state) {
  AbductionFixture& f = abduction();
  Workspace ws(model());
  for (auto _ : state) {
    for (int k = 0; k < f.times.size(); ++k) {
      const ProjectionResult r = fitPose(model(), ws, f.path(f.times[k]).q, f.weights, f.options.kinematics);
      benchmark::DoNotOptimize(r.q.data());
    }
  }
}
BENCHMARK(BM_AbductionPosesOnly)->Unit(benchmark::kMillisecond);

void BM_OneFrameProjection(benchmark::State& state) {
  AbductionFixture& f = abduction();
  Workspace ws(model());
  const Eigen::VectorXd guess = f.path(3.5).q;
  for (auto _ : state) {
    const ProjectionResult r = fitPose(model(), ws, guess, f.weights, f.options.kinematics);
    benchmark::DoNotOptimize(r.q.data());
  }
}
BENCHMARK(BM_OneFrameProjection)->Unit(benchmark::kMicrosecond);

MarkerTable abductionMarkers() {
  const Motion m = generateAbduction(model(), AbductionOptions{});
  const std::vector<std::pair<std::string, std::string>> lm{{"Thorax", "IJ"},   {"Clavicle", "SC"}, {"Scapula", "AC"},
                                                            {"Scapula", "TS"},  {"Scapula", "AI"},  {"Humerus", "GH"},
                                                            {"Humerus", "HUC"}, {"Ulna", "US"},     {"Radius", "RS"}};
  MarkerTable t;
  t.source = "bench";
  t.time = m.time;
  t.xyz.resize(m.frames(), 3 * static_cast<Eigen::Index>(lm.size()));
  for (std::size_t j = 0; j < lm.size(); ++j) {
    t.markers.push_back(lm[j].second == "HUC" ? "EJC" : lm[j].second);
    const int b = *model().findBody(lm[j].first);
    const Vec3 s = model().landmarks()[*model().findLandmark(lm[j].first, lm[j].second)].p_BL_B;
    for (int k = 0; k < m.frames(); ++k)
      t.xyz.row(k).segment<3>(3 * static_cast<Eigen::Index>(j)) =
          (m.q.col(k).segment<3>(7 * b) + rotationMatrix(m.q.col(k).segment<4>(7 * b + 3)) * s).transpose();
  }
  t.data_rows.resize(static_cast<std::size_t>(m.frames()));
  t.lines.resize(static_cast<std::size_t>(m.frames()));
  return t;
}

void BM_MarkerMotion(benchmark::State& state) {
  const MarkerTable t = abductionMarkers();
  for (auto _ : state) {
    const MarkerMotion r = motionFromMarkers(model(), t, MarkerMotionOptions{});
    benchmark::DoNotOptimize(r.motion.vdot.data());
  }
}
BENCHMARK(BM_MarkerMotion)->Unit(benchmark::kMillisecond);

void BM_MarkerFitsOnly(benchmark::State& state) {
  const MarkerTable t = abductionMarkers();
  const std::vector<ModelMarker> markers = defaultModelMarkers(model());
  // The table's marker order, matched to the model markers by name.
  std::vector<ModelMarker> used;
  for (const auto& name : t.markers)
    for (const auto& m : markers)
      if (m.name == name) used.push_back(m);
  Workspace ws(model());
  const Eigen::VectorXd q0 = projectPositions(model(), ws, model().referencePositions()).q;
  for (auto _ : state) {
    Eigen::VectorXd warm = q0;
    for (int k = 0; k < t.frames(); ++k) {
      const MarkerFitResult r = fitMarkers(model(), ws, used, t.xyz.row(k).transpose(), warm);
      warm = r.q;
    }
    benchmark::DoNotOptimize(warm.data());
  }
}
BENCHMARK(BM_MarkerFitsOnly)->Unit(benchmark::kMillisecond);

}  // namespace
