// Moment arms (muscles/moment_arms.hpp) about the arm's coordinates of the Quental model
// (motion/arm_coordinates.hpp) and about arm26's own coordinates, against central differences
// of the path lengths along poses displaced on the constraint manifold.
//
// Step and denominator. The central difference −(L(x+h) − L(x−h))/2h has a truncation error
// h²|L'''|/6 and a rounding error ~ ε|L|/h. With h = 1e-5 rad, |L| < 0.4 m and |L'''| of
// order 0.1 m/rad³ both are below 1e-11 m. The error is compared relative to max(|r|, 1 mm):
// a moment arm below 1 mm (a segment nearly through the joint centre) is judged by its
// absolute error against 1e-9 m, so that a tiny denominator cannot make a rounding error
// look large. A step across a change of wrap contact would make the difference one-sided in
// L''; the test reports the worst case, and it must stay below 1e-6 anyway.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "geometry/path_evaluation.hpp"
#include "io/builtin_models.hpp"
#include "io/osim_reader.hpp"
#include "io/storage.hpp"
#include "motion/abduction.hpp"
#include "motion/arm_coordinates.hpp"
#include "motion/inverse_dynamics_run.hpp"
#include "motion/opensim_motion.hpp"
#include "multibody/assembly.hpp"
#include "multibody/joint_coordinate_set.hpp"
#include "muscles/moment_arms.hpp"

using namespace girdle;

namespace {

constexpr double kStep = 1e-5;       // rad
constexpr double kFloor = 1e-3;      // m: denominator floor for tiny moment arms
constexpr double kTolerance = 1e-6;  // relative

std::vector<double> lengthsAt(const MusculoskeletalModel& mm, Workspace& ws, const Eigen::VectorXd& q) {
  setPositions(mm.skeleton(), ws, q);
  std::vector<PathState> states;
  evaluateMusclePaths(mm, ws.frames, states);
  std::vector<double> L;
  for (const PathState& s : states) L.push_back(s.length);
  return L;
}

struct Worst {
  double error = 0.0;
  std::string where;
};

// arm26's two muscles that wrap OpenSim ellipsoids (BIClonghh, TRIlonghh). OpenSim's moment
// arm is the generalised force of a unit tension (opensim-core issue #3805: "applying a unit
// force along a path and calculating the resulting joint moment"), which girdle reproduces
// (geometry/opensim_wrap_path.hpp); for the ellipsoid's planar wrap, which is not a geodesic,
// that differs from −dL/dq (by 1.3e-3 relative at worst here), in OpenSim as in girdle.
bool wrapsAnOpenSimEllipsoid(const std::string& segment) { return segment == "BIClong" || segment == "TRIlong"; }
constexpr double kEllipsoidTolerance = 3e-3;

/// Analytic moment arms against central differences at every column of q; the largest error.
Worst compareWithDifferences(const MusculoskeletalModel& mm, const GeneralisedCoordinates& coords,
                             const Eigen::MatrixXd& q, bool ellipsoid_wrapped = false) {
  const std::vector<Eigen::MatrixXd> arms = momentArmsAlong(mm, coords, q);
  Workspace ws(mm.skeleton());
  Worst worst;
  for (Eigen::Index k = 0; k < q.cols(); ++k)
    for (int c = 0; c < coords.count(); ++c) {
      const std::vector<double> up = lengthsAt(mm, ws, coords.displaced(q.col(k), c, kStep));
      const std::vector<double> down = lengthsAt(mm, ws, coords.displaced(q.col(k), c, -kStep));
      for (int i = 0; i < mm.segmentCount(); ++i) {
        if (wrapsAnOpenSimEllipsoid(mm.segment(i).name) != ellipsoid_wrapped) continue;
        const double fd = -(up[static_cast<std::size_t>(i)] - down[static_cast<std::size_t>(i)]) / (2.0 * kStep);
        const double r = arms[static_cast<std::size_t>(c)](i, k);
        const double e = std::abs(r - fd) / std::max(std::abs(r), kFloor);
        if (e > worst.error) {
          worst.error = e;
          worst.where = mm.segment(i).name + " about " + coords.names()[static_cast<std::size_t>(c)] + " at frame " +
                        std::to_string(k) + " (r = " + std::to_string(r) + " m)";
        }
      }
    }
  return worst;
}

}  // namespace

