// The cause of an infeasible frame (optim/infeasibility.hpp): each requirement made impossible
// in one frame of the synthetic shoulder problem is named as that frame's cause, and the other
// frames are not diagnosed. (The synthetic problem has no reserves: its reserves would be
// forces on every coordinate, which the model's moment reserves are not.)

#include <gtest/gtest.h>

#include "optim/infeasibility.hpp"
#include "sharing_fixtures.hpp"
#include "tests/fixtures/synthetic_problem.hpp"

using namespace girdle;

namespace {

SyntheticSharingProblem shoulder() {
  SyntheticSharingSpec spec;
  spec.frames = 4;
  spec.duration_s = 0.15;
  SyntheticSharingProblem sp = makeSyntheticSharingProblem(spec);
  sp.problem.coupling.activation_dynamics = false;
  return sp;
}

SolverOptions perFrame() {
  SolverOptions o;
  o.mode = SharingMode::kPerFrame;
  return o;
}

std::vector<FrameInfeasibility> diagnosed(const SharingProblem& p) {
  const SharingSolution s = solveSharing(p, perFrame());
  EXPECT_EQ(s.frames[2].status, SolveStatus::kInfeasible);
  for (int t : {0, 1, 3}) EXPECT_EQ(s.frames[t].status, SolveStatus::kOptimal) << t;
  return diagnoseInfeasibleFrames(p, s);
}

}  // namespace

TEST(Infeasibility, AnImpossibleGlenohumeralRowIsNamed) {
  SyntheticSharingProblem sp = shoulder();
  // The GH multiplier's first component (N) below −1e6 as a GH row: no muscles can do that.
  const int col = sp.problem.muscleCount() + sp.gh_multiplier_offset;
  const int cols[] = {col};
  const double vals[] = {1.0};
  sp.problem.frames[2].inequalities.addRow(cols, vals, -1e6, InequalityKind::kGlenohumeralStability, "impossible");
  const auto d = diagnosed(sp.problem);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].frame, 2);
  EXPECT_EQ(d[0].cause, InfeasibilityCause::kGlenohumeralStability);
}

TEST(Infeasibility, AnImpossibleScapulothoracicCompressionIsNamed) {
  SyntheticSharingProblem sp = shoulder();
  SharingFrame& f = sp.problem.frames[2];
  ASSERT_FALSE(f.scapulothoracic.empty());
  const int row = f.scapulothoracic.front().multiplier_row;
  f.multiplier_upper[row] = -1e6;  // a compression of 1e6 units of λ, far beyond the muscles
  f.multiplier_lower[row] = -2e6;
  const auto d = diagnosed(sp.problem);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].cause, InfeasibilityCause::kScapulothoracicCompression);
}

TEST(Infeasibility, AFrameTheMusclesCannotBalanceIsUnbalanced) {
  // The 1-DOF joint's muscles give at most 60 N·m; frame 2 asks for 900, and no reserve.
  SharingProblem p = test::oneDofProblem({1000, 200}, {0.05, 0.05}, {-30, -30, -900, -30}, 0.01);
  p.coupling.activation_dynamics = false;
  const auto d = diagnosed(p);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].cause, InfeasibilityCause::kUnbalanced);
  EXPECT_STREQ(toString(d[0].cause), "unbalanced");
}
