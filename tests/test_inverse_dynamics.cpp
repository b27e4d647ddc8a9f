// Inverse dynamics in joint coordinates (multibody/inverse_dynamics.hpp), checked two ways:
//   * virtual power: τ_c = J_cᵀ (M v̇ − g), with J_c the Cartesian velocity of a unit rate of
//     coordinate c (composeState is linear in the rates), for pins and a ball;
//   * a passive motion (OpenSim's DoublePendulum3D forward simulation under gravity) needs
//     no generalised force: τ ≈ 0 to the accuracy of the differentiated speeds.
#include <gtest/gtest.h>

#include "io/osim_reader.hpp"
#include "io/storage.hpp"
#include "motion/signal.hpp"
#include "multibody/assembly.hpp"
#include "multibody/inverse_dynamics.hpp"

using namespace girdle;

namespace {

const std::string kDir = std::string(GIRDLE_TEST_DATA) + "/";

/// τ by virtual power at (x, xd, xdd).
Eigen::VectorXd virtualPowerForces(const OsimModel& m, const Eigen::VectorXd& x, const Eigen::VectorXd& xd,
                                   const Eigen::VectorXd& xdd) {
  Workspace ws(m.model);
  const CartesianState s = composeState(m.model, m.joints, x, xd, xdd);
  setPositions(m.model, ws, s.q);
  setVelocities(m.model, ws, s.v);
  Eigen::VectorXd g;
  appliedForces(m.model, ws, {}, g);
  const Eigen::VectorXd f = massMatrix(m.model) * s.vdot - g;
  Eigen::VectorXd tau(x.size());
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(x.size());
  for (Eigen::Index c = 0; c < x.size(); ++c) {
    const Eigen::VectorXd J = composeState(m.model, m.joints, x, Eigen::VectorXd::Unit(x.size(), c), zero).v;
    tau[c] = J.dot(f);
  }
  return tau;
}

void expectVirtualPower(const OsimModel& m, const Eigen::VectorXd& x, const Eigen::VectorXd& xd,
                        const Eigen::VectorXd& xdd) {
  Workspace ws(m.model);
  const InverseDynamicsResult id = inverseDynamics(m.model, ws, m.joints, x, xd, xdd);
  const Eigen::VectorXd tau = virtualPowerForces(m, x, xd, xdd);
  EXPECT_LT(id.residual, 1e-10);
  EXPECT_LT((id.generalised_forces - tau).cwiseAbs().maxCoeff(), 1e-10)
      << "driver rows: " << id.generalised_forces.transpose() << "\nvirtual power: " << tau.transpose();
}

}  // namespace

TEST(InverseDynamics, VirtualPowerPins) {
  const OsimModel m = readOsimFile(kDir + "opensim-joint-reaction/DoublePendulum3D.osim");
  expectVirtualPower(m, Eigen::Vector2d(0.7, -1.2), Eigen::Vector2d(1.5, -0.4), Eigen::Vector2d(-3.0, 2.0));
  const OsimModel arm = readOsimFile(kDir + "opensim-arm26/ID/arm26.osim");
  expectVirtualPower(arm, Eigen::Vector2d(0.4, 1.1), Eigen::Vector2d(-0.8, 2.1), Eigen::Vector2d(5.0, -1.0));
}

TEST(InverseDynamics, VirtualPowerBall) {
  // A rod on a BallJoint (4.x layout), its COM off the joint and a full inertia.
  const std::string xml = R"(<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000"><Model name="ball">
  <gravity>0 -9.81 0</gravity><Ground name="ground"/>
  <BodySet name="bodyset"><objects><Body name="rod"><mass>1.5</mass><mass_center>0.02 -0.3 0.01</mass_center>
    <inertia>0.04 0.01 0.035 0.002 -0.001 0.003</inertia></Body></objects></BodySet>
  <JointSet name="jointset"><objects><BallJoint name="b">
    <socket_parent_frame>g_off</socket_parent_frame><socket_child_frame>rod</socket_child_frame>
    <coordinates><Coordinate name="x"/><Coordinate name="y"/><Coordinate name="z"/></coordinates>
    <frames><PhysicalOffsetFrame name="g_off"><socket_parent>/ground</socket_parent>
      <translation>0.1 0.2 0</translation><orientation>0.3 -0.2 0.5</orientation></PhysicalOffsetFrame></frames>
  </BallJoint></objects></JointSet></Model></OpenSimDocument>)";
  const OsimModel m = readOsimString(xml, "ball.osim");
  expectVirtualPower(m, Eigen::Vector3d(0.3, -0.5, 0.8), Eigen::Vector3d(1.0, 0.5, -2.0),
                     Eigen::Vector3d(-1.0, 3.0, 0.5));
}

