// Reserves as a last resort: per-frame reserve bounds, and the lexicographic refinement of a
// weighted solve that Ipopt can only bring to its acceptable level (SolverOptions::refine_reserves).

#include <gtest/gtest.h>

#include <cmath>

#include "motion/abduction.hpp"
#include "optim/sharing_analysis.hpp"
#include "optim/sharing_results.hpp"
#include "optim/sharing_solver.hpp"
#include "sharing_fixtures.hpp"
#include "variants/apply_variant.hpp"

using namespace girdle;
using namespace girdle::variants;

namespace {

/// The muscles of the 1-DOF joint give at most 60 N·m; frame 1 asks for 90 (Σ a²).
SharingProblem shortOfStrength() {
  SharingProblem p = test::oneDofProblem({1000, 200}, {0.05, 0.05}, {-30, -90, -30}, 0.01);
  p.objective.kind = ObjectiveKind::kActivationPower;
  p.coupling.activation_dynamics = false;
  addCoordinateReserves(p, 1.0, 1e6);
  return p;
}

/// The muscles' part of the objective: the whole less the reserves' w u².
double muscleCost(const SharingProblem& p, const SharingSolution& s) {
  double reserves = 0.0;
  for (int j = 0; j < p.reserveCount(); ++j) reserves += p.reserves[j].weight * s.reserves.row(j).squaredNorm();
  return s.objective - reserves;
}

}  // namespace

TEST(ReserveBounds, AFrameBoundHoldsTheReserveWhereTheMusclesWouldNotNeedIt) {
  SharingProblem p = shortOfStrength();
  p.frames[0].reserve_lower = Eigen::VectorXd::Constant(1, 5.0);  // frame 0: at least 5 N·m of reserve
  p.frames[0].reserve_upper = Eigen::VectorXd::Constant(1, 1e3);
  for (const SharingMode mode : {SharingMode::kGlobal, SharingMode::kPerFrame}) {
    SolverOptions o;
    o.mode = mode;
    const SharingSolution s = solveSharing(p, o);
    ASSERT_TRUE(s.success()) << toString(mode);
    const Eigen::MatrixXd R = reserveForces(p, s);
    EXPECT_NEAR(R(0, 0), 5.0, 1e-6) << toString(mode);  // on its bound: the muscles carry 25 N·m
    EXPECT_NEAR(R(0, 1), 30.0, 1e-4) << toString(mode);
    EXPECT_LT(summarise(p, s).max_equation_residual, 1e-8);
  }
}

TEST(ReserveBounds, WrongSizesAndCrossedBoundsAreRefusedByFrame) {
  SharingProblem p = shortOfStrength();
  p.frames[2].reserve_lower = Eigen::VectorXd::Zero(2);
  try {
    validate(p);
    FAIL() << "a reserve bound of the wrong size passed";
  } catch (const SharingProblemError& e) {
    EXPECT_NE(std::string(e.what()).find("reserve_lower"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("2"), std::string::npos) << e.what();
  }
  p.frames[2].reserve_lower = Eigen::VectorXd::Constant(1, 3.0);
  p.frames[2].reserve_upper = Eigen::VectorXd::Constant(1, 2.0);
  EXPECT_THROW(validate(p), SharingProblemError);
}

TEST(ReserveRefinement, NotTriedWhereTheWeightedSolveIsOptimal) {
  const SharingProblem p = shortOfStrength();
  const SharingSolution s = solveSharing(p);
  ASSERT_TRUE(s.success());
  EXPECT_EQ(s.reserve_refinement, ReserveRefinement::kNotNeeded);
  EXPECT_EQ(s.solves.size(), 1u);
}

// A population subject of seed 002 (acromiohumeral interval 0.6 mm, small head, little
// scapular rotation) whose muscles cannot hold the arm at the top of the abduction: reserves of
// about half a N·m. The weighted solve stops at Ipopt's acceptable level; the lexicographic one
// is optimal, keeps the reserves to the band, and costs the muscles no more.
TEST(ReserveRefinement, AnAcceptableWeightedSolveWithReservesBecomesOptimal) {
  VariantSpec spec;
  for (const char* kv : {"height_m=1.5726", "rhythm_scale=0.1428", "head_radius_mm=24.99", "ahi_mm=0.6024"})
    setVariantAssignment(spec, kv);
  const VariantModel v = applyVariant("quental2012", spec);
  motion::AbductionOptions mo;
  applyToAbduction(spec, mo);
  const motion::Motion m = motion::generateAbduction(v.model.skeleton(), mo);
  AnalysisOptions ao;
  applyToAnalysis(v, ao);
  ao.body_mass_kg = 79.0;
  ao.refine_reserves = false;
  const SharingAnalysis weighted = analyseSharing(v.model, m, ao);
  ao.refine_reserves = true;
  const SharingAnalysis lex = analyseSharing(v.model, m, ao);

  ASSERT_EQ(weighted.solution.status, SolveStatus::kAcceptable);
  ASSERT_GT(weighted.summary.max_reserve, 0.1);
  EXPECT_EQ(weighted.solution.reserve_refinement, ReserveRefinement::kNotNeeded);
  ASSERT_TRUE(lex.solution.success());
  EXPECT_EQ(lex.solution.reserve_refinement, ReserveRefinement::kAdopted);
  EXPECT_EQ(lex.solution.solves.size(), weighted.solution.solves.size() + 1);  // both solves recorded
  EXPECT_LT(lex.summary.max_equation_residual, 1e-8);

  const double slack = SolverOptions{}.reserve_refinement_slack;
  EXPECT_LE((lex.reserves - weighted.reserves).cwiseAbs().maxCoeff(), slack * (1.0 + 1e-9));
  // The weighted point is feasible for the refinement, so its muscles cost no less; and the
  // refined objective, at the posed weights, is the weighted one to the reserves' band.
  EXPECT_LE(muscleCost(lex.problem, lex.solution), muscleCost(weighted.problem, weighted.solution) * (1.0 + 1e-6));
  double frames_objective = 0.0;
  for (const FrameResult& f : lex.solution.frames) frames_objective += f.objective;
  EXPECT_NEAR(frames_objective, lex.solution.objective, 1e-9 * lex.solution.objective);
  EXPECT_NEAR(lex.solution.objective, weighted.solution.objective, 1e-4 * weighted.solution.objective);
}
