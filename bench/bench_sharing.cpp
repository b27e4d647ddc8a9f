// The all-frames muscle-force-sharing solve at the size of the Quental 2012 shoulder
// (42 velocity coordinates, 33 multipliers, 37 muscle segments) on the synthetic problem of
// tests/fixtures/synthetic_problem.hpp: GH stability (9 rows) and ST compression (2 bounds) at every
// frame, the energy objective, default solver options (reduced formulation, Mehrotra, all
// activation-dynamics rows that can be active, forward Euler).
//
// Targets (issue 5): global solve < 1.0 s at 141 frames (7 s of motion, 20 Hz) and < 5 s at
// 701 frames (100 Hz), time growing no faster than linearly, peak memory < 500 MB. Reported
// as ratios to the motion's duration (s_per_motion_s) and to the per-frame mode of the same
// problem in the same run.
//
// At 20 Hz the forward-Euler activation-dynamics bounds are implied by 0 ≤ a ≤ 1
// (Δt = 50 ms ≥ τ_act = 15 ms, = τ_deact = 50 ms): the coupled global NLP has no coupling
// rows and equals the uncoupled one. At 100 Hz they bind (Δt/τ = 0.67 and 0.2).
//
// The global solves use SchurKktSolver (IpoptSettings::linear_solver "auto"); the coupled one
// is also run with MUMPS in the same run (global_over_mumps_cpu).
//
// Counters (seconds are wall time of the Ipopt calls; *_cpu_s process CPU time, the better
// measure on a shared machine): frames, ipopt_iterations, status (1 = every frame optimal
// and within tolerance), coupling_rows, peak_rss_MB (getrusage maximum of the process so far).
#include <benchmark/benchmark.h>

#include <link.h>
#include <sys/resource.h>

#include <map>
#include <memory>
#include <string>

#include "io/builtin_models.hpp"
#include "motion/abduction.hpp"
#include "optim/model_sharing_problem.hpp"
#include "optim/sharing_solver.hpp"
#include "tests/fixtures/synthetic_problem.hpp"

using namespace girdle;

namespace {

double peakRssMB() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // Linux: kB
}

const SharingProblem& problemOf(int frames) {
  static std::map<int, std::unique_ptr<SyntheticSharingProblem>> cache;
  auto& slot = cache[frames];
  if (!slot) {
    SyntheticSharingSpec spec;
    spec.frames = frames;
    slot = std::make_unique<SyntheticSharingProblem>(makeSyntheticSharingProblem(spec));
  }
  return slot->problem;
}

/// The BLAS library the process loaded (MUMPS's dense kernels run in it; Debian's
/// alternatives pick OpenBLAS when libopenblas0-serial is installed, else the reference BLAS).
std::string loadedBlas() {
  std::string found = "unknown";
  dl_iterate_phdr(
      [](dl_phdr_info* info, size_t, void* out) {
        const std::string name = info->dlpi_name ? info->dlpi_name : "";
        if (name.find("blas") != std::string::npos) *static_cast<std::string*>(out) = name;
        return 0;
      },
      &found);
  return found;
}

/// The real problem: the Quental model along the default abduction sampled at `rate_hz`.
const SharingProblem& quentalProblemAt(int rate_hz) {
  static std::map<int, std::unique_ptr<ModelSharingProblem>> cache;
  auto& slot = cache[rate_hz];
  if (!slot) {
    const MusculoskeletalModel model = loadMusculoskeletalModel("quental2012");
    motion::AbductionOptions o;
    o.rate_hz = rate_hz;
    const motion::Motion m = motion::generateAbduction(model.skeleton(), o);
    MotionFrames frames{m.time, m.q, m.v, m.vdot, {}};
    for (int k = 0; k < m.frames(); ++k) frames.loads.push_back(m.pointLoads(model.skeleton(), k));
    slot = std::make_unique<ModelSharingProblem>(buildSharingProblem(model, frames));
  }
  return slot->problem;
}

double duration(const SharingProblem& p) { return p.frames.back().time_s - p.frames.front().time_s; }

/// The global (coupled) solve, repeated.
void BM_SharingGlobal(benchmark::State& state) {
  const SharingProblem& p = problemOf(static_cast<int>(state.range(0)));
  SharingSolution s;
  double wall = 0, cpu = 0;
  int n = 0;
  for (auto _ : state) {
    s = solveSharing(p);
    wall += s.seconds();
    cpu += s.cpuSeconds();
    ++n;
    benchmark::DoNotOptimize(s.activations.data());
  }
  state.counters["frames"] = p.frameCount();
  state.counters["ipopt_iterations"] = s.iterations();
  state.counters["solve_s"] = wall / n;
  state.counters["solve_cpu_s"] = cpu / n;
  state.counters["s_per_motion_s"] = wall / n / duration(p);
  state.counters["coupling_rows"] = s.solves.back().coupling_rows;
  state.counters["status"] = s.success() ? 1.0 : 0.0;
  state.counters["peak_rss_MB"] = peakRssMB();
}

