// Tests of the model file reader (io/model_reader): the Quental et al. (2012) model loads
// with the paper's counts and meets every joint at its reference pose, and every kind of
// malformed file gives a ModelError naming the element, the field and the right line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "io/model_reader.hpp"
#include "multibody/assembly.hpp"
#include "multibody/euler_parameters.hpp"
#include "multibody/kinematic_analysis.hpp"
#include "multibody/ligament_constraint.hpp"
#include "multibody/point_on_ellipsoid.hpp"

namespace girdle {
namespace {

const std::string kQuentalPath = std::string(GIRDLE_SOURCE_DIR) + "/models/quental2012.yaml";
// The paper's form as printed (models/quental2012/README.md: configuration 'paper').
const std::string kQuentalPaperPath = std::string(GIRDLE_SOURCE_DIR) + "/models/quental2012-paper.yaml";

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

BodyFrame referenceFrame(const Model& model, int body) {
  return body == kGround ? BodyFrame{} : model.body(body).reference;
}

// ---- the Quental et al. (2012) model --------------------------------------------------------

TEST(QuentalModel, LoadsWithThePapersCounts) {
  const Model model = readModelFile(kQuentalPath);
  EXPECT_EQ(model.name(), "quental2012");
  EXPECT_EQ(model.bodyCount(), 7);
  EXPECT_EQ(model.positionCoordinateCount(), 49);
  // The paper's 40 constraints and 9 degrees of freedom: the conoid ligament is a force
  // element (one row in the dynamics, none in the kinematics).
  EXPECT_EQ(model.kinematicConstraintCount() + model.bodyCount(), 40);
  EXPECT_EQ(model.nominalDegreesOfFreedom(), 9);
  EXPECT_EQ(model.forceElementRowCount(), 1);
  const auto conoid = model.findConstraint("CONOID");
  ASSERT_TRUE(conoid);
  EXPECT_FALSE(model.constraint(*conoid).constrainsMotion());
  EXPECT_EQ(model.kinematicRowMask()[model.rowOffset(*conoid)], 0.0);
  const std::vector<std::string> names = {"Thorax", "RibCage", "Clavicle", "Scapula", "Humerus", "Ulna", "Radius"};
  for (int i = 0; i < 7; ++i) EXPECT_EQ(model.body(i).name, names[static_cast<std::size_t>(i)]);
  EXPECT_EQ(model.landmarks().size(), 29u);  // Table 6's 21, the conoid's two and six ISB landmarks (estimated)
  EXPECT_EQ(model.constraints().size(), 10u);
  EXPECT_EQ(model.gravity_G(), Vec3(0.0, -9.80665, 0.0));

  const Model paper = readModelFile(kQuentalPaperPath);
  EXPECT_EQ(paper.name(), "quental2012-paper");
  EXPECT_EQ(paper.positionConstraintCount(), 40);
  EXPECT_EQ(paper.nominalDegreesOfFreedom(), 9);
  EXPECT_EQ(paper.forceElementRowCount(), 0);
  EXPECT_EQ(paper.constraints().size(), 9u);  // no ligament
  EXPECT_EQ(paper.landmarks().size(), 27u);   // Table 6's 21 and six ISB landmarks (estimated)
}

TEST(QuentalModel, MassesAndInertiaOfTable1) {
  const Model model = readModelFile(kQuentalPath);
  const Body& humerus = model.body(*model.findBody("Humerus"));
  EXPECT_DOUBLE_EQ(humerus.mass_kg, 2.16);
  EXPECT_DOUBLE_EQ(humerus.inertia_B(0, 0), 0.01922569);
  EXPECT_DOUBLE_EQ(humerus.inertia_B(1, 1), 0.00392116);
  EXPECT_DOUBLE_EQ(humerus.inertia_B(2, 2), 0.0204860);
  EXPECT_NEAR(model.totalMass(), 0.12784 + 0.94898 + 2.16 + 0.94883 + 0.58117, 1e-12);
  // Thorax and rib cage have no mass in the paper; the file gives 0 and the model says so.
  const auto& warnings = model.warnings();
  for (const char* body : {"Thorax", "RibCage"})
    EXPECT_TRUE(std::any_of(warnings.begin(), warnings.end(), [&](const std::string& w) {
      return w.find(body) != std::string::npos && w.find("massless") != std::string::npos;
    })) << body;
  for (const auto& w : warnings) EXPECT_EQ(w.find("moves freely"), std::string::npos) << w;
}

TEST(QuentalModel, BodyFramesFollowTable3Columns) {
  // Global landmark positions from reference/quental2012/CHECK.txt (check 2), which uses
  // p_G = COM + [x y z] p_B with the Table 3 axes as the columns (the paper's pose: the
  // default model seats the scapula on its fitted rib cage).
  const Model model = readModelFile(kQuentalPaperPath);
  const auto global = [&](const std::string& body, const std::string& name) {
    const Landmark& l = model.landmarks().at(static_cast<std::size_t>(*model.findLandmark(body, name)));
    return model.body(l.body).reference.pointToGlobal(l.p_BL_B);
  };
  EXPECT_LT((global("Humerus", "GH") - Vec3(-0.063801, 0.027840, 0.180770)).norm(), 2e-6);
  EXPECT_LT((global("Ulna", "US") - Vec3(0.212434, -0.273218, 0.237051)).norm(), 2e-6);
  EXPECT_LT((global("Radius", "RS") - Vec3(0.230026, -0.255365, 0.205603)).norm(), 2e-6);
  EXPECT_LT((global("Scapula", "AI") - Vec3(-0.166348, -0.081162, 0.106805)).norm(), 2e-6);
}

TEST(QuentalModel, ReferencePoseMeetsEveryJoint) {
  for (const std::string& path : {kQuentalPath, kQuentalPaperPath}) {
    const Model model = readModelFile(path);
    for (const auto& c : model.constraints()) {
      std::vector<double> phi(static_cast<std::size_t>(c->rows()));
      c->residual(referenceFrame(model, c->bodyA()), referenceFrame(model, c->bodyB()), phi.data());
      for (double r : phi) EXPECT_LT(std::abs(r), 5e-5) << path << ": " << c->name() << " (" << c->kind() << ")";
    }
  }
}

// The default model's rib cage is fitted to bone-pin scapula poses (models/quental2012/README.md
// section 4.2): a different ellipsoid from the paper's, with the reference scapula on it.
TEST(QuentalModel, FittedRibCageEllipsoidCarriesTheReferenceScapula) {
  const Model model = readModelFile(kQuentalPath);
  for (const char* name : {"TS_proj", "AI_proj"}) {
    const auto k = model.findConstraint(name);
    ASSERT_TRUE(k) << name;
    const auto* contact = dynamic_cast<const PointOnEllipsoid*>(&model.constraint(*k));
    ASSERT_NE(contact, nullptr) << name;
    const Ellipsoid& e = contact->ellipsoid();
    // Not the paper's derived ellipsoid (0.0768, 0.0972, 0.2174 m about the rib-cage COM).
    EXPECT_GT((e.semi_axes - Vec3(0.0768047, 0.0971756, 0.2174503)).norm(), 0.01);
    EXPECT_GT(e.centre_A.norm(), 0.01);
    EXPECT_EQ(e.axes_A, Mat3::Identity());
    double phi = 0.0;
    contact->residual(referenceFrame(model, contact->bodyA()), referenceFrame(model, contact->bodyB()), &phi);
    EXPECT_LT(std::abs(phi), 1e-6) << name;
  }
}

TEST(QuentalModel, RibCageEllipsoid) {
  const Model model = readModelFile(kQuentalPaperPath);
  for (const char* name : {"TS_proj", "AI_proj"}) {
    const auto k = model.findConstraint(name);
    ASSERT_TRUE(k) << name;
    const auto* contact = dynamic_cast<const PointOnEllipsoid*>(&model.constraint(*k));
    ASSERT_NE(contact, nullptr) << name;
    EXPECT_EQ(model.body(contact->bodyA()).name, "RibCage");
    EXPECT_EQ(model.body(contact->bodyB()).name, "Scapula");
    const Ellipsoid& e = contact->ellipsoid();
    // reference/quental2012/CHECK.txt check 3(b) suggests 0.0768, 0.0972, 0.2174 m.
    EXPECT_NEAR(e.semi_axes.x(), 0.0768, 1e-4);
    EXPECT_NEAR(e.semi_axes.y(), 0.0972, 1e-4);
    EXPECT_NEAR(e.semi_axes.z(), 0.2174, 1e-4);
    EXPECT_EQ(e.centre_A, Vec3::Zero());
    EXPECT_EQ(e.axes_A, Mat3::Identity());
    // The contact point is (almost exactly) on the surface.
    double phi = 0.0;
    contact->residual(referenceFrame(model, contact->bodyA()), referenceFrame(model, contact->bodyB()), &phi);
    EXPECT_LT(std::abs(phi), 1e-6) << name;
  }
}

TEST(QuentalModel, FileSaysItIsGenerated) {
  const std::string text = readText(kQuentalPath);
  EXPECT_NE(text.find("GENERATED by scripts/make_quental2012_model.py"), std::string::npos);
  EXPECT_NE(text.find("do not edit"), std::string::npos);
}

// ---- error reporting ------------------------------------------------------------------------

// A small valid model; the tests below change one line at a time, so line numbers are fixed.
const std::vector<std::string> kTiny = {
    "name: tiny",                                     // 1
    "bodies:",                                        // 2
    "  - name: Arm",                                  // 3
    "    mass_kg: 1.5",                               // 4
    "    inertia: {principal: [0.01, 0.01, 0.002]}",  // 5
    "    position_m: [0, -0.2, 0]",                   // 6
    "    axes:",                                      // 7
    "      x: [1, 0, 0]",                             // 8
    "      y: [0, 1, 0]",                             // 9
    "      z: [0, 0, 1]",                             // 10
    "    landmarks:",                                 // 11
    "      top: [0, 0.2, 0]",                         // 12
    "      bottom: [0, -0.2, 0]",                     // 13
    "joints:",                                        // 14
    "  - name: shoulder",                             // 15
    "    type: spherical",                            // 16
    "    parent: ground",                             // 17
    "    parent_point: [0, 0, 0]",                    // 18
    "    child: Arm",                                 // 19
    "    child_point: top",                           // 20
};

std::string text(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

/// kTiny with 1-based line n replaced (an empty replacement deletes the line's content).
std::string tinyWith(int n, const std::string& replacement) {
  auto lines = kTiny;
  lines.at(static_cast<std::size_t>(n - 1)) = replacement;
  return text(lines);
}

/// kTiny with lines appended.
std::string tinyPlus(const std::vector<std::string>& extra) {
  auto lines = kTiny;
  lines.insert(lines.end(), extra.begin(), extra.end());
  return text(lines);
}

struct Caught {
  bool thrown = false;
  std::string element, field, file, what;
  int line = -1;
};

Caught readError(const std::string& yaml) {
  Caught c;
  try {
    readModelString(yaml, "inline.yaml");
  } catch (const ModelError& e) {
    c = {true, e.element(), e.field(), e.file(), e.what(), e.line()};
  }
  return c;
}

void expectError(const std::string& yaml, const std::string& element, const std::string& field, int line,
                 const std::string& words = {}) {
  const Caught c = readError(yaml);
  ASSERT_TRUE(c.thrown) << "no error for:\n" << yaml;
  EXPECT_EQ(c.element, element) << c.what;
  EXPECT_EQ(c.field, field) << c.what;
  EXPECT_EQ(c.line, line) << c.what;
  EXPECT_EQ(c.file, "inline.yaml") << c.what;
  // The message carries all of it.
  EXPECT_NE(c.what.find(element), std::string::npos) << c.what;
  if (!field.empty()) {
    EXPECT_NE(c.what.find("'" + field + "'"), std::string::npos) << c.what;
  }
  EXPECT_NE(c.what.find("inline.yaml line " + std::to_string(line)), std::string::npos) << c.what;
  if (!words.empty()) {
    EXPECT_NE(c.what.find(words), std::string::npos) << c.what;
  }
}

TEST(ModelReader, TinyModelIsValid) {
  const Model model = readModelString(text(kTiny), "inline.yaml");
  EXPECT_EQ(model.bodyCount(), 1);
  EXPECT_EQ(model.positionConstraintCount(), 4);
  EXPECT_EQ(model.gravity_G(), Vec3(0.0, -9.80665, 0.0));  // the documented default
  EXPECT_EQ(model.body(0).reference.r_GB_G, Vec3(0.0, -0.2, 0.0));
}

TEST(ModelReader, YamlSyntaxError) {
  expectError(tinyWith(4, "    mass_kg: 1.5: 2"), "model file", "", 4, "YAML syntax error");
  expectError(tinyWith(9, "\ty: [0, 1, 0]"), "model file", "", 9, "YAML syntax error");
}

TEST(ModelReader, MissingRequiredKey) {
  expectError(tinyWith(4, ""), "body Arm", "mass_kg", 3, "missing required key 'mass_kg'");
  expectError(tinyWith(10, ""), "body Arm", "axes.z", 7, "missing required key 'z'");
  expectError(tinyWith(1, ""), "model", "name", 2, "missing required key 'name'");
  expectError(tinyWith(18, ""), "joint shoulder", "parent_point", 15);
  expectError(tinyWith(3, "  - nam: Arm"), "body #1", "nam", 3, "did you mean 'name'?");
}

TEST(ModelReader, UnknownKey) {
  expectError(tinyWith(4, "    mas_kg: 1.5"), "body Arm", "mas_kg", 4, "did you mean 'mass_kg'?");
  expectError(tinyWith(5, "    inertia: {principal: [0.01, 0.01, 0.002], units: SI}"), "body Arm", "inertia.units", 5,
              "unknown key 'units'");
  expectError(tinyPlus({"muscle: []"}), "model tiny", "muscle", 21, "did you mean 'muscles'?");
  // A key of another joint type is unknown here.
  expectError(tinyPlus({"    child_axis: [0, 0, 1]"}), "joint shoulder", "child_axis", 21);
}

TEST(ModelReader, WrongType) {
  expectError(tinyWith(4, "    mass_kg: heavy"), "body Arm", "mass_kg", 4, "expected a number, got 'heavy'");
  expectError(tinyWith(4, "    mass_kg: \"1.5\""), "body Arm", "mass_kg", 4, "quoted string");
  expectError(tinyWith(4, "    mass_kg: [1.5]"), "body Arm", "mass_kg", 4, "expected a number, got a list");
  expectError(tinyWith(4, "    mass_kg:"), "body Arm", "mass_kg", 4, "has no value");
  expectError(tinyWith(6, "    position_m: 0.2"), "body Arm", "position_m", 6, "expected a list of 3 numbers");
  expectError(tinyWith(8, "      x: [1, zero, 0]"), "body Arm", "axes.x", 8, "component y");
  expectError("name: flat\nbodies: {name: Arm}\njoints: []\n", "model flat", "bodies", 2, "expected a list");
  expectError(tinyWith(19, "    child: [Arm]"), "joint shoulder", "child", 19, "expected a name");
}

TEST(ModelReader, WrongVectorLength) {
  expectError(tinyWith(6, "    position_m: [0, -0.2]"), "body Arm", "position_m", 6, "got 2");
  expectError(tinyWith(12, "      top: [0, 0.2, 0, 1]"), "body Arm", "landmarks.top", 12, "got 4");
  expectError(tinyWith(5, "    inertia: {matrix: [[1, 0, 0], [0, 1, 0]]}"), "body Arm", "inertia.matrix", 5, "2 rows");
}

TEST(ModelReader, UnknownBody) {
  expectError(tinyWith(19, "    child: Armm"), "joint shoulder", "child", 19, "did you mean 'Arm'?");
  expectError(tinyWith(17, "    parent: Ground"), "joint shoulder", "parent", 17, "unknown body 'Ground'");
}

TEST(ModelReader, UnknownLandmark) {
  expectError(tinyWith(20, "    child_point: tip"), "joint shoulder", "child_point", 20, "has no landmark 'tip'");
  expectError(tinyWith(18, "    parent_point: origin"), "joint shoulder", "parent_point", 18,
              "ground has no landmarks");
}

TEST(ModelReader, NonOrthonormalAxes) {
  expectError(tinyWith(9, "      y: [0.1, 1, 0]"), "body Arm", "axes.y", 9, "unit vector");
  expectError(tinyWith(9, "      y: [0.6, 0.8, 0]"), "body Arm", "axes.y", 9, "perpendicular to axes.x");
  expectError(tinyWith(10, "      z: [0, 0, -1]"), "body Arm", "axes", 7, "left-handed");
}

TEST(ModelReader, NegativeMassAndInertia) {
  expectError(tinyWith(4, "    mass_kg: -1.5"), "body Arm", "mass_kg", 4, ">= 0");
  expectError(tinyWith(5, "    inertia: {principal: [0.01, -0.01, 0.002]}"), "body Arm", "inertia.principal", 5);
  // Caught by ModelBuilder; the reader names the key and the line.
  expectError(tinyWith(5, "    inertia: {principal: [0.01, 0.001, 0.02]}"), "body Arm", "inertia.principal", 5,
              "triangle inequality");
  expectError(tinyWith(5, "    inertia: {matrix: [[1, 0.5, 0], [0, 1, 0], [0, 0, 1]]}"), "body Arm", "inertia.matrix",
              5, "symmetric");
}

TEST(ModelReader, DuplicateNames) {
  expectError(tinyWith(13, "      top: [0, -0.2, 0]"), "body Arm", "landmarks.top", 13, "first at line 12");
  expectError(tinyWith(13, "    mass_kg: 2"), "body Arm", "mass_kg", 13, "appears twice");
  expectError(tinyPlus({"  - name: shoulder", "    type: weld", "    parent: ground", "    child: Arm"}),
              "joint shoulder", "name", 21, "duplicate name");
  auto lines = kTiny;
  lines.insert(lines.begin() + 13, kTiny.begin() + 2, kTiny.begin() + 13);  // the body again, at line 14
  expectError(text(lines), "body Arm", "name", 14, "duplicate body name (already used by the body at line 3)");
  expectError(tinyPlus({"contacts:", "  - name: shoulder"}), "contact shoulder", "name", 22, "duplicate name");
}

TEST(ModelReader, JointPointsDoNotMeet) {
  // ModelBuilder measures the gap; the reader blames the child point's line.
  expectError(tinyWith(18, "    parent_point: [0, 0.01, 0]"), "joint shoulder", "child_point", 20, "10 mm apart");
}

TEST(ModelReader, NonFiniteNumbers) {
  expectError(tinyWith(6, "    position_m: [0, .nan, 0]"), "body Arm", "position_m", 6, "finite");
  expectError(tinyWith(4, "    mass_kg: .inf"), "body Arm", "mass_kg", 4, "finite");
  expectError(tinyWith(12, "      top: [0, nan, 0]"), "body Arm", "landmarks.top", 12, "finite");
  expectError(tinyWith(12, "      top: [0, 1e999, 0]"), "body Arm", "landmarks.top", 12, "finite");
  expectError(tinyPlus({"gravity: [0, -.INF, 0]"}), "model tiny", "gravity", 21, "finite");
}

TEST(ModelReader, InvalidNames) {
  expectError(tinyWith(3, "  - name: Upper arm"), "body #1", "name", 3, "no spaces");
  expectError(tinyWith(3, "  - name: ground"), "body ground", "name", 3, "reserved");
  expectError(tinyWith(16, "    type: ball"), "joint shoulder", "type", 16, "unknown joint type 'ball'");
}

const std::vector<std::string> kHinge = {
    "  - name: Hand",                                                  // 14
    "    mass_kg: 0.5",                                                // 15
    "    inertia: {principal: [0.001, 0.001, 0.001]}",                 // 16
    "    position_m: [0, -0.5, 0]",                                    // 17
    "    axes: {x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1]}",            // 18
    "    landmarks: {wrist: [0, 0.1, 0], wrist_axis: [0, 0.1, 0.1]}",  // 19
};

std::string tinyWithHinge(const std::string& child_axis_line) {
  auto lines = kTiny;
  lines.insert(lines.begin() + 13, kHinge.begin(), kHinge.end());  // the joints start at line 20 now
  // The hand hangs from the arm's bottom (0, -0.4, 0) by a hinge about global z.
  const std::vector<std::string> joint = {
      "  - name: wrist",             // 27
      "    type: revolute",          // 28
      "    parent: Arm",             // 29
      "    parent_point: bottom",    // 30
      "    parent_axis: [0, 0, 1]",  // 31
      "    child: Hand",             // 32
      "    child_point: wrist",      // 33
      child_axis_line,               // 34
  };
  lines.insert(lines.end(), joint.begin(), joint.end());
  return text(lines);
}

TEST(ModelReader, RevoluteJoints) {
  const Model model = readModelString(tinyWithHinge("    child_axis_point: wrist_axis"), "inline.yaml");
  EXPECT_EQ(model.nominalDegreesOfFreedom(), 12 - 3 - 5);
  EXPECT_NO_THROW(readModelString(tinyWithHinge("    child_axis: [0, 0, 2]"), "inline.yaml"));
  expectError(tinyWithHinge("    child_axis: [1, 0, 0]"), "joint wrist", "child_axis", 34, "hinge axes differ");
  expectError(tinyWithHinge("    child_axis_point: wrist"), "joint wrist", "child_axis_point", 34, "non-zero");
  expectError(tinyWithHinge("    child_axis_point: elbow"), "joint wrist", "child_axis_point", 34,
              "has no landmark 'elbow'");
  expectError(tinyWithHinge(""), "joint wrist", "child_axis", 27, "missing required key 'child_axis'");
}

std::string tinyWithLigament(const std::string& parent_point, const std::string& type = "ligament") {
  return tinyPlus({
      "  - name: strap",                    // 21
      "    type: " + type,                  // 22
      "    parent: ground",                 // 23
      "    parent_point: " + parent_point,  // 24
      "    child: Arm",                     // 25
      "    child_point: bottom",            // 26
  });
}

TEST(ModelReader, Ligaments) {
  const Model model = readModelString(tinyWithLigament("[0.1, -0.4, 0]"), "inline.yaml");
  EXPECT_EQ(model.nominalDegreesOfFreedom(), 6 - 3 - 1);
  const auto& strap = *model.constraints().back();
  EXPECT_EQ(strap.kind(), "ligament");
  EXPECT_NEAR(dynamic_cast<const LigamentConstraint&>(strap).length(), 0.1, 1e-12);  // reference-pose distance
  expectError(tinyWithLigament("[0, -0.4, 0]"), "joint strap", "child_point", 26, "at least 1 mm");
  expectError(tinyWithLigament("[0.1, -0.4, 0]", "ligamnt"), "joint strap", "type", 22, "did you mean 'ligament'");
  EXPECT_TRUE(strap.constrainsMotion());  // length: constant by default
}

// A ligament of free length is a force element: its row stays in Φ_v (for its tension in the
// dynamics) but the kinematics ignore it, so it removes no degree of freedom and a projection
// moves the arm to wherever the weights want, stretching the strap.
TEST(ModelReader, LigamentOfFreeLengthIsAForceElement) {
  std::string text = tinyWithLigament("[0.1, -0.4, 0]") + "    length: free\n";  // line 27
  const Model model = readModelString(text, "inline.yaml");
  EXPECT_EQ(model.velocityConstraintCount(), 4);  // 3 spherical + 1 strap row
  EXPECT_EQ(model.kinematicConstraintCount(), 3);
  EXPECT_EQ(model.forceElementRowCount(), 1);
  EXPECT_EQ(model.nominalDegreesOfFreedom(), 6 - 3);
  const auto& strap = dynamic_cast<const LigamentConstraint&>(*model.constraints().back());
  EXPECT_EQ(strap.lengthKind(), LigamentLength::kFree);
  EXPECT_FALSE(strap.constrainsMotion());
  EXPECT_EQ(model.kinematicRowMask(), (Eigen::VectorXd(4) << 1, 1, 1, 0).finished());
  Workspace ws(model);
  EXPECT_EQ(constraintJacobianRank(model, ws), 3);
  // Swing the arm about the shoulder by 0.3 rad: the strap's length changes, yet the pose is
  // assembled and kept (the rotation is a free direction of the kinematics).
  Eigen::VectorXd q = model.referencePositions();
  const Vec4 turn = eulerParametersFromMatrix(Eigen::AngleAxisd(0.3, Vec3::UnitZ()).toRotationMatrix());
  q.segment<4>(3) = quatMultiply(turn, q.segment<4>(3));
  q.segment<3>(0) = Eigen::AngleAxisd(0.3, Vec3::UnitZ()).toRotationMatrix() * q.segment<3>(0);
  const ProjectionResult p = projectPositions(model, ws, q);
  ASSERT_TRUE(p.converged) << p.message;
  EXPECT_LT((p.q - q).norm(), 1e-12);
  setPositions(model, ws, p.q);
  Eigen::VectorXd phi;
  constraintResiduals(model, ws, phi);
  EXPECT_GT(std::abs(phi[3]), 0.01);  // the strap's stretch, reported in Φ but not driven to zero
  kinematicResiduals(model, ws, phi);
  EXPECT_LT(phi.cwiseAbs().maxCoeff(), 1e-12);
  // The same file with the default kind is a rigid link: the projection pulls the arm back.
  const Model rigid = readModelString(tinyWithLigament("[0.1, -0.4, 0]"), "inline.yaml");
  Workspace wr(rigid);
  const ProjectionResult pr = projectPositions(rigid, wr, q);
  ASSERT_TRUE(pr.converged);
  EXPECT_GT((pr.q - q).norm(), 1e-3);
  std::string bad = tinyWithLigament("[0.1, -0.4, 0]") + "    length: elastic\n";
  expectError(bad, "joint strap", "length", 27, "must be 'constant'");
}

std::string tinyWithContact(const std::string& semi_axes, const std::string& point) {
  return tinyPlus({
      "contacts:",                        // 21
      "  - name: glide",                  // 22
      "    type: point_on_ellipsoid",     // 23
      "    ellipsoid_body: ground",       // 24
      "    ellipsoid:",                   // 25
      "      centre_m: [0, -0.2, 0]",     // 26
      "      semi_axes_m: " + semi_axes,  // 27
      "    point_body: Arm",              // 28
      "    point: " + point,              // 29
  });
}

TEST(ModelReader, Contacts) {
  const Model model = readModelString(tinyWithContact("[0.3, 0.4, 0.5]", "[0, 0, 0.5]"), "inline.yaml");
  EXPECT_EQ(model.positionConstraintCount(), 5);
  expectError(tinyWithContact("[0.3, -0.4, 0.5]", "[0, 0, 0.5]"), "contact glide", "ellipsoid.semi_axes_m", 27,
              "positive");
  expectError(tinyWithContact("[0.3, 0.4, 0.5]", "top"), "contact glide", "point", 29, "off the ellipsoid");
  expectError(tinyWithContact("[0.3, 0.4]", "top"), "contact glide", "ellipsoid.semi_axes_m", 27, "got 2");
}

TEST(ModelReader, WholeFileProblems) {
  expectError("", "model file", "", 1, "no model");
  expectError("# nothing but a comment\n", "model file", "", 1, "no model");
  expectError(text(kTiny) + "---\nname: second\n", "model file", "", 22, "a second YAML document starts here");
  expectError("- just\n- a list\n", "model", "", 1, "must be a map");
  // A comment that lost its '#' makes the document a text, not a map.
  expectError("# model\nstray words\n# more comment\n" + text(kTiny), "model", "", 2, "must be a map");
  // yaml-cpp 0.7's LoadAll never returns on this (jbeder/yaml-cpp#1040); the reader must.
  expectError("# model\n, stray comma\n" + text(kTiny), "model file", "", 2, "holds no model");
  expectError(tinyPlus({"format_version: 2"}), "model tiny", "format_version", 21, "format_version 1");
  try {
    readModelFile("/nonexistent/model.yaml");
    FAIL() << "no error for a missing file";
  } catch (const ModelError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/model.yaml");
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
}

// ---- fuzzing: damaged copies of the Quental file give a located ModelError or a model ----------

TEST(ModelReader, DamagedFilesOnlyEverGiveModelError) {
  const std::string original = readText(kQuentalPath);
  ASSERT_FALSE(original.empty());
  const int line_count = static_cast<int>(std::count(original.begin(), original.end(), '\n'));
  std::mt19937 rng(20120101);
  int errors = 0, models = 0;
  const auto attempt = [&](const std::string& yaml, const std::string& what) {
    try {
      readModelString(yaml, "fuzz.yaml");
      ++models;
    } catch (const ModelError& e) {
      ++errors;
      EXPECT_EQ(e.file(), "fuzz.yaml") << what << ": " << e.what();
      EXPECT_GE(e.line(), 1) << what << ": " << e.what();
      EXPECT_LE(e.line(), line_count + 2) << what << ": " << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << what << ": not a ModelError: " << e.what();
    } catch (...) {
      ADD_FAILURE() << what << ": unknown exception";
    }
  };
  std::vector<std::size_t> line_starts = {0};
  for (std::size_t i = 0; i < original.size(); ++i)
    if (original[i] == '\n') line_starts.push_back(i + 1);

  // Which lines to truncate at and delete: every line of the skeleton and of five muscle
  // segments that between them have every kind of line (SBCL: points only, SRAs: cylinder,
  // LTDt: double cylinder, DLTa: stub, BICl: sphere), then every 20th line of the other,
  // repetitive segments. Each attempt parses the whole file (~7 ms for 1300 lines), so
  // every line twice would take ~20 s.
  std::vector<bool> exhaustive(line_starts.size(), true);
  if (const std::size_t muscles = original.find("\nmuscles:"); muscles != std::string::npos) {
    std::vector<std::pair<std::size_t, std::size_t>> keep;  // character ranges kept exhaustive
    for (const char* name : {"SBCL", "SRAs", "LTDt", "DLTa", "BICl"}) {
      const std::size_t from = original.find(std::string("\n  - name: ") + name + "\n");
      if (from == std::string::npos) continue;
      keep.emplace_back(from, original.find("\n  - name: ", from + 1));
    }
    const std::size_t first_segment = original.find("\n  - name: ", muscles);
    for (std::size_t k = 0; k < line_starts.size(); ++k) {
      if (first_segment == std::string::npos || line_starts[k] <= first_segment) continue;
      bool kept = k % 20 == 0;
      for (const auto& [from, to] : keep) kept = kept || (line_starts[k] > from && line_starts[k] <= to);
      exhaustive[k] = kept;
    }
  }
  // Truncated at those lines and inside lines.
  for (std::size_t k = 0; k < line_starts.size(); ++k)
    if (exhaustive[k]) attempt(original.substr(0, line_starts[k]), "truncated at " + std::to_string(line_starts[k]));
  std::uniform_int_distribution<std::size_t> position(0, original.size() - 1);
  for (int i = 0; i < 300; ++i) {
    const std::size_t at = position(rng);
    attempt(original.substr(0, at), "truncated at " + std::to_string(at));
  }
  // Each of those lines deleted in turn.
  for (std::size_t k = 0; k + 1 < line_starts.size(); ++k) {
    if (!exhaustive[k]) continue;
    std::string s = original;
    s.erase(line_starts[k], line_starts[k + 1] - line_starts[k]);
    attempt(s, "line " + std::to_string(k + 1) + " deleted");
  }
  // Random deletions of short runs, and random replacements with YAML-significant characters.
  const std::string alphabet = ":-[]{},#&*!|>'\" \n\t0123456789.eE+naAz_";
  std::uniform_int_distribution<std::size_t> symbol(0, alphabet.size() - 1);
  std::uniform_int_distribution<int> run(1, 8);
  for (int i = 0; i < 600; ++i) {
    std::string s = original;
    const std::size_t at = position(rng);
    if (i % 2 == 0)
      s.erase(at, static_cast<std::size_t>(run(rng)));
    else
      s[at] = alphabet[symbol(rng)];
    attempt(s, "mutation " + std::to_string(i) + " at " + std::to_string(at));
  }
  // Several mutations at once.
  for (int i = 0; i < 200; ++i) {
    std::string s = original;
    for (int j = 0; j < 5; ++j) {
      const std::size_t at = std::uniform_int_distribution<std::size_t>(0, s.size() - 1)(rng);
      s[at] = alphabet[symbol(rng)];
    }
    attempt(s, "multi-mutation " + std::to_string(i));
  }
  EXPECT_GT(errors, 1000);
  EXPECT_GT(models, 0);  // e.g. a deleted comment line
}

}  // namespace
}  // namespace girdle

// A value of a million characters is shown clipped in the error (issue 18: a 10 MB number made
// a 10 MB error line); the message still names the field and the line.
TEST(ModelReader, HugeValuesAreClippedInMessages) {
  const std::string big(1000000, '7');
  try {
    girdle::readModelString("format_version: 1\nname: x\ngravity: [0, -9.8, " + big + "x]\nbodies: []\n", "big.yaml");
    FAIL() << "expected a ModelError";
  } catch (const girdle::ModelError& e) {
    const std::string m = e.what();
    EXPECT_LT(m.size(), 300u) << m.substr(0, 300);
    EXPECT_NE(m.find("gravity"), std::string::npos) << m;
    EXPECT_NE(m.find("(1000001 characters)"), std::string::npos) << m;
    EXPECT_NE(m.find("line 3"), std::string::npos) << m;
  }
}
