// The joints a shoulder model in OpenSim uses, on a small synthetic model (thorax free in
// ground, clavicle on a two-rotation CustomJoint, scapula on a ScapulothoracicJoint and
// closed to the clavicle by a PointConstraint):
//   - the ScapulothoracicJoint's pose against an independent evaluation of OpenSim's map
//     (docs/osim-import.md), and its two constraint rows zero at any coordinates;
//   - composeState's velocities and accelerations against central differences of the poses
//     along a path of the coordinates, for translations, rotations and the ellipsoid step;
//   - the driver rows D_c J_c' = δ_cc' for every joint kind;
//   - the default coordinates assembled onto the PointConstraint;
//   - every element girdle does not import listed in one error, each with its line.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>
#include <regex>

#include "io/osim_reader.hpp"
#include "multibody/assembly.hpp"
#include "multibody/coordinate_assembly.hpp"
#include "multibody/workspace.hpp"

using namespace girdle;

namespace {

std::string axis(const std::string& name, const std::string& coord, const std::string& xyz, const std::string& fn) {
  return "<TransformAxis name=\"" + name + "\"><coordinates>" + coord + "</coordinates><axis>" + xyz + "</axis>" + fn +
         "</TransformAxis>";
}
const std::string kLinear = R"(<LinearFunction name="function"><coefficients>1 0</coefficients></LinearFunction>)";
const std::string kZero = R"(<Constant name="function"><value>0</value></Constant>)";
const std::string kScaledZero =
    R"(<MultiplierFunction name="function"><function><Constant name="function"><value>0</value></Constant></function><scale>1.06</scale></MultiplierFunction>)";

std::string frame(const std::string& name, const std::string& body, const std::string& t, const std::string& o) {
  return "<PhysicalOffsetFrame name=\"" + name + "\"><socket_parent>" + body + "</socket_parent><translation>" + t +
         "</translation><orientation>" + o + "</orientation></PhysicalOffsetFrame>";
}

std::string body(const std::string& name, double mass, const std::string& com) {
  return "<Body name=\"" + name + "\"><mass>" + std::to_string(mass) + "</mass><mass_center>" + com +
         "</mass_center><inertia>0.002 0.003 0.0025 0.0001 0 0.0002</inertia></Body>";
}

std::string coordinate(const std::string& name, double value, bool locked = false) {
  return "<Coordinate name=\"" + name + "\"><default_value>" + std::to_string(value) + "</default_value><locked>" +
         (locked ? "true" : "false") + "</locked></Coordinate>";
}

/// The synthetic shoulder; `extra` goes after the JointSet (e.g. a ConstraintSet).
std::string shoulderModel(const std::string& extra = "", const std::string& extra_joint = "") {
  const std::string thorax =
      R"(<CustomJoint name="ground_thorax"><socket_parent_frame>ground_offset</socket_parent_frame><socket_child_frame>thorax_offset</socket_child_frame><coordinates>)" +
      coordinate("rx", 0.05) + coordinate("ry", -0.04) + coordinate("rz", 0.1) + coordinate("tx", 0.01) +
      coordinate("ty", 1.2) + coordinate("tz", -0.02) + "</coordinates><frames>" +
      frame("ground_offset", "/ground", "0 0 0", "0 0 0") +
      frame("thorax_offset", "/bodyset/thorax", "0 0 0", "0 0 0") + "</frames><SpatialTransform>" +
      axis("rotation1", "rx", "1 0 0", kLinear) + axis("rotation2", "ry", "0 1 0", kLinear) +
      axis("rotation3", "rz", "0 0 1", kLinear) + axis("translation1", "tx", "1 0 0", kLinear) +
      axis("translation2", "ty", "0 1 0", kLinear) + axis("translation3", "tz", "0 0 1", kLinear) +
      "</SpatialTransform></CustomJoint>";
  const std::string sc =
      R"(<CustomJoint name="sternoclavicular"><socket_parent_frame>thorax_sc</socket_parent_frame><socket_child_frame>clavicle_sc</socket_child_frame><coordinates>)" +
      coordinate("clav_prot", -0.3) + coordinate("clav_elev", 0.1) + "</coordinates><frames>" +
      frame("thorax_sc", "/bodyset/thorax", "0.006 0.007 0.027", "0 0 0") +
      frame("clavicle_sc", "/bodyset/clavicle", "0 0 0", "0 0 0") + "</frames><SpatialTransform>" +
      axis("rotation1", "clav_prot", "0.0153 0.9893 -0.1451", kLinear) +
      axis("rotation2", "clav_elev", "-0.9945 0 -0.105", kLinear) + axis("rotation3", "", "0 1 0", kZero) +
      axis("translation1", "", "1 0 0", kScaledZero) + axis("translation2", "", "0 1 0", kScaledZero) +
      axis("translation3", "", "0 0 1", kScaledZero) + "</SpatialTransform></CustomJoint>";
  const std::string st =
      R"(<ScapulothoracicJoint name="scapulothoracic"><socket_parent_frame>thorax_st</socket_parent_frame><socket_child_frame>scapula_st</socket_child_frame><coordinates>)" +
      coordinate("scapula_abduction", -0.31) + coordinate("scapula_elevation", -0.05) +
      coordinate("scapula_upward_rot", 0.2) + coordinate("scapula_winging", 0.12) + "</coordinates><frames>" +
      frame("thorax_st", "/bodyset/thorax", "-0.043 -0.031 0.053", "-0.61 0.19 0.12") +
      frame("scapula_st", "/bodyset/scapula", "-0.056 -0.021 -0.042", "0.3 -0.2 0.1") +
      R"(</frames><thoracic_ellipsoid_radii_x_y_z>0.083 0.2 0.083</thoracic_ellipsoid_radii_x_y_z>
      <scapula_winging_axis_origin>0 0</scapula_winging_axis_origin><scapula_winging_axis_direction>0.2</scapula_winging_axis_direction></ScapulothoracicJoint>)";
  return R"(<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000"><Model name="shoulder"><gravity>0 -9.80665 0</gravity><Ground name="ground"/>
<BodySet name="bodyset"><objects>)" +
         body("thorax", 20.0, "0 -0.15 0") + body("clavicle", 0.2, "-0.014 0.006 0.061") +
         body("scapula", 0.7, "-0.05 -0.035 -0.047") + R"(</objects></BodySet><JointSet name="jointset"><objects>)" +
         thorax + sc + st + extra_joint + "</objects></JointSet>" + extra + "</Model></OpenSimDocument>\n";
}

