// The OpenSim joint-reaction peer test (test_opensim_joint_reaction.cpp) with the models
// imported from their .osim files by io/osim_reader instead of written by hand: the same
// states, the same forward dynamics under gravity, the same comparison and tolerances.
// The state of each frame is composed from the coordinates by the imported joint tree
// (composeState), so this checks the reader's frames, axes and mass-centre shift as well.
#include <gtest/gtest.h>

#include <numbers>

#include "io/osim_reader.hpp"
#include "io/storage.hpp"
#include "multibody/assembly.hpp"
#include "multibody/dynamics.hpp"
#include "multibody/reactions.hpp"
#include "multibody/workspace.hpp"
#include "opensim_compare.hpp"

using namespace girdle;

namespace {

const std::string kDir = std::string(GIRDLE_TEST_DATA) + "/opensim-joint-reaction/";
constexpr double kOpenSimTolerance = 1e-5;

/// The reaction of `joint` on its child, expressed in `frame`: the child body's OpenSim
/// frame (its name), the child joint frame ("<child>_offset") or "ground".
struct Output {
  std::string joint;
  std::string frame;
};

Table reactions(const OsimModel& osim, const Eigen::VectorXd& time, const Eigen::MatrixXd& q, const Eigen::MatrixXd& u,
                const std::vector<Output>& outputs) {
  const Model& model = osim.model;
  const JointCoordinates& jc = osim.joints;
  Table out;
  out.labels = {"time"};
  for (const Output& o : outputs) {
    const TreeJoint& j = jc.joints.at(*jc.findJoint(o.joint));
    for (const char* c : {"fx", "fy", "fz", "mx", "my", "mz", "px", "py", "pz"})
      out.labels.push_back(o.joint + "_on_" + model.body(j.child).name + "_in_" + o.frame + "_" + c);
  }
  out.data.resize(time.size(), static_cast<Eigen::Index>(out.labels.size()));
  Workspace ws(model);
  Eigen::VectorXd phi;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(q.cols());
  for (Eigen::Index f = 0; f < time.size(); ++f) {
    const CartesianState s = composeState(model, jc, q.row(f).transpose(), u.row(f).transpose(), zero);
    setPositions(model, ws, s.q);
    setVelocities(model, ws, s.v);
    constraintResiduals(model, ws, phi);
    EXPECT_LT(phi.cwiseAbs().maxCoeff(), 1e-12) << "frame " << f;
    constraintJacobian(model, ws);
    EXPECT_LT((ws.jacobian * s.v).cwiseAbs().maxCoeff(), 1e-12) << "frame " << f;
    const ForwardDynamicsResult fd = forwardDynamics(model, ws, {});
    out.data(f, 0) = time[f];
    Eigen::Index col = 1;
    for (const Output& o : outputs) {
      const TreeJoint& j = jc.joints.at(*jc.findJoint(o.joint));
      const BodyFrame& child = ws.frames[j.child];
      const Vec3 origin_G = child.pointToGlobal(j.s_CM);
      BodyFrame in;
      const std::string& name = model.body(j.child).name;
      if (o.frame == name)
        in = osim.opensimBodyFrame(child, j.child);
      else if (o.frame == name + "_offset")
        in = BodyFrame{origin_G, child.p_GB, child.R_GB * j.R_CM};
      else if (o.frame != "ground")
        throw std::runtime_error("unknown frame " + o.frame);
      const ReactionWrench w =
          reactionOnBody(model, ws, j.constraint, j.child, fd.multipliers).about(origin_G).expressedIn(in);
      out.data.block<1, 3>(f, col) = w.force_G.transpose();
      out.data.block<1, 3>(f, col + 3) = w.moment_G.transpose();
      out.data.block<1, 3>(f, col + 6) = w.point_G.transpose();
      col += 9;
    }
  }
  return out;
}

}  // namespace

TEST(OpenSimJointReactionOsim, SinglePinImported) {
  const OsimModel osim = readOsimFile(kDir + "SinglePin.osim");
  ASSERT_EQ(osim.model.bodyCount(), 1);
  ASSERT_EQ(osim.joints.coordinates.size(), 1u);
  EXPECT_EQ(osim.joints.joints[0].kind, "revolute");
  EXPECT_DOUBLE_EQ(osim.model.gravity_G()[1], -9.80665);
  const Table states = readStorage(kDir + "SinglePin_states.sto");
  const Table ours = reactions(osim, states.time(), columns(states, {"r1_z"}), columns(states, {"r1_z_u"}),
                               {{"pin1", "rod1"}, {"pin1", "rod1_offset"}, {"pin1", "ground"}});
  reportAndCheck("std_SinglePin_JointReaction_ReactionLoads.sto (imported .osim)",
                 compareWithStandard(ours, readStorage(kDir + "std_SinglePin_JointReaction_ReactionLoads.sto")),
                 kOpenSimTolerance);
  const Table fk = reactions(osim, states.time(), columns(states, {"r1_z"}), columns(states, {"r1_z_u"}),
                             {{"pin1", "rod1"}, {"pin1", "ground"}});
  reportAndCheck(
      "std_SinglePin_JointReaction_ReactionLoads_FrameKeyword.sto (imported .osim)",
      compareWithStandard(fk, readStorage(kDir + "std_SinglePin_JointReaction_ReactionLoads_FrameKeyword.sto")),
      kOpenSimTolerance);
}

TEST(OpenSimJointReactionOsim, DoublePendulum3DImported) {
  const OsimModel osim = readOsimFile(kDir + "DoublePendulum3D.osim");
  ASSERT_EQ(osim.model.bodyCount(), 2);
  ASSERT_EQ(osim.joints.coordinates.size(), 2u);
  // Coordinates from the degree .mot, exact speeds from the .sto (as the hand-built test,
  // whose header explains the end-of-file spline artefact and the two tolerances).
  const Table coordinates = readStorage(kDir + "DoublePendulum3D_states_degrees.mot");
  const Table states = readStorage(kDir + "DoublePendulum3D_states.sto");
  const Eigen::MatrixXd q = columns(coordinates, {"r1_z", "r2_x"}, std::numbers::pi / 180.0);
  const Eigen::MatrixXd u = columns(states, {"r1_z_u", "r2_x_u"});
  const Table ours = reactions(osim, states.time(), q, u, {{"pin1", "rod1"}, {"pin2", "rod2"}});
  const Table standard = readStorage(kDir + "std_DoublePendulum3D_JointReaction_ReactionLoads.sto");
  reportAndCheck("std_DoublePendulum3D (imported .osim), all 302 frames", compareWithStandard(ours, standard), 1e-3);
  const int frames = static_cast<int>((states.time().array() <= 2.9 + 1e-9).count());
  ASSERT_EQ(frames, 291);
  reportAndCheck("std_DoublePendulum3D (imported .osim), t <= 2.9 s", compareWithStandard(ours, standard, frames),
                 kOpenSimTolerance);
}
