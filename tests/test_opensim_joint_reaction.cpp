// girdle's joint reactions against OpenSim's JointReaction analysis on the two pendulums of
// opensim-core's testJointReactions (data and origin: tests/data/opensim-joint-reaction/).
//
// What OpenSim does per frame of the states file (shared/peers/opensim-joint-reaction/README.md):
// set q and u, compute the accelerations by forward dynamics with gravity as the only
// force, and report the reaction that each joint applies to its child body: the force and
// the moment about the origin of the joint's child frame, re-expressed (rotation only) in a
// named frame, plus that origin's position measured from the named frame's origin in its
// axes. Columns are <joint>_on_<body>_in_<frame>_{fx,fy,fz,mx,my,mz,px,py,pz}.
//
// girdle does the same with its own machinery: the pose and velocity of each rod are built
// from the joint angles and rates (each rod turned about its pin axis, fixed in the parent,
// through the pivot, which is how OpenSim's CustomJoint maps its coordinate), then
// forwardDynamics gives the multipliers and reactionOnBody the wrench on the child.
//
// Speeds. SinglePin: the `_u` columns of SinglePin_states.sto, as OpenSim uses them.
// DoublePendulum3D: OpenSim reads the coordinates from DoublePendulum3D_states_degrees.mot
// (degrees) and re-derives the speeds by spline differentiation; we read the same
// coordinates and take the exact speeds of DoublePendulum3D_states.sto, which the peer
// README estimates to agree with OpenSim's to about 2e-7 rad/s. That holds except over the
// last few frames (below).
//
// Comparison, as OpenSim's Storage::compareColumnRMS: per column,
// RMS = sqrt(Σ (ours − std)² / (N − 1)) over the N frames of the states file, the standard
// taken at each state time (the std files hold the same times; the 2e-14 s duplicate knot
// at t = 3 is matched to the nearest standard row). OpenSim's own tolerance is 1e-5 (N, N m,
// m) on every column.
//
// The end of DoublePendulum3D. OpenSim's spline speeds go wrong over the last few frames:
// the states end with two knots 2e-14 s apart (t = 2.99999999999998 and 3), and the
// interpolating spline through them rings back from t = 3 with alternating sign, decaying
// about 2.5x per frame (speed errors of 3.7e-4 rad/s at t = 3, 1e-6 at t = 2.94). The
// DoublePendulum3DSpeedsImpliedByStandard test shows that this is all there is: per frame,
// the two speeds that best explain the standard's 18 columns reproduce all of them to
// about 1e-14 (5e-10 at the frame at rest, where u cannot be fitted), so girdle and OpenSim
// agree to round-off for the same (q, u). Hence the exact-speed comparison is asserted at
// OpenSim's 1e-5 up to t = 2.9 s and at 1e-3 (the project's acceptance level) over all
// frames.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "io/model_reader.hpp"
#include "io/storage.hpp"
#include "multibody/assembly.hpp"
#include "multibody/dynamics.hpp"
#include "multibody/reactions.hpp"
#include "multibody/revolute_joint.hpp"
#include "multibody/workspace.hpp"
#include "opensim_compare.hpp"

using namespace girdle;

