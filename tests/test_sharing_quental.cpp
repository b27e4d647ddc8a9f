// The sharing problem on the real model: the Quental et al. (2012) model along the default
// abduction (motion/abduction.hpp: 13° → 109° in 7 s, 141 frames), as `girdle solve` builds it.
// What is asserted is what docs/sharing-problem.md and validation/sharing-abduction.md claim:
// optimal at every frame with the equations met to 1e-6 and the GH stability and ST compression
// constraints held; no reserve is needed (the problem solves with the reserves removed, and
// with them they stay below 1e-3 N·m); the conoid ligament only pulls; without coupling the
// global and per-frame modes agree; different starting points reach one optimum.
#include <gtest/gtest.h>

#include <string>

#include "io/builtin_models.hpp"
#include "motion/abduction.hpp"
#include "optim/model_sharing_problem.hpp"
#include "optim/sharing_results.hpp"
#include "optim/sharing_solver.hpp"

namespace girdle {
namespace {

const ModelSharingProblem& abductionProblem() {
  static const ModelSharingProblem built = [] {
    const MusculoskeletalModel model = loadMusculoskeletalModel("quental2012");
    const Model& skel = model.skeleton();
    const motion::Motion m = motion::generateAbduction(skel, motion::AbductionOptions{});
    MotionFrames frames{m.time, m.q, m.v, m.vdot, {}};
    for (int k = 0; k < m.frames(); ++k) frames.loads.push_back(m.pointLoads(skel, k));
    return buildSharingProblem(model, frames);
  }();
  return built;
}

SolverOptions options(SharingMode mode) {
  SolverOptions o;
  o.mode = mode;
  o.ipopt.tol = 1e-10;
  return o;
}

TEST(SharingQuental, DefaultAbductionIsOptimalAndFeasibleEverywhere) {
  const SharingProblem& p = abductionProblem().problem;
  ASSERT_EQ(p.frameCount(), 141);
  ASSERT_EQ(p.muscleCount(), 37);
  ASSERT_EQ(p.multiplierCount(), 34);  // the paper's 33 and the conoid ligament
  const SharingSolution s = solveSharing(p, options(SharingMode::kGlobal));
  ASSERT_TRUE(s.success()) << toString(s.status);
  EXPECT_FALSE(s.used_fallback);
  const SharingSummary sum = summarise(p, s);
  EXPECT_LT(sum.max_equation_residual, 1e-6);
  EXPECT_GT(sum.min_gh_stability_margin, -1e-7);
  EXPECT_LE(sum.max_gh_utilisation, 1.0 + 1e-7);
  EXPECT_GT(sum.min_st_compression_N, -1e-6);
  // The energy cost has a positive slope at a = 0 and a reserve's cost is quadratic, so the
  // optimum always borrows a little reserve; at the default weight it is ~1e-6 N·m against
  // joint moments of several N·m.
  const Eigen::MatrixXd u = reserveForces(p, s);
  for (int j = 0; j < p.reserveCount(); ++j)
    EXPECT_LT(u.row(j).cwiseAbs().maxCoeff(), 1e-5) << p.reserves[j].name;  // N·m
}

TEST(SharingQuental, DefaultAbductionNeedsNoReserve) {
  // Before the conoid ligament the clavicle's spin needed 0.02 N·m of reserve near t = 1 s and
  // the problem without reserves was infeasible.
  SharingProblem p = abductionProblem().problem;
  p.reserves.clear();
  const SharingSolution s = solveSharing(p, options(SharingMode::kGlobal));
  ASSERT_TRUE(s.success()) << toString(s.status);
  EXPECT_LT(summarise(p, s).max_equation_residual, 1e-6);
}

TEST(SharingQuental, ConoidLigamentOnlyPulls) {
  const MusculoskeletalModel model = loadMusculoskeletalModel("quental2012");
  const int conoid = *model.skeleton().findConstraint("CONOID");
  const int row = model.skeleton().rowOffset(conoid);
  const SharingProblem& p = abductionProblem().problem;
  const SharingSolution s = solveSharing(p, options(SharingMode::kGlobal));
  ASSERT_TRUE(s.success());
  // λ is the tension (multibody/ligament_constraint.hpp): never negative, and carrying load.
  EXPECT_GT(s.multipliers.row(row).minCoeff(), -1e-7);
  EXPECT_GT(s.multipliers.row(row).maxCoeff(), 1.0);  // N
}

TEST(SharingQuental, GlobalWithoutCouplingEqualsPerFrame) {
  SharingProblem p = abductionProblem().problem;
  p.coupling.activation_dynamics = false;
  const SharingSolution g = solveSharing(p, options(SharingMode::kGlobal));
  const SharingSolution f = solveSharing(p, options(SharingMode::kPerFrame));
  ASSERT_TRUE(g.success());
  ASSERT_TRUE(f.success());
  EXPECT_LT((g.activations - f.activations).lpNorm<Eigen::Infinity>(), 1e-5);
  EXPECT_NEAR(g.objective, f.objective, 1e-7 * std::abs(f.objective));
}

TEST(SharingQuental, ThreeStartingPointsReachOneOptimum) {
  const SharingProblem& p = abductionProblem().problem;
  const int m = p.muscleCount(), n = p.frameCount();
  const SharingSolution high = startingPoint(Eigen::MatrixXd::Constant(m, n, 0.8));
  Eigen::MatrixXd ramp(m, n);
  for (int i = 0; i < m; ++i) ramp.row(i).setConstant((i + 1.0) / (m + 1.0));
  const SharingSolution ramped = startingPoint(ramp);
  const SharingSolution s0 = solveSharing(p, options(SharingMode::kGlobal));
  const SharingSolution s1 = solveSharing(p, options(SharingMode::kGlobal), &high);
  const SharingSolution s2 = solveSharing(p, options(SharingMode::kGlobal), &ramped);
  for (const SharingSolution* s : {&s0, &s1, &s2}) ASSERT_TRUE(s->success());
  EXPECT_NEAR(s1.objective, s0.objective, 1e-8 * std::abs(s0.objective));
  EXPECT_NEAR(s2.objective, s0.objective, 1e-8 * std::abs(s0.objective));
  EXPECT_LT((s1.activations - s0.activations).lpNorm<Eigen::Infinity>(), 1e-5);
  EXPECT_LT((s2.activations - s0.activations).lpNorm<Eigen::Infinity>(), 1e-5);
}

}  // namespace
}  // namespace girdle
