// Global and per-frame modes, coupling between frames, starting points, reserves, failure
// reporting and Ipopt's own derivative checker, on small synthetic problems.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "optim/sharing_results.hpp"
#include "optim/sharing_solver.hpp"
#include "sharing_fixtures.hpp"
#include "tests/fixtures/synthetic_problem.hpp"

using namespace girdle;

namespace {

/// The 1-DOF joint of sharing_fixtures.hpp with Σ a² (closed-form optima).
SharingProblem oneDof(const std::vector<double>& C, const std::vector<double>& r, const std::vector<double>& e,
                      double dt) {
  SharingProblem p = test::oneDofProblem(C, r, e, dt);
  p.objective.kind = ObjectiveKind::kActivationPower;
  return p;
}

SolverOptions options(SharingMode mode, double tol = 1e-10) {
  SolverOptions o;
  o.mode = mode;
  o.ipopt.tol = tol;
  return o;
}

/// Largest violation of the activation-dynamics bounds by a solution (activation units).
double couplingViolation(const SharingProblem& p, const Eigen::MatrixXd& A, int* t_act = nullptr,
                         int* t_deact = nullptr) {
  double worst = -1e300;
  for (int t = 1; t < p.frameCount(); ++t)
    for (int i = 0; i < p.muscleCount(); ++i) {
      const ActivationStep st =
          activationStep(p.muscles[i], p.frames[t].time_s - p.frames[t - 1].time_s, p.coupling.discretisation);
      const double up = (1 - st.activation) * A(i, t - 1) + st.activation * p.muscles[i].max_activation;
      const double lo = (1 - st.deactivation) * A(i, t - 1) + st.deactivation * p.muscles[i].min_activation;
      if (A(i, t) - up > worst) worst = A(i, t) - up, t_act && (*t_act = t);
      if (lo - A(i, t) > worst) worst = lo - A(i, t), t_deact && (*t_deact = t);
    }
  return worst;
}

SyntheticSharingProblem smallSynthetic(int frames, double duration_s) {
  SyntheticSharingSpec spec;
  spec.frames = frames;
  spec.duration_s = duration_s;
  return makeSyntheticSharingProblem(spec);
}

}  // namespace

TEST(SharingModes, GlobalWithoutCouplingEqualsPerFrame) {
  SyntheticSharingProblem sp = smallSynthetic(12, 7.0 * 11 / 140);
  SharingProblem& p = sp.problem;
  p.coupling.activation_dynamics = false;
  const SharingSolution g = solveSharing(p, options(SharingMode::kGlobal));
  const SharingSolution f = solveSharing(p, options(SharingMode::kPerFrame));
  ASSERT_TRUE(g.success());
  ASSERT_TRUE(f.success());
  EXPECT_EQ(g.solves.size(), 1u);
  EXPECT_EQ(f.solves.size(), 12u);
  EXPECT_LT((g.activations - f.activations).lpNorm<Eigen::Infinity>(), 1e-5);
  EXPECT_LT((g.multipliers - f.multipliers).lpNorm<Eigen::Infinity>() / g.multipliers.lpNorm<Eigen::Infinity>(), 1e-5);
  EXPECT_NEAR(g.objective, f.objective, 1e-8 * std::abs(g.objective));
  // Every frame meets its equations, the GH polygon and the ST compression.
  const SharingSummary sum = summarise(p, g);
  EXPECT_LT(sum.max_equation_residual, 1e-6);
  EXPECT_GE(sum.min_gh_stability_margin, -1e-9);
  EXPECT_GE(sum.min_st_compression_N, -1e-6);
  EXPECT_EQ(g.variables, 12 * (37 + 33));
  EXPECT_EQ(g.equality_constraints, 12 * 42);
  EXPECT_EQ(g.inequality_constraints, 12 * 9);
}