namespace {

const std::string kDir = std::string(GIRDLE_TEST_DATA) + "/opensim-joint-reaction/";

/// OpenSim's tolerance in testJointReactions (absolute RMS per column).
constexpr double kOpenSimTolerance = 1e-5;

/// An OpenSim pin: a girdle revolute joint driven by one coordinate (angle in rad, rate in
/// rad/s). The joint's parent must come earlier in the list than the joint's child.
struct Pin {
  std::string joint;
  std::string coordinate;
};

/// What the rotation of one pin acts on, read from the model: the pivot on each side, the
/// axis in the parent and the child's orientation relative to the parent at angle zero.
struct PinGeometry {
  int constraint = 0;
  int parent = kGround;
  int child = 0;
  Vec3 s_P = Vec3::Zero();   // pivot in the parent frame
  Vec3 s_C = Vec3::Zero();   // pivot in the child frame (origin of OpenSim's child joint frame)
  Vec3 h_P = Vec3::UnitZ();  // axis in the parent frame (unit)
  Mat3 R_PC0 = Mat3::Identity();
};

BodyFrame referenceFrame(const Model& model, int body) {
  return body == kGround ? BodyFrame{} : model.body(body).reference;
}

PinGeometry pinGeometry(const Model& model, const std::string& joint) {
  const auto k = model.findConstraint(joint);
  if (!k) throw std::runtime_error("the model has no joint " + joint);
  const auto* rev = dynamic_cast<const RevoluteJoint*>(&model.constraint(*k));
  if (!rev) throw std::runtime_error("joint " + joint + " is not revolute");
  PinGeometry g;
  g.constraint = *k;
  g.parent = rev->bodyA();
  g.child = rev->bodyB();
  const BodyFrame fp = referenceFrame(model, g.parent);
  const BodyFrame fc = referenceFrame(model, g.child);
  // The reaction point is the parent-side pivot; at the reference pose the child-side pivot
  // is the same global point (the model file makes them coincide exactly).
  const Vec3 pivot_G = rev->reactionPoint_G(fp, fc);
  g.s_P = fp.R_GB.transpose() * (pivot_G - fp.r_GB_G);
  g.s_C = fc.R_GB.transpose() * (pivot_G - fc.r_GB_G);
  g.h_P = rev->axisOnA();
  g.R_PC0 = fp.R_GB.transpose() * fc.R_GB;
  return g;
}

struct State {
  Eigen::VectorXd q;  // 7 per body
  Eigen::VectorXd v;  // 6 per body: ṙ (global), ω' (body)
};

/// Pose and velocity of every body from the pin angles and rates (OpenSim's CustomJoint map:
/// R_C = R_P Rot(θ, h_P) R_PC0, and the pivots meet).
State chainState(const Model& model, const std::vector<PinGeometry>& pins, const std::vector<double>& angle,
                 const std::vector<double>& rate) {
  const int n = model.bodyCount();
  std::vector<Mat3> R(n, Mat3::Identity());
  std::vector<Vec3> r(n, Vec3::Zero()), rdot(n, Vec3::Zero()), w(n, Vec3::Zero());  // w: global
  for (std::size_t j = 0; j < pins.size(); ++j) {
    const PinGeometry& g = pins[j];
    const bool ground = g.parent == kGround;
    const Mat3 R_P = ground ? Mat3::Identity() : R[g.parent];
    const Vec3 r_P = ground ? Vec3::Zero() : r[g.parent];
    const Vec3 v_P = ground ? Vec3::Zero() : rdot[g.parent];
    const Vec3 w_P = ground ? Vec3::Zero() : w[g.parent];
    const int c = g.child;
    R[c] = R_P * Eigen::AngleAxisd(angle[j], g.h_P).toRotationMatrix() * g.R_PC0;
    w[c] = w_P + rate[j] * (R_P * g.h_P);
    const Vec3 arm_P = R_P * g.s_P;   // parent origin → pivot
    const Vec3 arm_C = R[c] * g.s_C;  // child origin → pivot
    r[c] = r_P + arm_P - arm_C;
    rdot[c] = v_P + w_P.cross(arm_P) - w[c].cross(arm_C);
  }
  State s{Eigen::VectorXd(7 * n), Eigen::VectorXd(6 * n)};
  for (int i = 0; i < n; ++i) {
    s.q.segment<3>(7 * i) = r[i];
    s.q.segment<4>(7 * i + 3) = eulerParametersFromMatrix(R[i]);
    s.v.segment<3>(6 * i) = rdot[i];
    s.v.segment<3>(6 * i + 3) = R[i].transpose() * w[i];
  }
  return s;
}

/// One requested output: the reaction of `joint` on its child, expressed in `frame`
/// ("ground", the child body's name, or "<child>_offset" for the joint's child frame).
struct Output {
  std::string joint;
  std::string frame;
};

/// The JointReaction table girdle computes for the given per-frame angles and rates.
Table computeReactions(const Model& model, const std::vector<Pin>& pin_names, const Eigen::VectorXd& time,
                       const Eigen::MatrixXd& angles, const Eigen::MatrixXd& rates,
                       const std::vector<Output>& outputs) {
  std::vector<PinGeometry> pins;
  for (const Pin& p : pin_names) pins.push_back(pinGeometry(model, p.joint));
  const auto geometryOf = [&](const std::string& joint) -> const PinGeometry& {
    for (std::size_t j = 0; j < pins.size(); ++j)
      if (pin_names[j].joint == joint) return pins[j];
    throw std::runtime_error("no pin " + joint);
  };

  Table out;
  out.labels = {"time"};
  for (const Output& o : outputs) {
    const std::string body = model.body(geometryOf(o.joint).child).name;
    for (const char* q : {"fx", "fy", "fz", "mx", "my", "mz", "px", "py", "pz"})
      out.labels.push_back(o.joint + "_on_" + body + "_in_" + o.frame + "_" + q);
  }
  out.data.resize(time.size(), static_cast<Eigen::Index>(out.labels.size()));

  Workspace ws(model);
  Eigen::VectorXd phi;
  for (Eigen::Index f = 0; f < time.size(); ++f) {
    std::vector<double> angle(pins.size()), rate(pins.size());
    for (std::size_t j = 0; j < pins.size(); ++j) {
      angle[j] = angles(f, static_cast<Eigen::Index>(j));
      rate[j] = rates(f, static_cast<Eigen::Index>(j));
    }
    const State s = chainState(model, pins, angle, rate);
    setPositions(model, ws, s.q);
    setVelocities(model, ws, s.v);
    // The composed state must satisfy the model's constraints (a check of the model file
    // against the pin kinematics as much as of the composition).
    constraintResiduals(model, ws, phi);
    EXPECT_LT(phi.cwiseAbs().maxCoeff(), 1e-12) << "frame " << f;
    constraintJacobian(model, ws);
    EXPECT_LT((ws.jacobian * s.v).cwiseAbs().maxCoeff(), 1e-12) << "frame " << f;

    const ForwardDynamicsResult fd = forwardDynamics(model, ws, {});
    out.data(f, 0) = time[f];
    Eigen::Index col = 1;
    for (const Output& o : outputs) {
      const PinGeometry& g = geometryOf(o.joint);
      const BodyFrame& child = ws.frames[g.child];
      const Vec3 child_joint_origin_G = child.pointToGlobal(g.s_C);
      BodyFrame in;  // ground by default
      if (o.frame == model.body(g.child).name) {
        in = child;
      } else if (o.frame == model.body(g.child).name + "_offset") {
        // The child joint frame: at the child pivot, axes of the child body (the pendulums'
        // child <orientation> is 0 0 0).
        in = BodyFrame{child_joint_origin_G, child.p_GB, child.R_GB};
      } else if (o.frame != "ground") {
        throw std::runtime_error("unknown frame " + o.frame);
      }
      const ReactionWrench w =
          reactionOnBody(model, ws, g.constraint, g.child, fd.multipliers).about(child_joint_origin_G).expressedIn(in);
      for (int i = 0; i < 3; ++i) out.data(f, col + i) = w.force_G[i];
      for (int i = 0; i < 3; ++i) out.data(f, col + 3 + i) = w.moment_G[i];
      for (int i = 0; i < 3; ++i) out.data(f, col + 6 + i) = w.point_G[i];
      col += 9;
    }
  }
  return out;
}

}  // namespace