/// The ways on one problem: global coupled (default, SchurKktSolver), the same with MUMPS
/// (the baseline of the linear solver), global uncoupled, per-frame (uncoupled, warm-started
/// frame to frame).
void runModes(benchmark::State& state, SharingProblem p) {
  SolverOptions per_frame, mumps;
  per_frame.mode = SharingMode::kPerFrame;
  mumps.ipopt.linear_solver = "mumps";
  double g = 0, gc = 0, mc = 0, u = 0, uc = 0, f = 0, fc = 0;
  int iters_g = 0, iters_u = 0, iters_f = 0, rows = 0;
  bool ok = true;
  std::string solver;
  for (auto _ : state) {
    p.coupling.activation_dynamics.reset();
    const SharingSolution sg = solveSharing(p);
    const SharingSolution sm = solveSharing(p, mumps);
    p.coupling.activation_dynamics = false;
    const SharingSolution su = solveSharing(p);
    p.coupling.activation_dynamics.reset();
    const SharingSolution sf = solveSharing(p, per_frame);
    g += sg.seconds(), gc += sg.cpuSeconds(), iters_g = sg.iterations(), rows = sg.solves.back().coupling_rows;
    mc += sm.cpuSeconds();
    u += su.seconds(), uc += su.cpuSeconds(), iters_u = su.iterations();
    f += sf.seconds(), fc += sf.cpuSeconds(), iters_f = sf.iterations();
    solver = sg.solves.back().linear_solver;
    ok = ok && sg.success() && sm.success() && su.success() && sf.success();
    // Both linear solvers reach the same optimum; without coupling, global and per-frame agree.
    ok = ok && std::abs(sg.objective - sm.objective) < 1e-8 * std::abs(sm.objective);
    ok = ok && (su.activations - sf.activations).lpNorm<Eigen::Infinity>() < 1e-5;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["frames"] = p.frameCount();
  state.counters["global_s"] = g / n;
  state.counters["global_cpu_s"] = gc / n;
  state.counters["global_mumps_cpu_s"] = mc / n;
  state.counters["global_over_mumps_cpu"] = gc / mc;
  state.counters["global_uncoupled_cpu_s"] = uc / n;
  state.counters["per_frame_cpu_s"] = fc / n;
  state.counters["global_over_per_frame_cpu"] = gc / fc;
  state.counters["uncoupled_over_per_frame_cpu"] = uc / fc;
  state.counters["global_s_per_motion_s"] = g / n / duration(p);
  state.counters["iters_global"] = iters_g;
  state.counters["iters_uncoupled"] = iters_u;
  state.counters["iters_per_frame"] = iters_f;
  state.counters["coupling_rows"] = rows;
  state.counters["status"] = ok ? 1.0 : 0.0;
  state.counters["peak_rss_MB"] = peakRssMB();
  state.SetLabel("linear solver " + solver + ", BLAS " + loadedBlas());
}

void BM_SharingModes(benchmark::State& state) { runModes(state, problemOf(static_cast<int>(state.range(0)))); }
/// The same on the real model and motion (argument: sampling rate, Hz).
void BM_SharingQuentalModes(benchmark::State& state) {
  runModes(state, quentalProblemAt(static_cast<int>(state.range(0))));
}

/// Growth with the number of frames at a fixed rate: the coupled 100 Hz abduction cut to its
/// first `range(0)` frames (every coupling row kept inside the cut).
void BM_SharingQuentalCoupledFrames(benchmark::State& state) {
  SharingProblem p = quentalProblemAt(100);
  p.frames.resize(static_cast<std::size_t>(state.range(0)));
  SharingSolution s;
  for (auto _ : state) s = solveSharing(p);
  state.counters["frames"] = p.frameCount();
  state.counters["global_cpu_s"] = s.cpuSeconds();
  state.counters["cpu_ms_per_frame"] = 1e3 * s.cpuSeconds() / p.frameCount();
  state.counters["iterations"] = s.iterations();
  state.counters["coupling_rows"] = s.solves.back().coupling_rows;
  state.counters["status"] = s.success() ? 1.0 : 0.0;
}

void BM_SharingBuildSynthetic(benchmark::State& state) {
  for (auto _ : state) {
    SyntheticSharingSpec spec;
    spec.frames = static_cast<int>(state.range(0));
    SyntheticSharingProblem p = makeSyntheticSharingProblem(spec);
    benchmark::DoNotOptimize(p.problem.frames.data());
  }
}

}  // namespace

BENCHMARK(BM_SharingBuildSynthetic)->Arg(141)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_SharingGlobal)->Arg(141)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK(BM_SharingModes)->Arg(141)->Arg(701)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_SharingQuentalModes)->Arg(20)->Arg(100)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_SharingQuentalCoupledFrames)->Arg(141)->Arg(281)->Arg(701)->Unit(benchmark::kMillisecond)->Iterations(1);
