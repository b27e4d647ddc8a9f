// The .osim reader: the OpenSim 4.x layout (JointSet, offset frames) gives the same model as
// the nested 1.9-3.x layout, the mass-centre shift, and every rejection names the element,
// its name and what to do (never a crash, never a silently different model).
#include <gtest/gtest.h>

#include <regex>

#include "io/osim_reader.hpp"
#include "multibody/assembly.hpp"
#include "multibody/workspace.hpp"

using namespace girdle;

namespace {

const std::string kDir = std::string(GIRDLE_TEST_DATA) + "/";

/// A 4.x-layout pendulum: rod (COM 0.1 m off its origin) on a joint at the ground origin,
/// pivot 0.5 m above the body origin. `joint` is the joint element.
std::string model4(const std::string& joint, const std::string& extra = "") {
  return R"(<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
  <Model name="pend4">
    <gravity>0 -9.81 0</gravity>
    <Ground name="ground"/>
    <BodySet name="bodyset"><objects>
      <Body name="rod">
        <mass>2</mass>
        <mass_center>0 0.1 0</mass_center>
        <inertia>0.03 0.01 0.03 0 0 0</inertia>
      </Body>
    </objects></BodySet>
    <JointSet name="jointset"><objects>)" +
         joint + R"(</objects></JointSet>)" + extra + R"(
  </Model>
</OpenSimDocument>
)";
}

const std::string kPin4 = R"(
      <PinJoint name="pin">
        <socket_parent_frame>ground_offset</socket_parent_frame>
        <socket_child_frame>rod_offset</socket_child_frame>
        <coordinates><Coordinate name="theta"><default_value>0.3</default_value><range>-2 2</range></Coordinate></coordinates>
        <frames>
          <PhysicalOffsetFrame name="ground_offset"><socket_parent>/ground</socket_parent>
            <translation>0 0 0</translation><orientation>0 0 0</orientation></PhysicalOffsetFrame>
          <PhysicalOffsetFrame name="rod_offset"><socket_parent>/bodyset/rod</socket_parent>
            <translation>0 0.5 0</translation><orientation>0 0 0</orientation></PhysicalOffsetFrame>
        </frames>
      </PinJoint>)";