TEST(OpenSimJointReaction, SinglePin) {
  const Model model = readModelFile(kDir + "SinglePin.yaml");
  const Table states = readStorage(kDir + "SinglePin_states.sto");
  ASSERT_FALSE(states.in_degrees);  // a legacy .sto: radians
  ASSERT_EQ(states.rows(), 302);

  // The SinglePin setup: joint pin1 three times, on the child, in rod1, pin1/rod1_offset, ground.
  const Table ours =
      computeReactions(model, {{"pin1", "r1_z"}}, states.time(), columns(states, {"r1_z"}), columns(states, {"r1_z_u"}),
                       {{"pin1", "rod1"}, {"pin1", "rod1_offset"}, {"pin1", "ground"}});
  writeStorage(::testing::TempDir() + "girdle_SinglePin_JointReaction_ReactionLoads.sto", ours, "Joint Reaction Loads");

  // The first frame by hand (peer README): r1_z = 1 rad at rest, COM 0.5 m from the pivot.
  const double m = 0.75, g = 9.80665, l = 0.5, I = 0.025, q0 = 1.0;
  const double alpha = -m * g * l * std::sin(q0) / (I + m * l * l);
  const Vec3 a_com(l * alpha * std::cos(q0), l * alpha * std::sin(q0), 0.0);  // r = l (sin q, -cos q, 0)
  const Vec3 f_expected = m * (a_com - Vec3(0.0, -g, 0.0));
  const int fx = ours.column("pin1_on_rod1_in_ground_fx");
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(ours.data(0, fx + i), f_expected[i], 1e-12);

  // This standard went through a spreadsheet (about 10 significant digits), so its floor is
  // about 1e-9; far below OpenSim's 1e-5.
  reportAndCheck("std_SinglePin_JointReaction_ReactionLoads.sto",
                 compareWithStandard(ours, readStorage(kDir + "std_SinglePin_JointReaction_ReactionLoads.sto")),
                 kOpenSimTolerance);
}