TEST(MomentArms, ArmCoordinatesAreTheIsbAndHingeAnglesAndMoveOnlyWhatTheySay) {
  const Model model = loadModel("quental2012");
  const motion::ArmCoordinates arm(model);
  const motion::ShoulderBodies girdle_bodies = motion::ShoulderKinematics(model).bodies();
  const motion::Motion m = motion::generateAbduction(model, {});
  Workspace ws(model);
  double worst_angle = 0.0, worst_velocity_residual = 0.0, worst_position_residual = 0.0;
  for (int k = 0; k < m.frames(); k += 10) {
    const Eigen::VectorXd q = m.q.col(k);
    const Eigen::VectorXd x = arm.values(q);
    // GH elevation is the negated ISB b: positive along the whole abduction.
    EXPECT_GT(x[motion::ArmCoordinates::kGhElevation], 0.0) << "frame " << k;
    setPositions(model, ws, q);
    constraintJacobian(model, ws);
    const Eigen::MatrixXd T = arm.tangents(q);
    worst_velocity_residual =
        std::max(worst_velocity_residual, (Eigen::MatrixXd(kinematicJacobian(model, ws)) * T).cwiseAbs().maxCoeff());
    Eigen::VectorXd phi;
    kinematicResiduals(model, ws, phi);
    const double base_residual = phi.cwiseAbs().maxCoeff();
    for (int c = 0; c < arm.count(); ++c) {
      const Eigen::VectorXd qd = arm.displaced(q, c, 0.1);
      // The angles read back from the displaced pose (isb_angles, shoulder_kinematics): one changed by 0.1 rad.
      const Eigen::VectorXd dx = arm.values(qd) - x - 0.1 * Eigen::VectorXd::Unit(arm.count(), c);
      worst_angle = std::max(worst_angle, dx.cwiseAbs().maxCoeff());
      EXPECT_LT(dx.cwiseAbs().maxCoeff(), 1e-10) << "frame " << k << ", coordinate " << c << ": " << dx.transpose();
      // The girdle is held: thorax, rib cage, clavicle and scapula do not move.
      for (int b : {girdle_bodies.thorax, girdle_bodies.rib_cage, girdle_bodies.clavicle, girdle_bodies.scapula})
        EXPECT_EQ(qd.segment<7>(7 * b), q.segment<7>(7 * b)) << "coordinate " << c << ", body " << b;
      setPositions(model, ws, qd);
      kinematicResiduals(model, ws, phi);
      worst_position_residual = std::max(worst_position_residual, phi.cwiseAbs().maxCoeff() - base_residual);
    }
  }
  std::printf("  arm coordinates: angle read-back %.2e rad, |Phi_v T| %.2e, extra |Phi| %.2e m\n", worst_angle,
              worst_velocity_residual, worst_position_residual);
  EXPECT_LT(worst_angle, 1e-10);
  EXPECT_LT(worst_velocity_residual, 1e-12);
  EXPECT_LT(worst_position_residual, 1e-12);
}