std::string errorOf(const std::string& xml) {
  try {
    readOsimString(xml, "test.osim");
  } catch (const ModelError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(OsimReader, Layout4xPinJoint) {
  const OsimModel m = readOsimString(model4(kPin4), "pend4.osim");
  ASSERT_EQ(m.model.bodyCount(), 1);
  ASSERT_EQ(m.joints.coordinates.size(), 1u);
  EXPECT_EQ(m.joints.coordinates[0].name, "theta");
  EXPECT_DOUBLE_EQ(m.joints.coordinates[0].range_max, 2.0);
  EXPECT_EQ(m.joints.joints[0].kind, "revolute");
  // At θ = 0.3 about z, the body origin hangs 0.5 m below the pivot along the rotated −y, and
  // the COM is 0.1 m above the origin: COM = 0.4 m from the pivot.
  const double th = 0.3;
  const Vec3 com_expected(0.4 * std::sin(th), -0.4 * std::cos(th), 0.0);
  EXPECT_LT((m.model.body(0).reference.r_GB_G - com_expected).norm(), 1e-14);
  // The OpenSim body frame's origin is 0.5 m from the pivot.
  const BodyFrame os = m.opensimBodyFrame(m.model.body(0).reference, 0);
  EXPECT_LT((os.r_GB_G - Vec3(0.5 * std::sin(th), -0.5 * std::cos(th), 0.0)).norm(), 1e-14);
  EXPECT_DOUBLE_EQ(m.model.gravity_G()[1], -9.81);
  // The composed state at any angle satisfies the model's joints.
  Workspace ws(m.model);
  const CartesianState s = composeState(m.model, m.joints, Eigen::VectorXd::Constant(1, -1.1),
                                        Eigen::VectorXd::Constant(1, 0.7), Eigen::VectorXd::Constant(1, 2.0));
  setPositions(m.model, ws, s.q);
  Eigen::VectorXd phi;
  constraintResiduals(m.model, ws, phi);
  EXPECT_LT(phi.cwiseAbs().maxCoeff(), 1e-14);
  constraintJacobian(m.model, ws);
  EXPECT_LT((ws.jacobian * s.v).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(OsimReader, SinglePinNestedLayout) {
  const OsimModel m = readOsimFile(kDir + "opensim-joint-reaction/SinglePin.osim");
  EXPECT_EQ(m.version, 10902);
  ASSERT_EQ(m.model.bodyCount(), 1);
  EXPECT_LT((m.model.body(0).reference.r_GB_G - Vec3(0, -0.5, 0)).norm(), 1e-15);
  EXPECT_NEAR(m.model.body(0).mass_kg, 0.75, 0);
}

TEST(OsimReader, WeldAndBallJoints) {
  const std::string weld = R"(<WeldJoint name="w"><socket_parent_frame>ground</socket_parent_frame>
      <socket_child_frame>rod</socket_child_frame></WeldJoint>)";
  const OsimModel w = readOsimString(model4(weld), "w.osim");
  EXPECT_EQ(w.joints.joints[0].kind, "weld");
  EXPECT_EQ(w.model.velocityConstraintCount(), 6);
  const std::string ball = R"(<BallJoint name="b"><socket_parent_frame>ground</socket_parent_frame>
      <socket_child_frame>rod</socket_child_frame><coordinates><Coordinate name="x"/><Coordinate name="y"/>
      <Coordinate name="z"/></coordinates></BallJoint>)";
  const OsimModel b = readOsimString(model4(ball), "b.osim");
  EXPECT_EQ(b.joints.joints[0].kind, "spherical");
  EXPECT_EQ(b.model.velocityConstraintCount(), 3);
  EXPECT_EQ(b.joints.coordinates.size(), 3u);
}

TEST(OsimReader, RejectionsNameTheElementAndSayWhatToDo) {
  const auto expectError = [](const std::string& xml, const std::string& pattern) {
    const std::string e = errorOf(xml);
    EXPECT_TRUE(std::regex_search(e, std::regex(pattern))) << "error: " << e << "\nexpected: " << pattern;
  };
  // An unsupported joint type.
  expectError(model4(R"(<SliderJoint name="s"><socket_parent_frame>ground</socket_parent_frame>
      <socket_child_frame>rod</socket_child_frame></SliderJoint>)"),
              "SliderJoint s.*not supported.*WeldJoint, PinJoint, BallJoint, CustomJoint and ScapulothoracicJoint");
  // A spline CustomJoint axis.
  const std::string custom_head = R"(<CustomJoint name="c"><socket_parent_frame>ground</socket_parent_frame>
      <socket_child_frame>rod</socket_child_frame><coordinates><Coordinate name="q"/></coordinates><SpatialTransform>)";
  expectError(model4(custom_head + R"(<TransformAxis name="rotation1"><coordinates>q</coordinates><axis>0 0 1</axis>
      <SimmSpline name="function"/></TransformAxis></SpatialTransform></CustomJoint>)"),
              "CustomJoint c.*rotation1.*SimmSpline.*Constant, LinearFunction and MultiplierFunction");
  // A translation driven by the rotation's coordinate (a coupled coordinate).
  expectError(model4(custom_head + R"(<TransformAxis name="rotation1"><coordinates>q</coordinates><axis>0 0 1</axis>
      <LinearFunction name="function"><coefficients>1 0</coefficients></LinearFunction></TransformAxis>
      <TransformAxis name="translation1"><coordinates>q</coordinates><axis>1 0 0</axis>
      <LinearFunction name="function"><coefficients>1 0</coefficients></LinearFunction></TransformAxis>
      </SpatialTransform></CustomJoint>)"),
              "Coordinate q.*drives 2 transform axes");
  // A coordinate no axis uses.
  expectError(model4(custom_head + R"(</SpatialTransform></CustomJoint>)"),
              "Coordinate q.*drives 0 transform axes.*exactly one axis");
  // OpenSim constraints other than PointConstraint.
  expectError(
      model4(kPin4, R"(<ConstraintSet><objects><CoordinateCouplerConstraint name="cc"/></objects></ConstraintSet>)"),
      "CoordinateCouplerConstraint cc.*PointConstraint only");
  // A body without joint, a missing parent, bad numbers, and broken XML, with their lines.
  expectError(model4(""), "Body rod.*no joint");
  expectError(model4(R"(<PinJoint name="p"><socket_parent_frame>/bodyset/arm</socket_parent_frame>
      <socket_child_frame>rod</socket_child_frame><coordinates><Coordinate name="t"/></coordinates></PinJoint>)"),
              "PinJoint p.*'arm', which is not a body");
  std::string bad = model4(kPin4);
  bad.replace(bad.find("<mass>2</mass>"), 14, "<mass>two</mass>");
  expectError(bad, "Body rod.*mass.*'two' is not a finite number.*line 8");
  expectError("<OpenSimDocument><Model>", "XML");
  expectError(model4(R"(<PinJoint name="p"><socket_parent_frame>ground</socket_parent_frame>
      <socket_child_frame>rod</socket_child_frame><coordinates><Coordinate name="t"><motion_type>translational</motion_type>
      </Coordinate></coordinates></PinJoint>)"),
              "Coordinate t.*'translational' but the coordinate drives a rotation");
}
