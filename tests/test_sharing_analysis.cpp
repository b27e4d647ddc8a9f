// optim/sharing_analysis.hpp, the end-to-end solve of `girdle solve` and the Python module,
// on a short abduction of the Quental model: sizes, reactions, summary keys, option names,
// and disabled segments (no force at all, an unknown name is an error that names it).
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>

#include "io/builtin_models.hpp"
#include "motion/abduction.hpp"
#include "multibody/assembly.hpp"
#include "multibody/workspace.hpp"
#include "optim/sharing_analysis.hpp"
#include "quental_fixtures.hpp"

namespace girdle {
namespace {

struct ShortAbduction {
  MusculoskeletalModel model = loadMusculoskeletalModel("quental2012");
  motion::Motion motion = motion::generateAbduction(model.skeleton(), test::shortAbductionOptions());
};

const ShortAbduction& shortAbduction() {
  static const ShortAbduction s;
  return s;
}

TEST(SharingAnalysis, SizesReactionsAndSummary) {
  const auto& s = shortAbduction();
  const SharingAnalysis a = analyseSharing(s.model, s.motion);
  ASSERT_TRUE(a.solution.success());
  EXPECT_EQ(a.frames(), 6);
  EXPECT_EQ(a.segment_names.size(), 37u);
  EXPECT_EQ(a.reserve_names.size(), 15u);
  const int nc = static_cast<int>(a.joint_names.size());
  EXPECT_EQ(a.reaction_force_N.rows(), 3 * nc);
  EXPECT_EQ(a.reaction_moment_Nm.cols(), 6);
  EXPECT_TRUE(a.failed_frames.empty());
  const nlohmann::json j = analysisSummary(a);
  for (const char* key : {"status", "success", "mode", "objective_kind", "frames", "objective", "peak_muscle_force_N",
                          "peak_reaction_BW", "body_weight_N", "reserves_max", "disabled_segments", "total_seconds"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["mode"], "global");
  EXPECT_EQ(j["objective_kind"], "energy");
  EXPECT_NEAR(j["peak_reaction_BW"]["GH"].get<double>(),
              a.reactionMagnitude(static_cast<int>(std::find(a.joint_names.begin(), a.joint_names.end(), "GH") -
                                                   a.joint_names.begin()))
                      .maxCoeff() /
                  a.body_weight_N * 100.0,
              1e-12);
}

// Work–energy balance: joints, the rib-cage contact and the GH stability rows do no work, so
// over a motion that starts and ends at rest the muscles' net work and the conoid ligament's
// equal the rise of the potential energy (reserves off, so nothing else acts). The ligament is
// a force element whose length follows the motion: its power is −λ (Φ_v v) of its row, which a
// kinematic constraint would make zero. The trapezoidal rule at 100 Hz on a minimum-jerk
// abduction is accurate to 1e-4 (measured: 2e-7).
TEST(SharingAnalysis, MuscleWorkEqualsPotentialEnergyGained) {
  const auto& s = shortAbduction();
  motion::AbductionOptions o;
  o.start_deg = 40.0;
  o.end_deg = 60.0;
  o.duration_s = 0.5;
  o.rate_hz = 100.0;
  const motion::Motion m = motion::generateAbduction(s.model.skeleton(), o);
  AnalysisOptions ao;
  ao.reserves = false;
  ao.coupling = false;
  const SharingAnalysis a = analyseSharing(s.model, m, ao);
  ASSERT_TRUE(a.solution.success());
  const Model& skel = s.model.skeleton();
  double gained = 0.0;
  for (int b = 0; b < skel.bodyCount(); ++b) {
    const Vec3 rise = m.q.col(m.frames() - 1).segment<3>(kPositionCoordinatesPerBody * b) -
                      m.q.col(0).segment<3>(kPositionCoordinatesPerBody * b);
    gained -= skel.body(b).mass_kg * skel.gravity_G().dot(rise);
  }
  // The ligament's work (trapezoidal rule, like the muscles').
  const int row = skel.rowOffset(*skel.findConstraint("CONOID"));
  Workspace ws(skel);
  std::vector<double> power(static_cast<std::size_t>(m.frames()));
  for (int k = 0; k < m.frames(); ++k) {
    setPositions(skel, ws, m.q.col(k));
    constraintJacobian(skel, ws);
    const double rate = ws.jacobian.row(row).dot(m.v.col(k));
    power[static_cast<std::size_t>(k)] = -a.solution.multipliers(row, k) * rate;
  }
  double ligament = 0.0;
  for (int k = 0; k + 1 < m.frames(); ++k)
    ligament += 0.5 * (power[static_cast<std::size_t>(k)] + power[static_cast<std::size_t>(k) + 1]) *
                (m.time[k + 1] - m.time[k]);
  double net = ligament, positive = 0.0, negative = 0.0;
  for (const WorkSummary& w : a.work) {
    EXPECT_GE(w.positive, 0.0);
    EXPECT_LE(w.negative, 0.0);
    EXPECT_NEAR(w.positive + w.negative, w.net, 1e-9);
    net += w.net, positive += w.positive, negative += w.negative;
  }
  ASSERT_GT(gained, 1.0);  // J: the arm rises by centimetres
  EXPECT_NEAR(net, gained, 1e-4 * gained)
      << "positive " << positive << " J, negative " << negative << " J, ligament " << ligament << " J";
  const nlohmann::json j = analysisSummary(a);
  EXPECT_NEAR(j["muscle_work_J"]["DLTa"]["net"].get<double>(), a.work[*s.model.findSegment("DLTa")].net, 1e-12);
}

TEST(SharingAnalysis, DisabledSegmentCarriesNoForce) {
  const auto& s = shortAbduction();
  AnalysisOptions o;
  o.disabled_segments = {"SUPR"};
  const SharingAnalysis a = analyseSharing(s.model, s.motion, o);
  ASSERT_TRUE(a.solution.success());
  const int i = *s.model.findSegment("SUPR");
  EXPECT_EQ(a.problem.muscles[i].max_activation, 0.0);
  EXPECT_EQ(a.solution.activations.row(i).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(a.forces.tendon.row(i).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(analysisSummary(a)["disabled_segments"], nlohmann::json::array({"SUPR"}));
}

TEST(SharingAnalysis, BadOptionsAreNamed) {
  const auto& s = shortAbduction();
  AnalysisOptions o;
  o.disabled_segments = {"NOPE"};
  try {
    analyseSharing(s.model, s.motion, o);
    FAIL() << "no exception";
  } catch (const SharingProblemError& e) {
    EXPECT_NE(std::string(e.what()).find("no muscle segment named 'NOPE'"), std::string::npos) << e.what();
  }
  o = {};
  o.body_mass_kg = -1.0;
  EXPECT_THROW(analyseSharing(s.model, s.motion, o), std::invalid_argument);
  EXPECT_THROW(parseObjectiveKind("fast"), std::invalid_argument);
  EXPECT_THROW(parseSharingMode("sideways"), std::invalid_argument);
  for (const char* name : {"energy", "activation2", "stress2", "minmax"})
    EXPECT_STREQ(objectiveName(parseObjectiveKind(name)), name);
  EXPECT_EQ(parseSharingMode("per-frame"), SharingMode::kPerFrame);
}

TEST(SharingAnalysis, TheObjectiveTableIsInKindOrderAndTheDocsNameEachObjective) {
  std::ifstream in(std::string(GIRDLE_SOURCE_DIR) + "/docs/sharing-problem.md");
  const std::string docs((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_FALSE(docs.empty());
  const std::vector<ObjectiveChoice>& rows = objectiveChoices();
  ASSERT_FALSE(rows.empty());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(static_cast<std::size_t>(rows[k].kind), k);
    EXPECT_EQ(parseObjectiveKind(rows[k].name), rows[k].kind);
    EXPECT_NE(docs.find(std::string("`") + rows[k].name + "`"), std::string::npos)
        << rows[k].name << ": docs/sharing-problem.md §6 does not name it";
  }
}

TEST(SharingAnalysis, ReactionsInTheJointBodysAxesAreTheGlobalOnesRotated) {
  const auto& s = shortAbduction();
  const SharingAnalysis a = analyseSharing(s.model, s.motion);
  ASSERT_TRUE(a.solution.success());
  const Model& skel = s.model.skeleton();
  const int gh = *skel.findConstraint("GH"), humerus = *skel.findBody("Humerus");
  ASSERT_EQ(skel.constraint(gh).bodyB(), humerus);
  Workspace ws(skel);
  for (int t = 0; t < a.frames(); ++t) {
    setPositions(skel, ws, s.motion.q.col(t));
    const Mat3& R = ws.frames[humerus].R_GB;
    const Vec3 f_G = a.reaction_force_N.block<3, 1>(3 * gh, t), f_B = a.reaction_force_B_N.block<3, 1>(3 * gh, t);
    EXPECT_LT((R * f_B - f_G).norm(), 1e-9 * f_G.norm());
    EXPECT_GT(f_G.norm(), 10.0);  // a real load, not a trivial zero
    const Vec3 m_G = a.reaction_moment_Nm.block<3, 1>(3 * gh, t), m_B = a.reaction_moment_B_Nm.block<3, 1>(3 * gh, t);
    EXPECT_LT((R * m_B - m_G).norm(), 1e-9 * std::max(1.0, m_G.norm()));
  }
}

}  // namespace
}  // namespace girdle