const std::string kAcClosure = R"(<ConstraintSet><objects><PointConstraint name="AC"><isEnforced>true</isEnforced>
  <socket_body_1>/bodyset/clavicle</socket_body_1><socket_body_2>/bodyset/scapula</socket_body_2>
  <location_body_1>-0.0379 0.0189 0.136</location_body_1><location_body_2>-0.0118 0.0001 -0.0145</location_body_2>
  </PointConstraint></objects></ConstraintSet>)";

Mat3 rot(int axis, double angle) { return Eigen::AngleAxisd(angle, Vec3::Unit(axis)).toRotationMatrix(); }

std::vector<BodyFrame> framesOf(const Model& model, const Eigen::VectorXd& q) {
  Workspace ws(model);
  setPositions(model, ws, q);
  return ws.frames;
}

Eigen::VectorXd randomCoordinates(const OsimModel& m, std::mt19937& rng, double spread) {
  std::uniform_real_distribution<double> u(-spread, spread);
  Eigen::VectorXd x = m.joints.defaultValues();
  for (Eigen::Index i = 0; i < x.size(); ++i)
    x[i] += m.joints.coordinates[static_cast<std::size_t>(i)].rotational ? u(rng) : 0.05 * u(rng);
  return x;
}

}  // namespace

TEST(OsimShoulderJoints, KindsAndCounts) {
  const OsimModel m = readOsimString(shoulderModel(), "shoulder.osim");
  ASSERT_EQ(m.joints.joints.size(), 3u);
  EXPECT_EQ(m.joints.joints[0].kind, "free");
  EXPECT_EQ(m.joints.joints[0].constraint, -1);
  EXPECT_EQ(m.joints.joints[1].kind, "universal");
  EXPECT_EQ(m.joints.joints[2].kind, "scapulothoracic");
  EXPECT_EQ(m.joints.coordinates.size(), 12u);
  // Free 6 + universal 2 + scapulothoracic 4 = 12 degrees of freedom: 4 + 2 joint rows.
  EXPECT_EQ(m.model.velocityConstraintCount(), 6);
  EXPECT_FALSE(m.joints.coordinates[3].rotational);  // tx: metres
  EXPECT_TRUE(m.joints.coordinates[8].rotational);   // scapula_abduction
}