TEST(InverseDynamics, PassiveMotionNeedsNoGeneralisedForce) {
  // The states of a forward simulation under gravity: exact q and u; q̈ from a spline of u.
  const OsimModel m = readOsimFile(kDir + "opensim-joint-reaction/DoublePendulum3D.osim");
  const Table states = readStorage(kDir + "opensim-joint-reaction/DoublePendulum3D_states.sto");
  const Eigen::VectorXd t = states.time().head(states.rows() - 1);  // drop the 2e-14 s duplicate knot
  std::vector<motion::CubicSpline> speed;
  for (const char* c : {"r1_z_u", "r2_x_u"}) speed.emplace_back(t, states.data.col(states.column(c)).head(t.size()));
  Workspace ws(m.model);
  double worst = 0.0;
  for (Eigen::Index f = 5; f + 5 < t.size(); ++f) {
    Eigen::Vector2d x(states.data(f, states.column("r1_z")), states.data(f, states.column("r2_x")));
    Eigen::Vector2d xd, xdd;
    for (int c = 0; c < 2; ++c) {
      double y = 0, dy = 0, ddy = 0;
      speed[static_cast<std::size_t>(c)].evaluate(t[f], y, dy, ddy);
      xd[c] = y;
      xdd[c] = dy;
    }
    const InverseDynamicsResult id = inverseDynamics(m.model, ws, m.joints, x, xd, xdd);
    worst = std::max(worst, id.generalised_forces.cwiseAbs().maxCoeff());
  }
  // Gravity moments here are up to ~mgl = 1.25·9.81·0.5 ≈ 6 N m; spline accelerations at
  // 100 Hz sampling are good to about 1e-4 of that.
  std::cout << "[ DoublePendulum3D ] largest |τ| of the passive motion: " << worst << " N m\n";
  EXPECT_LT(worst, 1e-3);
}

TEST(InverseDynamics, VirtualPowerCustomJointWithSlopeAndOffset) {
  // angle = 2 q + 0.3 about a tilted axis, with rotated joint frames: τ is the generalised
  // force of q (twice the moment about the axis), which virtual power confirms.
  const std::string xml = R"(<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000"><Model name="custom">
  <gravity>0 -9.81 0</gravity><Ground name="ground"/>
  <BodySet name="bodyset"><objects><Body name="rod"><mass>1.2</mass><mass_center>0.01 -0.25 0.02</mass_center>
    <inertia>0.03 0.008 0.028 0.001 0 0.002</inertia></Body></objects></BodySet>
  <JointSet name="jointset"><objects><CustomJoint name="c">
    <socket_parent_frame>g_off</socket_parent_frame><socket_child_frame>r_off</socket_child_frame>
    <coordinates><Coordinate name="q"><default_value>0.1</default_value></Coordinate></coordinates>
    <frames>
      <PhysicalOffsetFrame name="g_off"><socket_parent>/ground</socket_parent>
        <translation>0.05 0.1 -0.02</translation><orientation>0.2 0.1 -0.3</orientation></PhysicalOffsetFrame>
      <PhysicalOffsetFrame name="r_off"><socket_parent>/bodyset/rod</socket_parent>
        <translation>0 0.05 0</translation><orientation>-0.1 0.4 0</orientation></PhysicalOffsetFrame>
    </frames>
    <SpatialTransform>
      <TransformAxis name="rotation1"><coordinates>q</coordinates><axis>0.2 0.1 1</axis>
        <LinearFunction name="function"><coefficients>2 0.3</coefficients></LinearFunction></TransformAxis>
      <TransformAxis name="rotation2"><coordinates></coordinates><axis>0 1 0</axis>
        <Constant name="function"><value>0</value></Constant></TransformAxis>
      <TransformAxis name="translation1"><coordinates></coordinates><axis>1 0 0</axis>
        <Constant name="function"><value>0</value></Constant></TransformAxis>
    </SpatialTransform>
  </CustomJoint></objects></JointSet></Model></OpenSimDocument>)";
  const OsimModel m = readOsimString(xml, "custom.osim");
  ASSERT_EQ(m.joints.joints[0].kind, "revolute");
  EXPECT_DOUBLE_EQ(m.joints.joints[0].steps[0].slope, 2.0);
  expectVirtualPower(m, Eigen::VectorXd::Constant(1, 0.6), Eigen::VectorXd::Constant(1, -1.3),
                     Eigen::VectorXd::Constant(1, 4.0));
  // The composed state satisfies the imported revolute joint.
  Workspace ws(m.model);
  const CartesianState s = composeState(m.model, m.joints, Eigen::VectorXd::Constant(1, 0.6),
                                        Eigen::VectorXd::Constant(1, -1.3), Eigen::VectorXd::Constant(1, 4.0));
  setPositions(m.model, ws, s.q);
  Eigen::VectorXd phi, gamma;
  constraintResiduals(m.model, ws, phi);
  EXPECT_LT(phi.cwiseAbs().maxCoeff(), 1e-14);
  setVelocities(m.model, ws, s.v);
  constraintJacobian(m.model, ws);
  EXPECT_LT((ws.jacobian * s.v).cwiseAbs().maxCoeff(), 1e-13);
  constraintGamma(m.model, ws, gamma);
  EXPECT_LT((ws.jacobian * s.vdot - gamma).cwiseAbs().maxCoeff(), 1e-12);  // v̇ is consistent too
}
