// Inverse dynamics of OpenSim's arm26 (imported from ID/arm26.osim) against the reference of
// opensim-core's testID (data and origin: tests/data/opensim-arm26/README.md).
//
// The pipeline is OpenSim's InverseDynamicsTool's (peer README): the IK coordinates (degrees,
// a legacy .mot) padded, resampled and low-passed at 6 Hz (motion/opensim_filter.hpp),
// converted to radians, splined; the spline's derivatives give q̇ and q̈; at every grid time
// from the last one <= 0 s to the last one <= 1 s the generalised forces are those of
// girdle's driver rows (multibody/inverse_dynamics.hpp), muscles excluded, no external loads.
// OpenSim differentiates an interpolating quintic spline; girdle's cubic one is used here.
// Comparison: OpenSim's per-column RMS (N − 1 form), tolerance 1e-2 N m.
#include <gtest/gtest.h>

#include <numbers>

#include "io/osim_reader.hpp"
#include "io/storage.hpp"
#include "motion/opensim_filter.hpp"
#include "motion/signal.hpp"
#include "multibody/inverse_dynamics.hpp"
#include "opensim_compare.hpp"

using namespace girdle;

namespace {

const std::string kDir = std::string(GIRDLE_TEST_DATA) + "/opensim-arm26/";
constexpr double kOpenSimTolerance = 1e-2;  // N m, testID

}  // namespace

TEST(OpenSimArm26, InverseDynamics) {
  const OsimModel osim = readOsimFile(kDir + "ID/arm26.osim");
  ASSERT_EQ(osim.model.bodyCount(), 2);
  ASSERT_EQ(osim.joints.coordinates.size(), 2u);
  EXPECT_DOUBLE_EQ(osim.model.gravity_G()[1], -9.80665);
  const Table ik = readStorage(kDir + "arm26_InverseKinematics.mot");
  ASSERT_TRUE(ik.in_degrees);
  const std::vector<std::string> names = {osim.joints.coordinates[0].name, osim.joints.coordinates[1].name};
  Eigen::MatrixXd q_deg(ik.rows(), 2);
  for (int c = 0; c < 2; ++c) q_deg.col(c) = ik.data.col(ik.column(names[static_cast<std::size_t>(c)]));

  const motion::OpenSimFiltered filtered = motion::openSimFilterCoordinates(ik.time(), q_deg, 6.0);
  std::vector<motion::CubicSpline> splines;
  for (int c = 0; c < 2; ++c) splines.emplace_back(filtered.time, filtered.data.col(c) * (std::numbers::pi / 180.0));

  // Frames: last grid time <= 0 to last grid time <= 1.
  Eigen::Index first = 0, last = 0;
  for (Eigen::Index k = 0; k < filtered.time.size(); ++k) {
    if (filtered.time[k] <= 0.0) first = k;
    if (filtered.time[k] <= 1.0) last = k;
  }
  ASSERT_EQ(last - first + 1, 121);

  Table ours;
  ours.labels = {"time", names[0] + "_moment", names[1] + "_moment"};
  ours.data.resize(last - first + 1, 3);
  Workspace ws(osim.model);
  double worst_residual = 0.0;
  for (Eigen::Index k = first; k <= last; ++k) {
    Eigen::VectorXd q(2), qd(2), qdd(2);
    for (int c = 0; c < 2; ++c) splines[static_cast<std::size_t>(c)].evaluate(filtered.time[k], q[c], qd[c], qdd[c]);
    const InverseDynamicsResult id = inverseDynamics(osim.model, ws, osim.joints, q, qd, qdd);
    worst_residual = std::max(worst_residual, id.residual);
    ours.data(k - first, 0) = filtered.time[k];
    ours.data.block<1, 2>(k - first, 1) = id.generalised_forces.transpose();
  }
  EXPECT_LT(worst_residual, 1e-9);  // the two drivers and the joints span every force
  writeStorage(::testing::TempDir() + "girdle_arm26_InverseDynamics.sto", ours, "Inverse Dynamics");
  reportAndCheck("ID/std_arm26_InverseDynamics.sto (121 frames)",
                 compareWithStandard(ours, readStorage(kDir + "ID/std_arm26_InverseDynamics.sto")), kOpenSimTolerance);
}

TEST(OpenSimArm26, Version30ModelHasTheSameMechanism) {
  // arm26.osim (3.0 format) and ID/arm26.osim (1.9) describe one mechanism (peer README):
  // the same reference pose, and joint axes that differ only in the unused rotations.
  const OsimModel a = readOsimFile(kDir + "arm26.osim");
  const OsimModel b = readOsimFile(kDir + "ID/arm26.osim");
  ASSERT_EQ(a.model.bodyCount(), b.model.bodyCount());
  EXPECT_DOUBLE_EQ(a.model.gravity_G()[1], -9.8066);
  for (int i = 0; i < a.model.bodyCount(); ++i) {
    EXPECT_LT((a.model.body(i).reference.r_GB_G - b.model.body(i).reference.r_GB_G).norm(), 1e-12);
    EXPECT_LT((a.model.body(i).reference.R_GB - b.model.body(i).reference.R_GB).norm(), 1e-12);
  }
  for (std::size_t j = 0; j < a.joints.joints.size(); ++j)
    EXPECT_LT((a.joints.joints[j].steps.at(0).axis - b.joints.joints[j].steps.at(0).axis).norm(), 1e-12);
}