TEST(OsimShoulderJoints, ScapulothoracicPoseIsOpenSimsMap) {
  const OsimModel m = readOsimString(shoulderModel(), "shoulder.osim");
  std::mt19937 rng(7);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(12);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd x = randomCoordinates(m, rng, 0.6);
    const std::vector<BodyFrame> f = framesOf(m.model, composeState(m.model, m.joints, x, zero, zero).q);
    // Independent evaluation: X_thorax_scapula = X_TP · (Rz(π/2)) · X_F_B1 · X_B1_B2 · X_SC⁻¹, with
    // frames in OpenSim body frames (origin at the body origin, not the mass centre).
    const Mat3 R_TP = osimBodyFixedXYZ(Vec3(-0.61, 0.19, 0.12)), R_SC = osimBodyFixedXYZ(Vec3(0.3, -0.2, 0.1));
    const Vec3 p_TP(-0.043, -0.031, 0.053), p_SC(-0.056, -0.021, -0.042);
    const Mat3 R_TF = R_TP * rot(2, M_PI / 2);
    const Mat3 R_FM = rot(0, x[8]) * rot(1, x[9]) * rot(2, x[10]);
    const Vec3 p_FM = Vec3(0.2, 0.083, 0.083).asDiagonal() * R_FM.col(2);  // (rY, rX, rZ): swapped by the quarter turn
    const Mat3 R_FB1 = R_FM * rot(2, -M_PI / 2);
    const Vec3 d(-std::sin(0.2), std::cos(0.2), 0.0);
    const Mat3 R_B1B2 = Eigen::AngleAxisd(x[11], d).toRotationMatrix();
    const Mat3 R_TS = R_TF * R_FB1 * R_B1B2 * R_SC.transpose();
    const Vec3 p_TS = p_TP + R_TF * p_FM - R_TS * p_SC;  // scapula origin in the thorax frame
    const BodyFrame thorax = m.opensimBodyFrame(f[0], 0), scapula = m.opensimBodyFrame(f[2], 2);
    EXPECT_LT((thorax.R_GB.transpose() * scapula.R_GB - R_TS).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((thorax.R_GB.transpose() * (scapula.r_GB_G - thorax.r_GB_G) - p_TS).norm(), 1e-12);
    // The constraint rows vanish at any coordinates.
    Workspace ws(m.model);
    setPositions(m.model, ws, composeState(m.model, m.joints, x, zero, zero).q);
    Eigen::VectorXd phi;
    kinematicResiduals(m.model, ws, phi);
    EXPECT_LT(phi.cwiseAbs().maxCoeff(), 1e-13);
  }
}

TEST(OsimShoulderJoints, VelocitiesAndAccelerationsAreTheDerivativesOfThePoses) {
  const OsimModel m = readOsimString(shoulderModel(), "shoulder.osim");
  std::mt19937 rng(11);
  const int nc = 12;
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd x = randomCoordinates(m, rng, 0.5), xd = Eigen::VectorXd::Random(nc),
                          xdd = Eigen::VectorXd::Random(nc);
    const CartesianState s = composeState(m.model, m.joints, x, xd, xdd);
    // Along x(t) = x + xd t + xdd t²/2: v = d/dt of the poses, v̇ = d/dt of v.
    const double h = 1e-5;
    const auto at = [&](double t) {
      return composeState(m.model, m.joints, x + xd * t + 0.5 * xdd * t * t, xd + xdd * t, xdd);
    };
    const CartesianState a = at(-h), b = at(h);
    const std::vector<BodyFrame> fa = framesOf(m.model, a.q), fb = framesOf(m.model, b.q), f0 = framesOf(m.model, s.q);
    for (int i = 0; i < 3; ++i) {
      const Vec3 v_fd = (fb[i].r_GB_G - fa[i].r_GB_G) / (2 * h);
      const Eigen::AngleAxisd turn(fa[i].R_GB.transpose() * fb[i].R_GB);
      const Vec3 w_fd = turn.angle() * turn.axis() / (2 * h);  // body frame
      EXPECT_LT((v_fd - s.v.segment<3>(6 * i)).norm(), 1e-8) << "body " << i;
      EXPECT_LT((w_fd - s.v.segment<3>(6 * i + 3)).norm(), 1e-8) << "body " << i;
      EXPECT_LT(((b.v - a.v) / (2 * h) - s.vdot).segment<6>(6 * i).norm(), 1e-6) << "body " << i;
    }
  }
}

