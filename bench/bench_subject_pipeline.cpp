// The measured-motion pipeline on real data: OrthoLoad patient S8R (tests/data/orthoload-s8r/,
// forward flexion with 2.4 kg, 566 frames at 50 Hz = 11.3 s).
//   BM_S8RSubjectFit    girdle subject fit (scales, ellipsoid, registration, muscle calibration)
//   BM_S8RMarkerMotion  inverse kinematics of the trial on the subject model (the counter
//                       ms_per_frame is the figure; the target is at most 1 ms a frame)
//   BM_S8RPipeline      fit + inverse kinematics + the coupled sharing problem with the hand load;
//                       the counter realtime_ratio is the pipeline's time over the 11.3 s the
//                       motion lasts (below 1: faster than the motion)
// The abduction's BM_MarkerMotion (bench_motion.cpp) is the baseline in the same run.
#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>

#include "motion/abduction.hpp"
#include "motion/measured_input.hpp"
#include "motion/measured_motion.hpp"
#include "optim/sharing_analysis.hpp"
#include "subject/subject_fit.hpp"

namespace {

using namespace girdle;

const motion::MarkerTable& trial() {
  static const motion::MarkerTable t = [] {
    motion::MarkerTable m =
        motion::readMarkerFile(std::string(GIRDLE_BENCH_DATA) + "/orthoload-s8r/transformed_MSffkg1.trc");
    motion::renameMarkers(m, motion::parseMarkerMap("US2=US,RS2=RS"));
    return m;
  }();
  return t;
}

subject::SubjectFitOptions fitOptions() {
  subject::SubjectFitOptions o;
  o.body_mass_kg = 84.6;
  return o;
}

const subject::SubjectFit& fitted() {
  static const subject::SubjectFit f = subject::fitSubject(trial(), nullptr, fitOptions());
  return f;
}

motion::MarkerMotionOptions ikOptions(const subject::SubjectFit& f) {
  motion::MarkerMotionOptions o;
  for (const auto& [name, w] : f.marker_weights) o.weights[name] = w;
  return o;
}

void BM_S8RSubjectFit(benchmark::State& state) {
  for (auto _ : state) {
    const subject::SubjectFit f = subject::fitSubject(trial(), nullptr, fitOptions());
    benchmark::DoNotOptimize(f.rms_after_mm);
  }
}
BENCHMARK(BM_S8RSubjectFit)->Unit(benchmark::kSecond)->Iterations(2);

void BM_S8RMarkerMotion(benchmark::State& state) {
  const MusculoskeletalModel m = fitted().model.build();
  const motion::MarkerMotionOptions o = ikOptions(fitted());
  double seconds = 0.0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const motion::MarkerMotion r = motion::motionFromMarkers(m.skeleton(), trial(), o);
    benchmark::DoNotOptimize(r.motion.vdot.data());
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  state.counters["ms_per_frame"] = 1e3 * seconds / static_cast<double>(state.iterations()) / trial().frames();
}
BENCHMARK(BM_S8RMarkerMotion)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_S8RPipeline(benchmark::State& state) {
  const double duration_s = trial().time[trial().frames() - 1] - trial().time[0];
  double seconds = 0.0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const subject::SubjectFit f = subject::fitSubject(trial(), nullptr, fitOptions());
    const MusculoskeletalModel m = f.model.build();
    motion::Motion mo = motion::motionFromMarkers(m.skeleton(), trial(), ikOptions(f)).motion;
    motion::HandLoadOptions h;
    h.mass_kg = 2.4;
    for (const motion::PointMass& p : motion::handLoads(m.skeleton(), h)) mo.loads.push_back(p);
    AnalysisOptions a;
    a.body_mass_kg = 84.6;
    const SharingAnalysis r = analyseSharing(m, mo, a);
    benchmark::DoNotOptimize(r.forces.tendon.data());
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  state.counters["realtime_ratio"] = seconds / static_cast<double>(state.iterations()) / duration_s;
}
BENCHMARK(BM_S8RPipeline)->Unit(benchmark::kSecond)->Iterations(2);

}  // namespace