TEST(MomentArms, AllQuentalSegmentsOverTheDefaultAbductionMatchCentralDifferences) {
  const MusculoskeletalModel mm = loadMusculoskeletalModel("quental2012");
  ASSERT_EQ(mm.segmentCount(), 37);
  const motion::ArmCoordinates arm(mm.skeleton());
  const motion::Motion m = motion::generateAbduction(mm.skeleton(), {});
  const Worst worst = compareWithDifferences(mm, arm, m.q);
  std::printf("  Quental, %d frames x 5 coordinates x 37 segments: max relative error %.2e (%s)\n", m.frames(),
              worst.error, worst.where.c_str());
  EXPECT_LT(worst.error, kTolerance) << worst.where;
  // Anatomy, as a check on the signs: the acromial (middle) deltoid elevates at mid-range, the
  // biceps' long head flexes the elbow and the triceps' long head extends it.
  const std::vector<Eigen::MatrixXd> r = momentArmsAlong(mm, arm, m.q.col(m.frames() / 2));
  const auto dlta = mm.findSegment("DLTa"), bicl = mm.findSegment("BICl"), trclg = mm.findSegment("TRClg");
  ASSERT_TRUE(dlta && bicl && trclg);
  EXPECT_GT(r[motion::ArmCoordinates::kGhElevation](*dlta, 0), 0.005);
  EXPECT_GT(r[motion::ArmCoordinates::kElbowFlexion](*bicl, 0), 0.005);
  EXPECT_LT(r[motion::ArmCoordinates::kElbowFlexion](*trclg, 0), 0.0);
  // The pronator teres pronates, the supinator supinates.
  const auto prnt = mm.findSegment("PRNT"), sup = mm.findSegment("SUP");
  ASSERT_TRUE(prnt && sup);
  EXPECT_GT(r[motion::ArmCoordinates::kForearmRotation](*prnt, 0), 0.0);
  EXPECT_LT(r[motion::ArmCoordinates::kForearmRotation](*sup, 0), 0.0);
}