TEST(OsimShoulderJoints, DriverRowsInvertTheCoordinateMotions) {
  const OsimModel m = readOsimString(shoulderModel(), "shoulder.osim");
  std::mt19937 rng(3);
  const int nc = 12;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(nc);
  const Eigen::VectorXd x = randomCoordinates(m, rng, 0.4);
  Workspace ws(m.model);
  setPositions(m.model, ws, composeState(m.model, m.joints, x, zero, zero).q);
  const Eigen::MatrixXd D = coordinateDriverRows(m.model, ws, m.joints, x);
  Eigen::MatrixXd J(m.model.velocityCoordinateCount(), nc);
  for (int c = 0; c < nc; ++c) J.col(c) = composeState(m.model, m.joints, x, Eigen::VectorXd::Unit(nc, c), zero).v;
  EXPECT_LT((D * J - Eigen::MatrixXd::Identity(nc, nc)).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(OsimShoulderJoints, DefaultCoordinatesAreAssembledOntoThePointConstraint) {
  const OsimModel m = readOsimString(shoulderModel(kAcClosure), "shoulder.osim");
  EXPECT_EQ(m.model.velocityConstraintCount(), 9);  // + 3 rows of the closure
  bool noted = false;
  for (const std::string& w : m.warnings)
    noted = noted || w.find("assembled onto the model's constraints") != std::string::npos;
  EXPECT_TRUE(noted);
  // The reference pose closes every joint and the AC loop.
  Workspace ws(m.model);
  setPositions(m.model, ws, m.model.referencePositions());
  Eigen::VectorXd phi;
  kinematicResiduals(m.model, ws, phi);
  EXPECT_LT(phi.cwiseAbs().maxCoeff(), 1e-12);
  // The free coordinates moved, and the thorax's did not need to.
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(12);
  const CartesianState s = composeState(m.model, m.joints, m.joints.defaultValues(), zero, zero);
  EXPECT_LT((s.q - m.model.referencePositions()).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(OsimShoulderJoints, LockedCoordinatesBecomePartOfTheConstraint) {
  // The generic thoracoscapular model locks the thorax translations: a spherical joint about
  // the translated point.
  std::string xml = shoulderModel();
  for (const char* c : {"tx", "ty", "tz"}) {
    const std::string from = "<Coordinate name=\"" + std::string(c) + "\">";
    const auto at = xml.find(from);
    const auto lock = xml.find("<locked>false</locked>", at);
    xml.replace(lock, 22, "<locked>true</locked>");
  }
  const OsimModel m = readOsimString(xml, "locked.osim");
  EXPECT_EQ(m.joints.joints[0].kind, "spherical");
  Workspace ws(m.model);
  setPositions(m.model, ws, m.model.referencePositions());
  Eigen::VectorXd phi;
  kinematicResiduals(m.model, ws, phi);
  EXPECT_LT(phi.cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(m.model.velocityConstraintCount(), 9);
}

TEST(OsimShoulderJoints, EveryUnsupportedElementIsListedOnce) {
  const std::string slider = R"(<SliderJoint name="slide"><socket_parent_frame>/bodyset/thorax</socket_parent_frame>
    <socket_child_frame>/bodyset/arm</socket_child_frame></SliderJoint>)";
  std::string xml = shoulderModel(R"(<ConstraintSet><objects><CoordinateCouplerConstraint name="cc"/>
    <WeldConstraint name="weld"/></objects></ConstraintSet>)",
                                  slider);
  xml.replace(xml.find("</objects></BodySet>"), 0, body("arm", 1.0, "0 0 0"));
  const std::string origin = "<scapula_winging_axis_origin>0 0";
  xml.replace(xml.find(origin), origin.size(), "<scapula_winging_axis_origin>0.01 0");
  std::string e;
  try {
    readOsimString(xml, "many.osim");
  } catch (const ModelError& err) {
    e = err.what();
  }
  EXPECT_TRUE(std::regex_search(e, std::regex("^OpenSim model: 4 element\\(s\\) girdle does not import"))) << e;
  for (const char* expected : {"line [0-9]+: ScapulothoracicJoint scapulothoracic, field 'scapula_winging_axis_origin'",
                               "line [0-9]+: SliderJoint slide, field 'type': is not supported",
                               "line [0-9]+: CoordinateCouplerConstraint cc", "line [0-9]+: WeldConstraint weld"})
    EXPECT_TRUE(std::regex_search(e, std::regex(expected))) << "missing '" << expected << "' in\n" << e;
  EXPECT_NE(e.find("many.osim"), std::string::npos);
}