TEST(SharingModes, FullAndReducedFormulationsAgree) {
  SyntheticSharingProblem sp = smallSynthetic(6, 0.06);
  sp.problem.coupling.discretisation = ActivationDiscretisation::kExponential;
  SolverOptions full = options(SharingMode::kGlobal), reduced = full;
  full.formulation = SharingFormulation::kFull;
  reduced.formulation = SharingFormulation::kReduced;
  const SharingSolution a = solveSharing(sp.problem, full), b = solveSharing(sp.problem, reduced);
  ASSERT_TRUE(a.success());
  ASSERT_TRUE(b.success());
  EXPECT_EQ(a.solves[0].formulation, SharingFormulation::kFull);
  EXPECT_EQ(b.solves[0].formulation, SharingFormulation::kReduced);
  EXPECT_LT(a.solves[0].variables, 0 + 6 * 71);
  EXPECT_EQ(b.solves[0].variables, 6 * 37);
  EXPECT_EQ(b.solves[0].equality_constraints, 6 * (42 - 33));
  EXPECT_LT((a.activations - b.activations).lpNorm<Eigen::Infinity>(), 1e-5);
  EXPECT_LT((a.multipliers - b.multipliers).lpNorm<Eigen::Infinity>() / a.multipliers.lpNorm<Eigen::Infinity>(), 1e-5);
  EXPECT_NEAR(a.objective, b.objective, 1e-8 * a.objective);
  // Auto picks the reduced one (full row rank), the full one with a multiplier regularisation.
  EXPECT_EQ(solveSharing(sp.problem, options(SharingMode::kGlobal)).solves[0].formulation,
            SharingFormulation::kReduced);
  sp.problem.objective.multiplier_regularisation = 1e-9;
  const SharingSolution c = solveSharing(sp.problem, options(SharingMode::kGlobal));
  EXPECT_EQ(c.solves[0].formulation, SharingFormulation::kFull);
  EXPECT_FALSE(c.solves[0].formulation_note.empty());
}

TEST(SharingModes, SchurAndMumpsLinearSolversGiveTheSameOptimum) {
  // Coupled (exponential activation dynamics, active at Δt = 10 ms), GH and ST rows on.
  SyntheticSharingProblem sp = smallSynthetic(15, 0.14);
  sp.problem.coupling.discretisation = ActivationDiscretisation::kExponential;
  for (const SharingMode mode : {SharingMode::kGlobal, SharingMode::kPerFrame}) {
    SolverOptions schur = options(mode), mumps = schur;
    schur.ipopt.linear_solver = "schur";
    mumps.ipopt.linear_solver = "mumps";
    const SharingSolution a = solveSharing(sp.problem, schur), b = solveSharing(sp.problem, mumps);
    ASSERT_TRUE(a.success()) << toString(mode);
    ASSERT_TRUE(b.success()) << toString(mode);
    EXPECT_EQ(a.solves[0].linear_solver, "schur");
    EXPECT_TRUE(a.solves[0].linear_solver_note.empty()) << a.solves[0].linear_solver_note;
    EXPECT_EQ(b.solves[0].linear_solver, "mumps");
    EXPECT_NEAR(a.objective, b.objective, 1e-9 * std::abs(b.objective)) << toString(mode);
    EXPECT_LT((a.activations - b.activations).lpNorm<Eigen::Infinity>(), 1e-6) << toString(mode);
    EXPECT_LT((a.multipliers - b.multipliers).lpNorm<Eigen::Infinity>() / b.multipliers.lpNorm<Eigen::Infinity>(),
              1e-6);
  }
  // "auto" (the default) takes it for the reduced formulation.
  EXPECT_EQ(solveSharing(sp.problem, options(SharingMode::kGlobal)).solves[0].linear_solver, "schur");
}

TEST(SharingModes, SchurFallsBackToMumpsWhereItDoesNotApply) {
  // The full formulation has free multipliers without curvature: no diagonal primal block.
  SyntheticSharingProblem sp = smallSynthetic(4, 0.03);
  SolverOptions o = options(SharingMode::kGlobal);
  o.formulation = SharingFormulation::kFull;
  EXPECT_EQ(solveSharing(sp.problem, o).solves[0].linear_solver, "mumps");  // auto knows
  o.ipopt.linear_solver = "schur";                                          // forced
  const SharingSolution s = solveSharing(sp.problem, o);
  ASSERT_TRUE(s.success());
  EXPECT_EQ(s.solves[0].linear_solver, "mumps");
  EXPECT_NE(s.solves[0].linear_solver_note.find("schur does not apply"), std::string::npos)
      << s.solves[0].linear_solver_note;
  SolverOptions m = options(SharingMode::kGlobal);
  m.formulation = SharingFormulation::kFull;
  m.ipopt.linear_solver = "mumps";
  EXPECT_NEAR(s.objective, solveSharing(sp.problem, m).objective, 1e-9 * std::abs(s.objective));
}