TEST(OpenSimJointReaction, SinglePinFrameKeyword) {
  // The FrameKeyword standard (`child` = rod1, and ground), written at full precision.
  const Model model = readModelFile(kDir + "SinglePin.yaml");
  const Table states = readStorage(kDir + "SinglePin_states.sto");
  const Table ours = computeReactions(model, {{"pin1", "r1_z"}}, states.time(), columns(states, {"r1_z"}),
                                      columns(states, {"r1_z_u"}), {{"pin1", "rod1"}, {"pin1", "ground"}});
  const Table standard = readStorage(kDir + "std_SinglePin_JointReaction_ReactionLoads_FrameKeyword.sto");
  EXPECT_EQ(standard.columns(), 19);
  reportAndCheck("std_SinglePin_JointReaction_ReactionLoads_FrameKeyword.sto", compareWithStandard(ours, standard),
                 kOpenSimTolerance);
}

namespace {

/// The DoublePendulum3D inputs: coordinates from the degree .mot (as OpenSim), exact speeds
/// from the radian .sto.
struct DoublePendulumInputs {
  Model model;
  Eigen::VectorXd time;
  Eigen::MatrixXd angles;  // r1_z, r2_x (rad)
  Eigen::MatrixXd rates;   // r1_z_u, r2_x_u (rad/s)
  Table standard;
};

DoublePendulumInputs doublePendulumInputs() {
  const Table coordinates = readStorage(kDir + "DoublePendulum3D_states_degrees.mot");
  EXPECT_TRUE(coordinates.in_degrees);  // a legacy .mot: degrees
  const Table states = readStorage(kDir + "DoublePendulum3D_states.sto");
  EXPECT_FALSE(states.in_degrees);
  EXPECT_EQ(states.rows(), 302);
  EXPECT_EQ(coordinates.rows(), states.rows());
  EXPECT_LT((coordinates.time() - states.time()).cwiseAbs().maxCoeff(), 1e-12);
  const std::vector<std::string> q_labels = {"r1_z", "r2_x"};
  DoublePendulumInputs in{readModelFile(kDir + "DoublePendulum3D.yaml"), states.time(),
                          columns(coordinates, q_labels, std::numbers::pi / 180.0),
                          columns(states, {"r1_z_u", "r2_x_u"}),
                          readStorage(kDir + "std_DoublePendulum3D_JointReaction_ReactionLoads.sto")};
  // The degree file is the radian file printed in degrees: the two agree to round-off.
  EXPECT_LT((in.angles - columns(states, q_labels)).cwiseAbs().maxCoeff(), 1e-12);
  return in;
}

const std::vector<Pin> kDoublePendulumPins = {{"pin1", "r1_z"}, {"pin2", "r2_x"}};
const std::vector<Output> kDoublePendulumOutputs = {{"pin1", "rod1"}, {"pin2", "rod2"}};

}  // namespace

