// Tests of the `muscles:` section of the model file (io/model_reader, docs/model-format.md
// §6): a small model with one muscle segment reads into the expected MuscleSegment, and each
// kind of mistake gives a ModelError naming the segment, the path element, the field and
// the line ("muscle M, element 2 (cylinder), field 'diameter_m': ... (inline.yaml line 40)").
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <variant>
#include <vector>

#include "io/model_reader.hpp"

namespace girdle {
namespace {

// One body hanging from a ball joint and one muscle segment from the ground over a cylinder
// to the body. Tests change one line at a time, so the line numbers below stay fixed.
const std::vector<std::string> kBase = {
    "name: tiny",                                                  // 1
    "bodies:",                                                     // 2
    "  - name: Arm",                                               // 3
    "    mass_kg: 1.5",                                            // 4
    "    inertia: {principal: [0.01, 0.01, 0.002]}",               // 5
    "    position_m: [0, -0.2, 0]",                                // 6
    "    axes: {x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1]}",        // 7
    "    landmarks:",                                              // 8
    "      top: [0, 0.2, 0]",                                      // 9
    "      bottom: [0, -0.2, 0]",                                  // 10
    "joints:",                                                     // 11
    "  - name: shoulder",                                          // 12
    "    type: spherical",                                         // 13
    "    parent: ground",                                          // 14
    "    parent_point: [0, 0, 0]",                                 // 15
    "    child: Arm",                                              // 16
    "    child_point: top",                                        // 17
    "muscles:",                                                    // 18
    "  - name: M",                                                 // 19
    "    muscle: mover",                                           // 20
    "    max_isometric_force_N: 500",                              // 21
    "    optimal_fibre_length_m: 0.1",                             // 22
    "    tendon_slack_length_m: 0.05",                             // 23
    "    pennation_deg: 10",                                       // 24
    "    pcsa_m2: 0.0015",                                         // 25
    "    volume_m3: 0.00015",                                      // 26
    "    path:",                                                   // 27
    "      - {type: origin, body: ground, point: [0.1, 0.1, 0]}",  // 28
    "      - type: cylinder",                                      // 29
    "        body: Arm",                                           // 30
    "        centre_m: [0, 0.1, 0]",                               // 31
    "        axes: {x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1]}",    // 32
    "        diameter_m: -0.02",                                   // 33
    "      - {type: via, body: Arm, point: [0.02, 0, 0]}",         // 34
    "      - {type: insertion, body: Arm, point: bottom}",         // 35
};

std::string text(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

std::string baseWith(int n, const std::string& replacement) {
  auto lines = kBase;
  lines.at(static_cast<std::size_t>(n - 1)) = replacement;
  return text(lines);
}

std::string basePlus(const std::vector<std::string>& extra) {
  auto lines = kBase;
  lines.insert(lines.end(), extra.begin(), extra.end());
  return text(lines);
}

/// Replaces lines [from, to] (1-based, inclusive) by `replacement`.
std::string baseReplacing(int from, int to, const std::vector<std::string>& replacement) {
  auto lines = kBase;
  lines.erase(lines.begin() + (from - 1), lines.begin() + to);
  lines.insert(lines.begin() + (from - 1), replacement.begin(), replacement.end());
  return text(lines);
}

void expectError(const std::string& yaml, const std::string& element, const std::string& field, int line,
                 const std::string& words = {}) {
  try {
    readMusculoskeletalModelString(yaml, "inline.yaml");
    ADD_FAILURE() << "no error for:\n" << yaml;
    return;
  } catch (const ModelError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.element(), element) << what;
    EXPECT_EQ(e.field(), field) << what;
    EXPECT_EQ(e.line(), line) << what;
    EXPECT_EQ(e.file(), "inline.yaml") << what;
    EXPECT_NE(what.find(element), std::string::npos) << what;
    if (!field.empty()) EXPECT_NE(what.find("'" + field + "'"), std::string::npos) << what;
    EXPECT_NE(what.find("inline.yaml line " + std::to_string(line)), std::string::npos) << what;
    if (!words.empty()) EXPECT_NE(what.find(words), std::string::npos) << what;
  }
  // The skeleton reader checks the muscles too: a broken muscle is never ignored.
  EXPECT_THROW(readModelString(yaml, "inline.yaml"), ModelError);
}

TEST(ModelReaderMuscles, BaseModelReads) {
  const MusculoskeletalModel mm = readMusculoskeletalModelString(text(kBase), "inline.yaml");
  ASSERT_EQ(mm.segmentCount(), 1);
  EXPECT_EQ(mm.muscleCount(), 1);
  EXPECT_EQ(mm.skeleton().bodyCount(), 1);
  const MuscleSegment& s = mm.segment(0);
  EXPECT_EQ(s.name, "M");
  EXPECT_EQ(s.muscle, "mover");
  EXPECT_EQ(mm.findSegment("M").value_or(-1), 0);
  EXPECT_EQ(mm.findMuscle("mover").value_or(-1), 0);
  EXPECT_FALSE(mm.findSegment("N").has_value());
  EXPECT_EQ(mm.segmentsOfMuscle(0), std::vector<int>{0});

  const MuscleParameters& p = s.parameters;
  EXPECT_EQ(p.name, "M");
  EXPECT_DOUBLE_EQ(p.max_isometric_force, 500.0);
  EXPECT_DOUBLE_EQ(p.optimal_fibre_length, 0.1);
  EXPECT_DOUBLE_EQ(p.tendon_slack_length, 0.05);
  EXPECT_DOUBLE_EQ(p.pennation_at_optimal, 10.0 * std::numbers::pi / 180.0);
  EXPECT_DOUBLE_EQ(p.pcsa, 0.0015);
  EXPECT_DOUBLE_EQ(p.volume, 0.00015);
  // Optional keys take the documented defaults.
  EXPECT_EQ(p.curves.family(), CurveFamily::kDeGroote2016);
  EXPECT_DOUBLE_EQ(p.max_contraction_velocity, 10.0);
  EXPECT_DOUBLE_EQ(p.activation_time_constant, 0.015);
  EXPECT_DOUBLE_EQ(p.deactivation_time_constant, 0.050);
  EXPECT_DOUBLE_EQ(p.min_activation, 0.0);
  EXPECT_DOUBLE_EQ(p.max_activation, 1.0);

  ASSERT_EQ(s.path.elements.size(), 4u);
  EXPECT_EQ(s.path.name, "M");
  const auto& origin = std::get<FixedPoint>(s.path.elements[0]);
  EXPECT_EQ(origin.body, kGround);
  EXPECT_EQ(origin.p_BP_B, Vec3(0.1, 0.1, 0.0));
  const auto& cylinder = std::get<CylinderObstacle>(s.path.elements[1]);
  EXPECT_EQ(cylinder.body, 0);
  EXPECT_EQ(cylinder.p_BO_B, Vec3(0.0, 0.1, 0.0));
  EXPECT_DOUBLE_EQ(cylinder.diameter, -0.02);
  EXPECT_LT((cylinder.R_BO - Mat3::Identity()).norm(), 1e-15);
  // A landmark name resolves to the landmark's position.
  EXPECT_EQ(std::get<FixedPoint>(s.path.elements[3]).p_BP_B, Vec3(0.0, -0.2, 0.0));
  EXPECT_EQ(s.path.element_labels[1], "element 2 (cylinder)");

  // The skeleton alone, from the same file.
  EXPECT_EQ(readModelString(text(kBase), "inline.yaml").bodyCount(), 1);
}

TEST(ModelReaderMuscles, OptionalKeysAndOtherElements) {
  const std::string yaml = text([] {
    auto l = kBase;
    l.insert(l.begin() + 20, {"    curves: thelen2003", "    max_contraction_velocity_L0_per_s: 12",
                              "    activation_time_constant_s: 0.01", "    deactivation_time_constant_s: 0.04",
                              "    min_activation: 0.01", "    max_activation: 0.9"});
    return l;
  }());
  // Keep the model: a reference into the temporary returned by the reader would dangle.
  const MusculoskeletalModel with_options = readMusculoskeletalModelString(yaml, "inline.yaml");
  const MuscleParameters& p = with_options.segment(0).parameters;
  EXPECT_EQ(p.curves.family(), CurveFamily::kThelen2003);
  EXPECT_DOUBLE_EQ(p.max_contraction_velocity, 12.0);
  EXPECT_DOUBLE_EQ(p.activation_time_constant, 0.01);
  EXPECT_DOUBLE_EQ(p.deactivation_time_constant, 0.04);
  EXPECT_DOUBLE_EQ(p.min_activation, 0.01);
  EXPECT_DOUBLE_EQ(p.max_activation, 0.9);

  // Sphere, stub and double cylinder; printed axes within 1e-5 are made exactly orthonormal
  // with the z axis kept.
  const double c = std::cos(0.3), s = std::sin(0.3);
  const std::string x = "[" + std::to_string(c) + ", " + std::to_string(s) + ", 0]";
  const std::string y = "[" + std::to_string(-s) + ", " + std::to_string(c) + ", 0]";
  const std::string other = baseReplacing(
      29, 35,
      {
          "      - {type: sphere, body: Arm, centre_m: [0, 0.2, 0], diameter_m: 0.03}",
          "      - {type: via, body: Arm, point: [0.02, 0.1, 0]}",
          "      - {type: stub, body: Arm, centre_m: [0, 0, 0], axes: {x: " + x + ", y: " + y +
              ", z: [0, 0, 1]}, diameter_m: 0.02}",
          "      - {type: via, body: Arm, point: [0.02, 0, 0]}",
          "      - type: double_cylinder",
          "        first: {body: Arm, centre_m: [0, -0.1, 0], axes: {x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1]}, "
          "diameter_m: 0.01}",
          "        second: {body: ground, centre_m: [0, -0.3, 0], axes: {x: [0, 1, 0], y: [0, 0, 1], z: [1, 0, 0]}, "
          "diameter_m: -0.01}",
          "      - {type: insertion, body: Arm, point: bottom}",
      });
  const MusculoskeletalModel mm = readMusculoskeletalModelString(other, "inline.yaml");
  const auto& e = mm.segment(0).path.elements;
  ASSERT_EQ(e.size(), 7u);
  EXPECT_DOUBLE_EQ(std::get<SphereObstacle>(e[1]).diameter, 0.03);
  const auto& stub = std::get<StubObstacle>(e[3]);
  EXPECT_LT((stub.R_BO.transpose() * stub.R_BO - Mat3::Identity()).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_EQ(stub.R_BO.col(2), Vec3(0.0, 0.0, 1.0));
  EXPECT_NEAR(stub.R_BO(0, 0), c, 1e-6);
  const auto& dc = std::get<DoubleCylinderObstacle>(e[5]);
  EXPECT_EQ(dc.first.body, 0);
  EXPECT_EQ(dc.second.body, kGround);
  EXPECT_DOUBLE_EQ(dc.second.diameter, -0.01);
  EXPECT_EQ(dc.second.R_BO.col(2), Vec3(1.0, 0.0, 0.0));
  EXPECT_EQ(mm.segment(0).path.element_labels[5], "element 6 (double_cylinder)");
}

TEST(ModelReaderMuscles, ObstacleErrorsNameTheElement) {
  expectError(baseWith(33, "        diameter_m: 0"), "muscle M, element 2 (cylinder)", "diameter_m", 33,
              "diameter must be non-zero");
  expectError(baseWith(33, "        diameter_m: .nan"), "muscle M, element 2 (cylinder)", "diameter_m", 33, "finite");
  expectError(baseWith(29, "      - type: cylindre"), "muscle M, element 2", "type", 29, "did you mean 'cylinder'?");
  // An unknown kind is named with the line, and every kind of io/obstacle_schema.hpp listed.
  expectError(baseWith(29, "      - type: torus"), "muscle M, element 2", "type", 29,
              "unknown path element type 'torus' (expected origin, via, insertion, sphere, cylinder, double_cylinder, "
              "stub)");
  expectError(baseWith(30, "        body: Armm"), "muscle M, element 2 (cylinder)", "body", 30, "did you mean 'Arm'?");
  expectError(baseWith(31, "        centre_m: [0, 0.1]"), "muscle M, element 2 (cylinder)", "centre_m", 31, "got 2");
  expectError(baseWith(32, "        axes: {x: [1, 0, 0], y: [0.1, 1, 0], z: [0, 0, 1]}"),
              "muscle M, element 2 (cylinder)", "axes.y", 32, "unit vector");
  expectError(baseWith(32, "        axes: {x: [1, 0, 0], y: [0.6, 0.8, 0], z: [0, 0, 1]}"),
              "muscle M, element 2 (cylinder)", "axes.y", 32, "perpendicular to axes.x");
  expectError(baseWith(32, "        axes: {x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, -1]}"),
              "muscle M, element 2 (cylinder)", "axes", 32, "left-handed");
  expectError(baseWith(32, "        axis: {x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1]}"),
              "muscle M, element 2 (cylinder)", "axis", 32, "did you mean 'axes'?");
  expectError(baseWith(33, ""), "muscle M, element 2 (cylinder)", "diameter_m", 29, "missing required key");
  expectError(baseReplacing(29, 33, {"      - {type: sphere, body: Arm, centre_m: [0, 0.1, 0], diameter_m: -0.02}"}),
              "muscle M, element 2 (sphere)", "diameter_m", 29, "a sphere has no wrapping sense");
  expectError(baseReplacing(29, 33,
                            {"      - {type: sphere, body: Arm, centre_m: [0, 0.1, 0], diameter_m: 0.02, "
                             "axes: {x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1]}}"}),
              "muscle M, element 2 (sphere)", "axes", 29, "unknown key 'axes'");
  expectError(baseReplacing(29, 33,
                            {"      - {type: stub, body: Arm, centre_m: [0, 0.1, 0], "
                             "axes: {x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1]}, diameter_m: 0}"}),
              "muscle M, element 2 (stub)", "diameter_m", 29, "diameter must be non-zero");
  expectError(baseReplacing(29, 33,
                            {"      - type: double_cylinder",
                             "        first: {body: Arm, centre_m: [0, 0, 0], axes: {x: [1, 0, 0], y: [0, 1, "
                             "0], z: [0, 0, 1]}, diameter_m: 0.01}"}),
              "muscle M, element 2 (double_cylinder)", "second", 29, "missing required key 'second'");
  expectError(baseReplacing(29, 33,
                            {"      - type: double_cylinder",
                             "        first: {body: Arm, centre_m: [0, 0, 0], axes: {x: [1, 0, 0], y: [0, 1, "
                             "0], z: [0, 0, 1]}, diameter_m: 0.01}",
                             "        second: {body: Arm, centre_m: [0, 0, 0], axes: {x: [1, 0, 0], y: [0, 1, "
                             "0], z: [0, 0, 1]}, diameter_m: 0}"}),
              "muscle M, element 2 (double_cylinder)", "second.diameter_m", 31, "diameter must be non-zero");
}

TEST(ModelReaderMuscles, PathStructureErrors) {
  expectError(baseWith(28, "      - {type: via, body: ground, point: [0.1, 0.1, 0]}"), "muscle M, element 1 (via)",
              "type", 28, "first element of a path must be the origin");
  expectError(baseWith(35, "      - {type: via, body: Arm, point: bottom}"), "muscle M, element 4 (via)", "type", 35,
              "last element of a path must be the insertion");
  expectError(baseWith(34, "      - {type: insertion, body: Arm, point: [0.02, 0, 0]}"),
              "muscle M, element 3 (insertion)", "type", 34, "only the last element can be the insertion");
  expectError(baseWith(34, "      - {type: origin, body: Arm, point: [0.02, 0, 0]}"), "muscle M, element 3 (origin)",
              "type", 34, "only the first element can be the origin");
  expectError(baseWith(34, "      - {type: sphere, body: Arm, centre_m: [0, 0, 0], diameter_m: 0.01}"),
              "muscle M, element 2 (cylinder)", "type", 29, "element 3 is an obstacle too");
  expectError(baseReplacing(28, 35, {"      - {type: origin, body: ground, point: [0.1, 0.1, 0]}"}), "muscle M", "path",
              27, "at least an origin and an insertion, got 1 element");
  expectError(baseReplacing(27, 35, {"    path: {type: origin}"}), "muscle M", "path", 27, "expected a list");
  expectError(baseWith(28, "      - {type: origin, body: ground, point: top}"), "muscle M, element 1 (origin)", "point",
              28, "ground has no landmarks");
  expectError(baseWith(35, "      - {type: insertion, body: Arm, point: bottm}"), "muscle M, element 4 (insertion)",
              "point", 35, "did you mean 'bottom'?");
  expectError(baseWith(35, "      - {type: insertion, body: Arm, point: [0, -0.2, 0], via: 1}"),
              "muscle M, element 4 (insertion)", "via", 35, "unknown key 'via'");
  expectError(baseWith(35, "      - {type: insertion, point: bottom}"), "muscle M, element 4 (insertion)", "body", 35,
              "missing required key 'body'");
}

TEST(ModelReaderMuscles, ParameterErrorsNameTheKey) {
  expectError(baseWith(21, ""), "muscle M", "max_isometric_force_N", 19, "missing required key");
  expectError(baseWith(21, "    max_isometric_force_N: -500"), "muscle M", "max_isometric_force_N", 21,
              "F0 must be positive");
  expectError(baseWith(22, "    optimal_fibre_length_m: 0"), "muscle M", "optimal_fibre_length_m", 22,
              "L0 must be positive");
  expectError(baseWith(23, "    tendon_slack_length_m: -0.01"), "muscle M", "tendon_slack_length_m", 23,
              "LTs must be finite and non-negative");
  expectError(baseWith(24, "    pennation_deg: 95"), "muscle M", "pennation_deg", 24, "[0, 90) degrees, got 95");
  expectError(baseWith(25, "    pcsa_m2: \"0.0015\""), "muscle M", "pcsa_m2", 25, "quoted string");
  expectError(baseWith(26, "    volume_m3: big"), "muscle M", "volume_m3", 26, "expected a number");
  expectError(basePlus({"    max_activation: 1.5"}), "muscle M", "max_activation", 36, "a_max must lie in");
  expectError(basePlus({"    activation_time_constant_s: 0"}), "muscle M", "activation_time_constant_s", 36,
              "tau_act must be positive");
  expectError(basePlus({"    curves: degroot2016"}), "muscle M", "curves", 36, "did you mean 'degroote2016'?");
  expectError(baseWith(23, "    tendon_slack_lenght_m: 0.05"), "muscle M", "tendon_slack_lenght_m", 23,
              "did you mean 'tendon_slack_length_m'?");
  expectError(baseWith(20, "    muscle: two words"), "muscle M", "muscle", 20, "not a valid name");
  expectError(baseWith(20, ""), "muscle M", "muscle", 19, "missing required key 'muscle'");
  expectError(baseWith(19, "  - nme: M"), "muscle #1", "nme", 19, "did you mean 'name'?");
}

TEST(ModelReaderMuscles, SegmentNamesAreUnique) {
  auto lines = kBase;
  std::vector<std::string> copy(kBase.begin() + 18, kBase.end());  // lines 19..35: the segment
  lines.insert(lines.end(), copy.begin(), copy.end());
  expectError(text(lines), "muscle M", "name", 36, "already used by the segment at line 19");
  // A second segment of the same muscle with its own name is fine.
  copy[0] = "  - name: M2";
  lines = kBase;
  lines.insert(lines.end(), copy.begin(), copy.end());
  const MusculoskeletalModel mm = readMusculoskeletalModelString(text(lines), "inline.yaml");
  EXPECT_EQ(mm.segmentCount(), 2);
  EXPECT_EQ(mm.muscleCount(), 1);
  EXPECT_EQ(mm.segmentsOfMuscle(0), (std::vector<int>{0, 1}));
  EXPECT_EQ(mm.muscleOfSegment(1), 0);
}

TEST(ModelReaderMuscles, NoMusclesMeansNoSegments) {
  auto lines = kBase;
  lines.resize(17);
  EXPECT_EQ(readMusculoskeletalModelString(text(lines), "inline.yaml").segmentCount(), 0);
  lines.push_back("muscles: []");
  EXPECT_EQ(readMusculoskeletalModelString(text(lines), "inline.yaml").segmentCount(), 0);
  lines.back() = "muscles: {name: M}";
  expectError(text(lines), "model tiny", "muscles", 18, "expected a list");
}

TEST(MusculoskeletalModel, ConstructorChecksWhatTheReaderDoesNotSee) {
  const MusculoskeletalModel good = readMusculoskeletalModelString(text(kBase), "inline.yaml");
  MuscleSegment s = good.segment(0);
  s.path.name = "other";
  EXPECT_THROW(MusculoskeletalModel(good.skeleton(), {s}), ModelError);
  s = good.segment(0);
  std::get<CylinderObstacle>(s.path.elements[1]).R_BO(0, 1) = 1e-3;  // not a rotation
  try {
    MusculoskeletalModel bad(good.skeleton(), {s});
    FAIL() << "no error";
  } catch (const ModelError& e) {
    EXPECT_EQ(e.element(), "muscle M, element 2 (cylinder)");
    EXPECT_EQ(e.field(), "axes");
  }
  s = good.segment(0);
  std::get<FixedPoint>(s.path.elements[0]).body = 3;  // no such body
  EXPECT_THROW(MusculoskeletalModel(good.skeleton(), {s}), ModelError);
  s = good.segment(0);
  s.muscle.clear();
  EXPECT_THROW(MusculoskeletalModel(good.skeleton(), {s}), ModelError);
}

}  // namespace
}  // namespace girdle