TEST(SharingModes, ThreeStartingPointsGiveTheSameOptimum) {
  // Coupled (exponential activation dynamics, Δt = 10 ms, active here), GH and ST on.
  SyntheticSharingProblem sp = smallSynthetic(15, 0.14);
  SharingProblem& p = sp.problem;
  p.coupling.discretisation = ActivationDiscretisation::kExponential;
  const int m = p.muscleCount(), k = p.multiplierCount(), n = p.frameCount();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0), big(-500.0, 500.0);
  Eigen::MatrixXd A_random(m, n), L_random(k, n);
  for (int t = 0; t < n; ++t) {
    for (int i = 0; i < m; ++i) A_random(i, t) = unit(rng);
    for (int j = 0; j < k; ++j) L_random(j, t) = big(rng);
  }
  const SharingSolution start_high = startingPoint(Eigen::MatrixXd::Constant(m, n, 0.9));
  const SharingSolution start_random = startingPoint(A_random, L_random);
  for (const SharingFormulation form : {SharingFormulation::kReduced, SharingFormulation::kFull}) {
    SolverOptions o = options(SharingMode::kGlobal, 1e-11);
    o.formulation = form;
    const SharingSolution s0 = solveSharing(p, o);
    const SharingSolution s1 = solveSharing(p, o, &start_high);
    const SharingSolution s2 = solveSharing(p, o, &start_random);
    for (const SharingSolution* s : {&s0, &s1, &s2}) ASSERT_TRUE(s->success()) << toString(form);
    EXPECT_NEAR(s1.objective, s0.objective, 1e-8 * std::abs(s0.objective)) << toString(form);
    EXPECT_NEAR(s2.objective, s0.objective, 1e-8 * std::abs(s0.objective)) << toString(form);
    EXPECT_LT((s1.activations - s0.activations).lpNorm<Eigen::Infinity>(), 1e-5) << toString(form);
    EXPECT_LT((s2.activations - s0.activations).lpNorm<Eigen::Infinity>(), 1e-5) << toString(form);
    EXPECT_LT(couplingViolation(p, s0.activations), 1e-8);
  }
  // The coupling is active here: the uncoupled optimum is cheaper and violates it.
  SharingProblem free = p;
  free.coupling.activation_dynamics = false;
  const SharingSolution u = solveSharing(free, options(SharingMode::kGlobal));
  const SharingSolution c = solveSharing(p, options(SharingMode::kGlobal));
  ASSERT_TRUE(u.success());
  EXPECT_LT(u.objective, c.objective);
  EXPECT_GT(couplingViolation(p, u.activations), 1e-3);
}

