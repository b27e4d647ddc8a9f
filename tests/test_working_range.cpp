// The working-range rule of the muscle parameters (muscles/working_range.hpp) and the elbow
// calibration of the built-in model it was applied with (motion/elbow_range.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "io/builtin_models.hpp"
#include "motion/abduction.hpp"
#include "motion/elbow_range.hpp"
#include "multibody/assembly.hpp"
#include "muscles/musculoskeletal_model.hpp"
#include "muscles/working_range.hpp"

using namespace girdle;

namespace {
MuscleParameters params(double L0, double LTs, double alpha = 0.0) {
  MuscleParameters p;
  p.name = "m";
  p.optimal_fibre_length = L0;
  p.tendon_slack_length = LTs;
  p.pennation_at_optimal = alpha;
  p.volume = 1e-4;
  return p;
}
}  // namespace

TEST(WorkingRange, InsideTheWindowNothingChanges) {
  MuscleParameters p = params(0.10, 0.05);
  const WorkingRangeChange c = applyWorkingRange(p, 0.12, 0.155);  // l~ 0.7 to 1.05
  EXPECT_FALSE(c.changed);
  EXPECT_NEAR(c.lo_before, 0.7, 1e-12);
  EXPECT_NEAR(c.hi_before, 1.05, 1e-12);
  EXPECT_EQ(p.optimal_fibre_length, 0.10);
}

TEST(WorkingRange, TendonShiftPutsTheViolatedEndOnItsBound) {
  MuscleParameters p = params(0.10, 0.05);
  const WorkingRangeChange c = applyWorkingRange(p, 0.13, 0.17);  // l~ 0.8 to 1.2: too long
  EXPECT_TRUE(c.changed);
  EXPECT_EQ(c.steps, 0);
  EXPECT_DOUBLE_EQ(p.optimal_fibre_length, 0.10);
  EXPECT_NEAR(p.tendon_slack_length, 0.17 - 0.11, 1e-12);
  EXPECT_NEAR(c.hi_after, 1.1, 1e-12);
  EXPECT_NEAR(c.lo_after, 0.7, 1e-12);
  EXPECT_NEAR(rigidTendonFibreLength(0.17, p.optimal_fibre_length, p.tendon_slack_length, 0.0), 1.1, 1e-12);
}

TEST(WorkingRange, AWideRangeLengthensTheFibresInTwoPercentSteps) {
  MuscleParameters p = params(0.10, 0.05, 0.2);
  const double V = p.volume;
  const WorkingRangeChange c = applyWorkingRange(p, 0.11, 0.18);  // 0.07 m of travel over 0.1 m fibres
  EXPECT_TRUE(c.reached);
  EXPECT_FALSE(c.upper_only);
  EXPECT_GT(c.steps, 0);
  EXPECT_GE(c.lo_after, 0.65 - 1e-9);
  EXPECT_LE(c.hi_after, 1.1 + 1e-9);
  EXPECT_NEAR(p.optimal_fibre_length, 0.10 * std::pow(1.02, c.steps), 1e-12);
  EXPECT_NEAR(p.volume / V, p.optimal_fibre_length / 0.10, 1e-12);  // V = PCSA L0, PCSA kept
}

TEST(WorkingRange, ARangeWiderThanTheWindowKeepsOnlyTheUpperBound) {
  // Path lengths 0.05 to 0.15 m: a ratio of 3, more than the window's 1.1/0.65 can hold even
  // with no tendon. Only the long end is limited; the muscle keeps its fibre length.
  MuscleParameters p = params(0.08, 0.04);
  const WorkingRangeChange c = applyWorkingRange(p, 0.05, 0.15);
  EXPECT_FALSE(c.reached);
  EXPECT_TRUE(c.upper_only);
  EXPECT_DOUBLE_EQ(p.optimal_fibre_length, 0.08);
  EXPECT_NEAR(c.hi_after, 1.1, 1e-12);
  EXPECT_NEAR(p.tendon_slack_length, 0.15 - 1.1 * 0.08, 1e-12);
}

// The built-in model's elbow muscles were calibrated over the elbow range: over it (and the
// default abduction) every segment's l~ stays within [0.65, 1.1] (tolerance 1e-3: the file's
// printed digits).
TEST(WorkingRange, BuiltInModelElbowMusclesWorkOverTheElbowRange) {
  const MusculoskeletalModel mm = loadMusculoskeletalModel("quental2012");
  const Model& sk = mm.skeleton();
  Workspace ws(sk);
  std::vector<PathState> states;
  std::vector<double> lo(static_cast<std::size_t>(mm.segmentCount()), 1e9), hi(lo.size(), 0.0);
  const motion::Motion abduction = motion::generateAbduction(sk, motion::AbductionOptions{});
  for (const motion::Motion& m : {abduction, motion::elbowRangeMotion(sk, abduction.q.col(0))})
    for (int k = 0; k < m.frames(); ++k) {
      ASSERT_TRUE(motion::isConsistent(m.status[static_cast<std::size_t>(k)]));
      setPositions(sk, ws, m.q.col(k));
      evaluateMusclePaths(mm, ws.frames, states);
      for (int i = 0; i < mm.segmentCount(); ++i) {
        const MuscleParameters& p = mm.segment(i).parameters;
        const double l = rigidTendonFibreLength(states[static_cast<std::size_t>(i)].length, p.optimal_fibre_length,
                                                p.tendon_slack_length, p.pennation_at_optimal);
        lo[static_cast<std::size_t>(i)] = std::min(lo[static_cast<std::size_t>(i)], l);
        hi[static_cast<std::size_t>(i)] = std::max(hi[static_cast<std::size_t>(i)], l);
      }
    }
  for (int i = 0; i < mm.segmentCount(); ++i) {
    const std::string& n = mm.segment(i).name;
    EXPECT_GE(lo[static_cast<std::size_t>(i)], 0.65 - 1e-3) << n;
    EXPECT_LE(hi[static_cast<std::size_t>(i)], 1.1 + 1e-3) << n;
  }
  const int bra = *mm.findSegment("BRA");
  std::cout << "[elbow range] BRA l~ " << lo[static_cast<std::size_t>(bra)] << " to "
            << hi[static_cast<std::size_t>(bra)] << "\n";
  EXPECT_LT(lo[static_cast<std::size_t>(bra)], 0.8);  // the elbow range really moves the brachialis
}