TEST(OpenSimJointReaction, DoublePendulum3D) {
  const DoublePendulumInputs in = doublePendulumInputs();
  const Table ours =
      computeReactions(in.model, kDoublePendulumPins, in.time, in.angles, in.rates, kDoublePendulumOutputs);
  writeStorage(::testing::TempDir() + "girdle_DoublePendulum3D_JointReaction_ReactionLoads.sto", ours,
               "Joint Reaction Loads");
  // All frames: the last few carry OpenSim's spline-speed artefact (see the top of this file).
  reportAndCheck("std_DoublePendulum3D_JointReaction_ReactionLoads.sto, all 302 frames",
                 compareWithStandard(ours, in.standard), 1e-3);
  // Up to t = 2.9 s (the first 291 frames), at OpenSim's tolerance.
  const int frames = static_cast<int>((in.time.array() <= 2.9 + 1e-9).count());
  ASSERT_EQ(frames, 291);
  reportAndCheck("std_DoublePendulum3D_JointReaction_ReactionLoads.sto, t <= 2.9 s",
                 compareWithStandard(ours, in.standard, frames), kOpenSimTolerance);
}

TEST(OpenSimJointReaction, DoublePendulum3DSpeedsImpliedByStandard) {
  // Per frame, find the speeds u* for which girdle reproduces the standard (Gauss-Newton on
  // 18 columns, 2 unknowns), and check that u* explains the standard to round-off and stays
  // close to the exact speeds. At rest (frame 0) the reactions do not depend on u to first
  // order, so there the exact speeds must already do.
  const DoublePendulumInputs in = doublePendulumInputs();
  const Table& standard = in.standard;
  double worst_residual = 0.0, worst_residual_t = 0.0, worst_offset = 0.0, worst_offset_t = 0.0;
  for (Eigen::Index f = 0; f < in.time.size(); ++f) {
    const int row = standard.nearestRow(in.time[f]);
    const auto misfit = [&](const Eigen::MatrixXd& u) {
      const Table o = computeReactions(in.model, kDoublePendulumPins, in.time.segment(f, 1), in.angles.row(f), u,
                                       kDoublePendulumOutputs);
      Eigen::VectorXd d(standard.columns() - 1);
      for (int c = 1; c < standard.columns(); ++c)
        d[c - 1] = o.data(0, o.column(standard.labels[c])) - standard.data(row, c);
      return d;
    };
    Eigen::MatrixXd u = in.rates.row(f);
    Eigen::VectorXd d = misfit(u);
    if (in.rates.row(f).norm() > 1e-3) {
      for (int iteration = 0; iteration < 4; ++iteration) {
        Eigen::MatrixXd J(d.size(), 2);
        for (int j = 0; j < 2; ++j) {
          Eigen::MatrixXd up = u;
          up(0, j) += 1e-6;
          J.col(j) = (misfit(up) - d) / 1e-6;
        }
        u -= J.colPivHouseholderQr().solve(d).transpose();
        d = misfit(u);
      }
    }
    const double offset = (u - in.rates.row(f)).cwiseAbs().maxCoeff();
    if (d.cwiseAbs().maxCoeff() > worst_residual) {
      worst_residual = d.cwiseAbs().maxCoeff();
      worst_residual_t = in.time[f];
    }
    if (offset > worst_offset) {
      worst_offset = offset;
      worst_offset_t = in.time[f];
    }
    // Round-off of a 20-digit standard is ~1e-14 N; the frame at rest shows 5e-10 N (OpenSim's
    // spline through the coordinates need not return them exactly), hence 1e-8.
    EXPECT_LT(d.cwiseAbs().maxCoeff(), 1e-8) << "t = " << in.time[f];
  }
  std::cout << "[ DoublePendulum3D ] with the speeds implied by the standard, worst |girdle - std| = " << worst_residual
            << " N at t = " << worst_residual_t << " s; largest implied speed offset " << worst_offset
            << " rad/s at t = " << worst_offset_t << " s\n";
  EXPECT_LT(worst_offset, 1e-3);
}