TEST(SharingModes, ActivationDynamicsBoundsActiveAtAStepChange) {
  // Agonists A (b = 50) and B (b = 10), antagonist Z (b = −50); the demanded moment steps
  // from 2 to 20 N·m at frame 8 and back to 2 at frame 14. Δt = 5 ms: α = 1/3, β' = 0.1.
  std::vector<double> e(22, -2.0);
  for (int t = 8; t < 14; ++t) e[t] = -20.0;
  SharingProblem p = oneDof({1000, 200, 1000}, {0.05, 0.05, -0.05}, e, 0.005);
  // Uncoupled: a_A = τ·50/2600 jumps 0.038 → 0.385, more than the 0.32 one step allows,
  // and drops back at once, where only 10 % may go per step.
  SharingProblem free = p;
  free.coupling.activation_dynamics = false;
  const SharingSolution u = solveSharing(free, options(SharingMode::kGlobal));
  ASSERT_TRUE(u.success());
  EXPECT_NEAR(u.activations(0, 8), 20.0 * 50 / 2600, 1e-7);
  EXPECT_GT(couplingViolation(p, u.activations), 0.1);

  // Global mode (coupling on by default there).
  const SharingSolution g = solveSharing(p, options(SharingMode::kGlobal));
  ASSERT_TRUE(g.success());
  EXPECT_GT(g.solves[0].coupling_rows, 0);
  EXPECT_LT(couplingViolation(p, g.activations), 1e-8);
  const ActivationStep st = activationStep(p.muscles[0], 0.005, p.coupling.discretisation);
  EXPECT_NEAR(st.activation, 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(st.deactivation, 0.1, 1e-15);
  // The rise of A at the step is rate-limited (its bound is active) …
  EXPECT_NEAR(g.activations(0, 8), (1 - st.activation) * g.activations(0, 7) + st.activation, 1e-7);
  // … and so is its fall after it: A decays at the maximum rate while Z takes the excess.
  EXPECT_NEAR(g.activations(0, 14), 0.9 * g.activations(0, 13), 1e-7);
  EXPECT_GT(g.activations(0, 14), 5 * u.activations(0, 14));
  EXPECT_GT(g.activations(2, 14), 0.1);  // co-contraction of the antagonist
  EXPECT_GT(g.objective, u.objective);
  for (const FrameResult& fr : g.frames) EXPECT_LT(fr.max_coupling_violation, 1e-8);

  // The active-set strategy finds the same optimum.
  SolverOptions as = options(SharingMode::kGlobal);
  as.coupling_strategy = CouplingStrategy::kActiveSet;
  const SharingSolution a = solveSharing(p, as);
  ASSERT_TRUE(a.success());
  EXPECT_GT(a.solves.size(), 1u);
  EXPECT_LT((a.activations - g.activations).lpNorm<Eigen::Infinity>(), 1e-6);
  EXPECT_NEAR(a.objective, g.objective, 1e-8 * g.objective);

  // Per-frame mode with coupling: each frame bounded by the solved previous one. Feasible
  // for the coupled problem, so no better than the global optimum.
  SharingProblem seq = p;
  seq.coupling.activation_dynamics = true;
  const SharingSolution f = solveSharing(seq, options(SharingMode::kPerFrame));
  ASSERT_TRUE(f.success());
  EXPECT_LT(couplingViolation(p, f.activations), 1e-8);
  EXPECT_GE(f.objective, g.objective - 1e-9 * g.objective);
  // Per-frame mode's default is no coupling: it reproduces the uncoupled optimum.
  const SharingSolution f0 = solveSharing(p, options(SharingMode::kPerFrame));
  EXPECT_LT((f0.activations - u.activations).lpNorm<Eigen::Infinity>(), 1e-6);
}

TEST(SharingModes, ForwardEulerBoundsAreLeftOutWhenTheStepExceedsTheTimeConstant) {
  // Δt = 50 ms ≥ τ_act = 15 ms and = τ_deact = 50 ms: the Euler bounds are implied by
  // 0 ≤ a ≤ 1, so the NLP carries no coupling rows; the exponential ones remain.
  SharingProblem p = oneDof({1000, 200, 1000}, {0.05, 0.05, -0.05}, {-2, -20, -2}, 0.05);
  const SharingSolution euler = solveSharing(p, options(SharingMode::kGlobal));
  ASSERT_TRUE(euler.success());
  EXPECT_EQ(euler.solves[0].coupling_rows, 0);
  p.coupling.discretisation = ActivationDiscretisation::kExponential;
  const SharingSolution ex = solveSharing(p, options(SharingMode::kGlobal));
  ASSERT_TRUE(ex.success()) << toString(ex.status);
  EXPECT_EQ(ex.solves[0].coupling_rows, 2 * 3 * 2);  // 2 intervals × 3 muscles × 2 rows
  EXPECT_LT(couplingViolation(p, ex.activations), 1e-8);
}

TEST(SharingModes, SmoothnessPenaltyCouplesFramesAndPerFrameFollowsIt) {
  // Σ a³: its optimum splits each moment as a_i ∝ √b_i, while the smallest activation change
  // for a change of moment is ∝ b_i; under Σ a² both are ∝ b_i and smoothing would change nothing.
  SharingProblem p = oneDof({1000, 200}, {0.05, 0.05}, {-2, -20, -2, -20}, 0.01);
  p.objective.exponent = 3.0;
  p.coupling.activation_dynamics = false;
  const SharingSolution plain = solveSharing(p, options(SharingMode::kGlobal));
  p.coupling.smoothness_weight = 0.05;
  const SharingSolution smooth = solveSharing(p, options(SharingMode::kGlobal));
  ASSERT_TRUE(plain.success());
  ASSERT_TRUE(smooth.success());
  auto roughness = [](const Eigen::MatrixXd& A) {
    return (A.rightCols(A.cols() - 1) - A.leftCols(A.cols() - 1)).squaredNorm();
  };
  EXPECT_LT(roughness(smooth.activations), 0.99 * roughness(plain.activations));
  double total = 0;
  for (int t = 0; t < p.frameCount(); ++t) total += frameObjective(p, smooth, t);
  EXPECT_NEAR(total, smooth.objective, 1e-9 * smooth.objective);
}

TEST(SharingModes, ReservesPickUpAnInfeasibleFrameAndAreReported) {
  // The muscles can produce at most 50 + 10 = 60 N·m; frame 1 asks for 90.
  SharingProblem p = oneDof({1000, 200}, {0.05, 0.05}, {-30, -90, -30}, 0.01);
  p.coupling.activation_dynamics = false;
  addCoordinateReserves(p, 1.0, 1e6);
  ASSERT_EQ(p.reserves.size(), 1u);
  EXPECT_EQ(p.reserves[0].name, "elbow_reserve");
  for (const SharingMode mode : {SharingMode::kGlobal, SharingMode::kPerFrame}) {
    const SharingSolution s = solveSharing(p, options(mode));
    ASSERT_TRUE(s.success()) << toString(mode);
    const Eigen::MatrixXd R = reserveForces(p, s);
    EXPECT_NEAR(R(0, 1), 30.0, 1e-4) << toString(mode);  // the 30 N·m the muscles lack
    EXPECT_LT(std::abs(R(0, 0)), 1e-4);
    EXPECT_LT(std::abs(R(0, 2)), 1e-4);
    EXPECT_NEAR(s.activations(0, 1), 1.0, 1e-6);  // both muscles at their upper bound
    EXPECT_NEAR(s.activations(1, 1), 1.0, 1e-6);
    EXPECT_NEAR(s.frames[1].max_reserve, 30.0, 1e-4);
    EXPECT_NEAR(summarise(p, s).max_reserve, 30.0, 1e-4);
  }
}

TEST(SharingModes, InfeasibleFrameIsReportedAndTheOthersKept) {
  SharingProblem p = oneDof({1000, 200}, {0.05, 0.05}, {-30, -90, -30}, 0.01);
  p.coupling.activation_dynamics = false;
  const double a_ok[2] = {30.0 * 50 / 2600, 30.0 * 10 / 2600};  // Σa² closed form at 30 N·m

  const SharingSolution f = solveSharing(p, options(SharingMode::kPerFrame));
  EXPECT_FALSE(f.success());
  EXPECT_EQ(f.status, SolveStatus::kInfeasible);
  EXPECT_EQ(f.frames[1].status, SolveStatus::kInfeasible);
  EXPECT_TRUE(f.solves[1].retried_without_mehrotra);
  for (const int t : {0, 2}) {
    EXPECT_EQ(f.frames[t].status, SolveStatus::kOptimal) << t;
    EXPECT_TRUE(f.frames[t].within_tolerance);
    EXPECT_NEAR(f.activations(0, t), a_ok[0], 1e-7);
    EXPECT_NEAR(f.activations(1, t), a_ok[1], 1e-7);
  }
  const FrameDiagnostics& d = f.frames[1].diagnostics;
  ASSERT_FALSE(d.largest_residuals.empty());
  EXPECT_EQ(d.largest_residuals[0].label, "elbow");
  EXPECT_NEAR(std::abs(d.largest_residuals[0].residual), 30.0, 1e-3);  // what the muscles lack
  EXPECT_EQ(d.muscles_at_upper, (std::vector<int>{0, 1}));
  EXPECT_FALSE(f.frames[1].within_tolerance);

  // Global mode: one NLP, infeasible as a whole; the per-frame fallback locates the frame
  // and keeps the others, and the overall status stays the failure.
  const SharingSolution g = solveSharing(p, options(SharingMode::kGlobal));
  EXPECT_FALSE(g.success());
  EXPECT_EQ(g.status, SolveStatus::kInfeasible);
  EXPECT_TRUE(g.used_fallback);
  EXPECT_EQ(g.frames[1].status, SolveStatus::kInfeasible);
  EXPECT_EQ(g.frames[0].status, SolveStatus::kOptimal);
  EXPECT_TRUE(g.frames[0].from_fallback);
  EXPECT_NEAR(g.activations(0, 2), a_ok[0], 1e-7);

  // An iteration limit is not a success either.
  SharingProblem ok = oneDof({1000, 200}, {0.05, 0.05}, {-30, -30}, 0.01);
  SolverOptions o = options(SharingMode::kGlobal);
  o.ipopt.max_iter = 1;
  o.ipopt.retry_without_mehrotra = false;
  o.per_frame_fallback = false;
  const SharingSolution l = solveSharing(ok, o);
  EXPECT_EQ(l.status, SolveStatus::kIterationLimit);
  EXPECT_FALSE(l.success());
  EXPECT_EQ(l.solves[0].message, "Maximum_Iterations_Exceeded");
}

TEST(SharingModes, IpoptDerivativeCheckerFindsNoErrors) {
  // Non-quadratic objective (Σa³), smoothness, activation dynamics, reserves, GH and ST
  // constraints, multiplier regularisation (full formulation) …
  SyntheticSharingProblem sp = smallSynthetic(2, 0.01);
  SharingProblem& p = sp.problem;
  p.objective.kind = ObjectiveKind::kActivationPower;
  p.objective.exponent = 3.0;
  p.objective.multiplier_regularisation = 1e-6;
  p.coupling.smoothness_weight = 0.01;
  addCoordinateReserves(p, 1.0, 10.0, {0, 7, 41});
  for (const SharingFormulation form : {SharingFormulation::kFull, SharingFormulation::kReduced}) {
    if (form == SharingFormulation::kReduced) {
      // … and the energy and stress objectives in the reduced formulation.
      p.objective.multiplier_regularisation = 0.0;
      p.objective.kind = ObjectiveKind::kStressPower;
      p.objective.exponent = 2.5;
    }
    SolverOptions o = options(SharingMode::kGlobal, 1e-8);
    o.formulation = form;
    o.ipopt.derivative_test = "second-order";
    o.ipopt.capture_log = true;
    o.ipopt.max_iter = 3;
    o.per_frame_fallback = false;
    o.ipopt.retry_without_mehrotra = false;
    const SharingSolution s = solveSharing(p, o);
    const std::string& log = s.solves[0].log;
    EXPECT_NE(log.find("Starting derivative checker"), std::string::npos) << toString(form);
    EXPECT_NE(log.find("No errors detected by derivative checker"), std::string::npos) << toString(form) << "\n"
                                                                                       << log.substr(0, 3000);
    EXPECT_EQ(log.find("Derivative Checker detected"), std::string::npos);
  }
}

TEST(SharingModes, InvalidProblemsAreRejectedNamingTheField) {
  SharingProblem p = oneDof({1000, 200}, {0.05, 0.05}, {-2, -2}, 0.01);
  SharingProblem bad = p;
  bad.frames[1].passive_tendon_force.resize(3);
  try {
    solveSharing(bad);
    FAIL() << "expected SharingProblemError";
  } catch (const SharingProblemError& e) {
    EXPECT_NE(std::string(e.what()).find("frame 1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("passive_tendon_force"), std::string::npos);
  }
  bad = p;
  bad.frames[1].time_s = bad.frames[0].time_s;
  EXPECT_THROW(solveSharing(bad), SharingProblemError);
  bad = p;
  bad.frames[0].active_tendon_coefficient[1] = -1.0;
  EXPECT_THROW(solveSharing(bad), SharingProblemError);
  bad = p;
  bad.objective.exponent = 0.5;
  EXPECT_THROW(solveSharing(bad), SharingProblemError);
  bad = p;
  bad.objective.kind = ObjectiveKind::kEnergy;
  bad.muscles[0].volume = 0.0;
  EXPECT_THROW(solveSharing(bad), SharingProblemError);
  SolverOptions o;
  o.ipopt.extra = {{"no_such_option", "1"}};
  EXPECT_THROW(solveSharing(p, o), std::runtime_error);
  o.ipopt.extra = {{"linear_solver", "mumps"}};  // IpoptSettings::linear_solver's job
  EXPECT_THROW(solveSharing(p, o), std::runtime_error);
  o.ipopt.extra.clear();
  o.ipopt.linear_solver = "ma57";
  EXPECT_THROW(solveSharing(p, o), std::invalid_argument);
}

TEST(SharingModes, ProgressIsReportedPerIterationAndPerFrame) {
  SharingProblem p = oneDof({1000, 200}, {0.05, 0.05}, {-2, -20, -2}, 0.01);
  p.coupling.activation_dynamics = false;
  for (const SharingMode mode : {SharingMode::kGlobal, SharingMode::kPerFrame}) {
    std::vector<SolveProgress> seen;
    SolverOptions o = options(mode);
    o.progress = [&seen](const SolveProgress& r) { seen.push_back(r); };
    const SharingSolution s = solveSharing(p, o);
    ASSERT_TRUE(s.success());
    ASSERT_FALSE(seen.empty());
    for (std::size_t i = 1; i < seen.size(); ++i) EXPECT_GE(seen[i].elapsed_s, seen[i - 1].elapsed_s);
    if (mode == SharingMode::kPerFrame) {
      ASSERT_EQ(seen.size(), 3u);  // one report per frame
      for (int t = 0; t < 3; ++t) EXPECT_EQ(seen[t].frames_done, t + 1);
    } else {
      EXPECT_EQ(seen.back().iteration, s.iterations());  // one report per iteration, from 0
      EXPECT_EQ(static_cast<int>(seen.size()), s.iterations() + 1);
    }
  }
}