TEST(MomentArms, Arm26HasOpenSimsSignsAndMatchesCentralDifferences) {
  const std::string dir = std::string(GIRDLE_TEST_DATA) + "/opensim-arm26/";
  const MusculoskeletalModel mm = loadMusculoskeletalModel(dir + "arm26.osim");
  const OsimModel osim = readOsimFile(dir + "arm26.osim");
  const JointCoordinateSet coords(mm.skeleton(), osim.joints);
  const motion::Motion m = motion::openSimCoordinateMotion(osim, readStorage(dir + "arm26_InverseKinematics.mot"), {});
  const Worst worst = compareWithDifferences(mm, coords, m.q);
  std::printf("  arm26, %d frames x 2 coordinates x 4 muscles without ellipsoids: max relative error %.2e (%s)\n",
              m.frames(), worst.error, worst.where.c_str());
  EXPECT_LT(worst.error, kTolerance) << worst.where;
  const Worst ellipsoid = compareWithDifferences(mm, coords, m.q, true);
  std::printf("  arm26, BIClong and TRIlong (OpenSim ellipsoid wraps): max relative error %.2e (%s)\n", ellipsoid.error,
              ellipsoid.where.c_str());
  EXPECT_LT(ellipsoid.error, kEllipsoidTolerance) << ellipsoid.where;
  // The coordinates read back from the Cartesian poses are the file's (rad).
  const Table ik = readStorage(dir + "arm26_InverseKinematics.mot");
  const Eigen::VectorXd x = coords.values(m.q.col(60));
  EXPECT_NEAR(x[0], ik.data(60, ik.column("r_shoulder_elev")) * M_PI / 180.0, 1e-9);
  EXPECT_NEAR(x[1], ik.data(60, ik.column("r_elbow_flex")) * M_PI / 180.0, 1e-9);
  // OpenSim's MuscleAnalysis sign, r = −dL/dq: elbow flexors positive about r_elbow_flex,
  // the triceps negative; the biceps' long head flexes the shoulder, the triceps' extends it.
  const int shoulder = 0, elbow = 1;
  ASSERT_EQ(coords.names()[shoulder], "r_shoulder_elev");
  ASSERT_EQ(coords.names()[elbow], "r_elbow_flex");
  const std::vector<Eigen::MatrixXd> r = momentArmsAlong(mm, coords, m.q);
  for (const char* flexor : {"BIClong", "BICshort", "BRA"})
    EXPECT_GT(r[elbow].row(*mm.findSegment(flexor)).minCoeff(), 0.0) << flexor;
  for (const char* extensor : {"TRIlong", "TRIlat", "TRImed"})
    EXPECT_LT(r[elbow].row(*mm.findSegment(extensor)).maxCoeff(), 0.0) << extensor;
  EXPECT_GT(r[shoulder].row(*mm.findSegment("BIClong")).minCoeff(), 0.0);
  EXPECT_LT(r[shoulder].row(*mm.findSegment("TRIlong")).maxCoeff(), 0.0);
  // One-joint muscles have no moment arm about the joint they do not cross.
  EXPECT_LT(r[shoulder].row(*mm.findSegment("BRA")).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(MomentArms, Arm26MomentArmsCarryOpenSimsStaticOptimisationForcesOntoTheInverseDynamics) {
  // OpenSim's static optimisation balances its inverse dynamics with its own moment arms,
  // Σ_i r_ic F_i = τ_c (no reserves in arm26's setup). With OpenSim's forces (std file) and
  // girdle's moment arms and τ at the same frames the balance tests girdle's moment arms
  // against OpenSim's numbers, two combinations per frame. No MuscleAnalysis output is among
  // the peer data to compare with directly.
  const std::string dir = std::string(GIRDLE_TEST_DATA) + "/opensim-arm26/";
  const MusculoskeletalModel mm = loadMusculoskeletalModel(dir + "arm26.osim");
  const OsimModel osim = readOsimFile(dir + "arm26.osim");
  const JointCoordinateSet coords(mm.skeleton(), osim.joints);
  motion::OpenSimMotionOptions mo;
  mo.lowpass_hz = 6.0;  // the SO setup's
  mo.initial_time = 0.25;
  mo.final_time = 0.75;
  const motion::Motion m = motion::openSimCoordinateMotion(osim, readStorage(dir + "arm26_InverseKinematics.mot"), mo);
  const std::vector<Eigen::MatrixXd> r = momentArmsAlong(mm, coords, m.q);
  motion::InverseDynamicsRequest request;
  request.model = dir + "arm26.osim";
  request.motion = dir + "arm26_InverseKinematics.mot";
  request.lowpass_hz = 6.0;
  request.time_range = {0.25, 0.75};
  const Table tau = motion::runInverseDynamics(request).forces;
  const Table forces = readStorage(dir + "std_Thelen2003Muscle_arm26_StaticOptimization_force.sto");
  ASSERT_EQ(tau.rows(), m.frames());
  for (int c = 0; c < 2; ++c) {
    double sum = 0.0;
    for (int k = 0; k < m.frames(); ++k) {
      const int row = forces.nearestRow(m.time[k]);
      ASSERT_LT(std::abs(forces.data(row, 0) - m.time[k]), 1e-6);
      double moment = 0.0;
      for (int i = 0; i < mm.segmentCount(); ++i)
        moment += r[static_cast<std::size_t>(c)](i, k) * forces.data(row, forces.column(mm.segment(i).name));
      sum += std::pow(moment - tau.data(k, 1 + c), 2);
    }
    const double rms = std::sqrt(sum / (m.frames() - 1));
    std::printf("  arm26 %s: RMS of sum(r_girdle F_OpenSim) - tau = %.2e N m over %d frames\n",
                coords.names()[static_cast<std::size_t>(c)].c_str(), rms, m.frames());
    // Elbow: to OpenSim's ID precision. Shoulder: 1.8e-2 N m measured (0.6 % of its 2.8 N m
    // peak), not explained; the two muscles wrapping OpenSim ellipsoids at the shoulder
    // (BIClong, TRIlong) are the suspects. The bound keeps it from growing unseen.
    EXPECT_LT(rms, c == 1 ? 1e-3 : 3e-2) << coords.names()[static_cast<std::size_t>(c)];
  }
}
