// Generalised forces (multibody/generalised_forces.hpp) and `girdle id`'s library function
// (motion/inverse_dynamics_run.hpp): against OpenSim's inverse dynamics of arm26 (both of its
// setup files; data and origin: tests/data/opensim-arm26/README.md), against the driver-row
// solution of multibody/inverse_dynamics.hpp, and, for the Quental model, against the muscle
// forces of a solve: Σ_i F_i r_ic = τ_c when muscles alone balance the arm.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

#include "chain_model.hpp"
#include "io/builtin_models.hpp"
#include "io/osim_reader.hpp"
#include "motion/abduction.hpp"
#include "motion/arm_coordinates.hpp"
#include "motion/inverse_dynamics_run.hpp"
#include "motion/model_coordinates.hpp"
#include "multibody/generalised_forces.hpp"
#include "multibody/inverse_dynamics.hpp"
#include "multibody/joint_coordinate_set.hpp"
#include "muscles/moment_arms.hpp"
#include "opensim_compare.hpp"
#include "optim/sharing_analysis.hpp"

using namespace girdle;

namespace {

const std::string kDir = std::string(GIRDLE_TEST_DATA) + "/opensim-arm26/";
constexpr double kOpenSimTolerance = 1e-2;  // N m RMS, OpenSim's testID

std::string errorOf(const motion::InverseDynamicsRequest& r) {
  try {
    motion::runInverseDynamics(r);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

std::string copyWith(const std::string& from_path, const std::string& from, const std::string& to) {
  std::ifstream in(from_path);
  std::ostringstream s;
  s << in.rdbuf();
  std::string xml = s.str();
  const auto at = xml.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  xml.replace(at, from.size(), to);
  // Beside the original, so that its relative paths still resolve.
  const std::string path = from_path.substr(0, from_path.rfind('/') + 1) + "girdle_test_setup.xml";
  std::ofstream(path) << xml;
  return path;
}

}  // namespace

TEST(GeneralisedForces, EqualTheDriverRowSolutionOnATree) {
  const OsimModel osim = readOsimFile(kDir + "ID/arm26.osim");
  const JointCoordinateSet coords(osim.model, osim.joints);
  Workspace ws(osim.model);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  double worst = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd x = Eigen::Vector2d(u(rng), 1.0 + 0.5 * u(rng)), xd = Eigen::Vector2d(u(rng), u(rng)),
                          xdd = Eigen::Vector2d(5 * u(rng), 5 * u(rng));
    const InverseDynamicsResult id = inverseDynamics(osim.model, ws, osim.joints, x, xd, xdd);
    const CartesianState s = composeState(osim.model, osim.joints, x, xd, xdd);
    const Eigen::VectorXd tau = generalisedForces(osim.model, ws, coords, s.q, s.v, s.vdot);
    worst = std::max(worst, (tau - id.generalised_forces).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(GeneralisedForces, Arm26InverseDynamicsToolSetupMatchesOpenSim) {
  motion::InverseDynamicsRequest r;
  r.setup = kDir + "ID/arm26_Setup_InverseDynamics.xml";
  const motion::InverseDynamicsRun run = motion::runInverseDynamics(r);
  EXPECT_EQ(run.output_name, "arm26_InverseDynamics");
  ASSERT_EQ(run.forces.rows(), 121);
  ASSERT_EQ(run.forces.labels, (std::vector<std::string>{"time", "r_shoulder_elev_moment", "r_elbow_flex_moment"}));
  reportAndCheck("girdle id --setup ID/arm26_Setup_InverseDynamics.xml vs ID/std_arm26_InverseDynamics.sto",
                 compareWithStandard(run.forces, readStorage(kDir + "ID/std_arm26_InverseDynamics.sto")),
                 kOpenSimTolerance);
}

TEST(GeneralisedForces, Arm26AnalyzeToolSetupWithoutOpenSimDocumentRunsAndMatches) {
  // The top-level setup of opensim-core's Analyze tests: <AnalyzeTool> is the root element
  // (no <OpenSimDocument>) and runs the InverseDynamics analysis on arm26.osim (3.0 format).
  motion::InverseDynamicsRequest r;
  r.setup = kDir + "arm26_Setup_InverseDynamics.xml";
  const motion::InverseDynamicsRun run = motion::runInverseDynamics(r);
  ASSERT_EQ(run.forces.rows(), 121);
  reportAndCheck("girdle id --setup arm26_Setup_InverseDynamics.xml (AnalyzeTool) vs std_arm26_InverseDynamics.sto",
                 compareWithStandard(run.forces, readStorage(kDir + "ID/std_arm26_InverseDynamics.sto")),
                 kOpenSimTolerance);
}

TEST(GeneralisedForces, SetupsGirdleWouldNotHonourAreRefused) {
  motion::InverseDynamicsRequest r;
  r.setup =
      copyWith(kDir + "arm26_Setup_InverseDynamics.xml", "<use_model_force_set> false", "<use_model_force_set> true");
  EXPECT_NE(errorOf(r).find("<use_model_force_set> is true"), std::string::npos) << errorOf(r);
  r.setup = copyWith(kDir + "arm26_Setup_InverseDynamics.xml", "<on> true </on>", "<on> false </on>");
  EXPECT_NE(errorOf(r).find("no active <InverseDynamics>"), std::string::npos) << errorOf(r);
  r.setup = copyWith(kDir + "ID/arm26_Setup_InverseDynamics.xml", "<forces_to_exclude>muscles", "<forces_to_exclude>");
  EXPECT_NE(errorOf(r).find("does not name the muscles"), std::string::npos) << errorOf(r);
  // The static-optimisation setup is for girdle solve.
  r.setup = kDir + "arm26_Setup_StaticOptimization.xml";
  EXPECT_NE(errorOf(r).find("no active <InverseDynamics>"), std::string::npos) << errorOf(r);
}

TEST(GeneralisedForces, QuentalArmMomentsAreWhatTheSolvedMusclesSupply) {
  const MusculoskeletalModel mm = loadMusculoskeletalModel("quental2012");
  const motion::Motion m = motion::generateAbduction(mm.skeleton(), {});
  motion::InverseDynamicsRequest r;  // defaults: quental2012, abduction
  const motion::InverseDynamicsRun run = motion::runInverseDynamics(r);
  ASSERT_EQ(run.forces.rows(), m.frames());
  ASSERT_EQ(run.forces.labels[2], "gh_elevation_moment");
  // Raising the arm against gravity takes a positive elevation moment (N m).
  EXPECT_GT(run.forces.data.col(2).minCoeff(), 1.0);

  const SharingAnalysis a = analyseSharing(mm, m, AnalysisOptions{});
  ASSERT_TRUE(a.failed_frames.empty());
  const double reserve = a.reserves.size() ? a.reserves.cwiseAbs().maxCoeff() : 0.0;
  ASSERT_LT(reserve, 1e-6) << "the check needs muscles alone to balance the arm";
  const motion::ArmCoordinates arm(mm.skeleton());
  const std::vector<Eigen::MatrixXd> r_arm = momentArmsAlong(mm, arm, m.q);
  double worst = 0.0, peak = 0.0;
  for (int c = 0; c < arm.count(); ++c)
    for (int k = 0; k < m.frames(); ++k) {
      const double muscles = r_arm[static_cast<std::size_t>(c)].col(k).dot(a.forces.tendon.col(k));
      worst = std::max(worst, std::abs(muscles - run.forces.data(k, 1 + c)));
      peak = std::max(peak, std::abs(run.forces.data(k, 1 + c)));
    }
  std::printf("  Quental abduction: max |sum F r - tau| = %.2e N m (peak |tau| %.2f N m)\n", worst, peak);
  EXPECT_LT(worst, 1e-5 * std::max(1.0, peak));
}

TEST(GeneralisedForces, AModelWithoutCoordinatesHasNoneAndSaysWhy) {
  const Model chain = test::makeChainModel();  // neither an .osim tree nor a shoulder
  std::string why;
  EXPECT_EQ(motion::modelCoordinates("chain.yaml", chain, &why), nullptr);
  EXPECT_NE(why.find("Thorax"), std::string::npos) << why;
}
