// The .osim muscle reader on arm26: wrap objects come in with their frames, sizes and
// quadrants; unsupported or broken wraps are refused naming the element; with
// drop_wrap_objects the six Thelen2003Muscles come in with the file's parameters, their path
// points shifted into girdle's centre-of-mass frames, and a MusculoskeletalModel accepts them.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "io/osim_muscle_reader.hpp"
#include "multibody/assembly.hpp"
#include "multibody/workspace.hpp"

using namespace girdle;

namespace {
const std::string kFile = std::string(GIRDLE_TEST_DATA) + "/opensim-arm26/arm26.osim";

std::string fileText() {
  std::ifstream in(kFile);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::string errorOf(const std::string& xml) {
  const OsimModel osim = readOsimFile(kFile);
  std::vector<std::string> warnings;
  try {
    readOsimMuscles(xml, "edited arm26.osim", osim, {}, warnings);
  } catch (const ModelError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(OsimMuscleReader, Arm26WrapObjectsAreImported) {
  const OsimModel osim = readOsimFile(kFile);
  std::vector<std::string> warnings;
  const std::vector<MuscleSegment> segments = readOsimMusclesFile(kFile, osim, {}, warnings);
  ASSERT_EQ(segments.size(), 6u);
  const OsimWrapObject& tri = segments[1].path.opensim_wraps.at(0).object;  // TRIlat over TRI
  EXPECT_EQ(tri.name, "TRI");
  EXPECT_EQ(tri.shape, OsimWrapShape::kCylinder);
  EXPECT_EQ(tri.body, 0);  // r_humerus
  EXPECT_DOUBLE_EQ(tri.radius, 0.016);
  EXPECT_DOUBLE_EQ(tri.length, 0.05);
  EXPECT_EQ(tri.quadrant_axis, -1);
  // The translation is shifted into girdle's centre-of-mass frame (mass_center 0 -0.180496 0).
  EXPECT_NEAR(tri.p_BO_B.y(), -0.2919 + 0.180496, 1e-12);
  EXPECT_LT((tri.R_BO - osimBodyFixedXYZ(Vec3(-0.14015, -0.00628319, 0.154985))).norm(), 1e-15);
  // hybrid ellipsoids are approximated by the midpoint rule, and say so.
  EXPECT_TRUE(std::any_of(warnings.begin(), warnings.end(),
                          [](const std::string& w) { return w.find("BIClonghh uses the 'hybrid' method") != std::string::npos; }));
}

TEST(OsimMuscleReader, UnsupportedWrapsAreRefusedByName) {
  const std::string text = fileText();
  std::string torus = replaced(text, "<WrapCylinder name=\"TRI\">", "<WrapTorus name=\"TRI\">");
  torus = replaced(torus, "<length>0.05</length>\n\t\t\t\t\t\t\t</WrapCylinder>",
                   "<length>0.05</length>\n\t\t\t\t\t\t\t</WrapTorus>");
  const std::string m = errorOf(torus);
  EXPECT_NE(m.find("WrapTorus TRI"), std::string::npos) << m;
  EXPECT_NE(m.find("used by Thelen2003Muscle TRIlong"), std::string::npos) << m;
  EXPECT_NE(m.find("drop_wrap_objects"), std::string::npos) << m;

  const std::string missing = errorOf(replaced(text, "<wrap_object>BIClonghh</wrap_object>", "<wrap_object>BIC</wrap_object>"));
  EXPECT_NE(missing.find("Thelen2003Muscle BIClong"), std::string::npos) << missing;
  EXPECT_NE(missing.find("'BIC'"), std::string::npos) << missing;

  const std::string range = errorOf(replaced(text, "<range> 2 3</range>", "<range> 3 2</range>"));
  EXPECT_NE(range.find("range"), std::string::npos) << range;
  const std::string quadrant = errorOf(replaced(text, "<quadrant>-y</quadrant>", "<quadrant>up</quadrant>"));
  EXPECT_NE(quadrant.find("WrapEllipsoid BIClonghh"), std::string::npos) << quadrant;
  EXPECT_NE(quadrant.find("'up'"), std::string::npos) << quadrant;
}

TEST(OsimMuscleReader, Arm26WithoutWrapping) {
  const OsimModel osim = readOsimFile(kFile);
  std::vector<std::string> warnings;
  std::vector<MuscleSegment> segments = readOsimMusclesFile(kFile, osim, {true}, warnings);
  ASSERT_EQ(segments.size(), 6u);
  EXPECT_FALSE(warnings.empty());
  const std::vector<std::string> names = {"TRIlong", "TRIlat", "TRImed", "BIClong", "BICshort", "BRA"};
  for (std::size_t i = 0; i < names.size(); ++i) EXPECT_EQ(segments[i].name, names[i]);
  const MuscleParameters& p = segments[0].parameters;  // arm26.osim, TRIlong
  EXPECT_DOUBLE_EQ(p.max_isometric_force, 798.52);
  EXPECT_DOUBLE_EQ(p.optimal_fibre_length, 0.134);
  EXPECT_DOUBLE_EQ(p.tendon_slack_length, 0.143);
  EXPECT_DOUBLE_EQ(p.pennation_at_optimal, 0.20943951);
  EXPECT_DOUBLE_EQ(p.min_activation, 1e-5);
  ASSERT_NE(p.curves.thelen(), nullptr);
  EXPECT_DOUBLE_EQ(p.curves.thelen()->active_shape, 0.5);
  EXPECT_DOUBLE_EQ(p.curves.thelen()->passive_shape, 4.0);
  EXPECT_DOUBLE_EQ(p.curves.thelen()->af, 0.3);
  EXPECT_DOUBLE_EQ(p.curves.thelen()->flen, 1.8);

  // Path length at the reference pose equals the polyline through the file's points placed
  // with the OpenSim body frames.
  const MusculoskeletalModel mm(osim.model, segments);
  Workspace ws(mm.skeleton());
  setPositions(mm.skeleton(), ws, mm.skeleton().referencePositions());
  std::vector<PathState> states;
  evaluateMusclePaths(mm, ws.frames, states);
  // TRIlong: P1 on ground, P2-P4 on r_humerus, P5 on r_ulna_radius_hand (arm26.osim).
  const BodyFrame hum = osim.opensimBodyFrame(ws.frames[0], 0), ulna = osim.opensimBodyFrame(ws.frames[1], 1);
  const std::vector<Vec3> pts = {Vec3(-0.05365, -0.01373, 0.14723), hum.pointToGlobal(Vec3(-0.02714, -0.11441, -0.00664)),
                                 hum.pointToGlobal(Vec3(-0.03184, -0.22637, -0.01217)),
                                 hum.pointToGlobal(Vec3(-0.01743, -0.26757, -0.01208)),
                                 ulna.pointToGlobal(Vec3(-0.0219, 0.01046, -0.00078))};
  double length = 0.0;
  for (std::size_t i = 1; i < pts.size(); ++i) length += (pts[i] - pts[i - 1]).norm();
  EXPECT_NEAR(states[0].length, length, 1e-12);
}

// Millard2012EquilibriumMuscle: the same parameters, the De Groote 2016 curves, and one warning
// that names the approximation and the muscles it applies to.
TEST(OsimMuscleReader, MillardMusclesComeInWithTheDeGrooteCurves) {
  std::string xml = fileText();
  for (std::size_t at = xml.find("Thelen2003Muscle"); at != std::string::npos; at = xml.find("Thelen2003Muscle", at))
    xml.replace(at, std::string("Thelen2003Muscle").size(), "Millard2012EquilibriumMuscle");
  const OsimModel osim = readOsimFile(kFile);
  std::vector<std::string> thelen_warnings, millard_warnings;
  const std::vector<MuscleSegment> thelen = readOsimMusclesFile(kFile, osim, {}, thelen_warnings);
  const std::vector<MuscleSegment> millard = readOsimMuscles(xml, "arm26 with Millard muscles", osim, {}, millard_warnings);
  ASSERT_EQ(millard.size(), thelen.size());
  for (std::size_t i = 0; i < millard.size(); ++i) {
    EXPECT_EQ(millard[i].name, thelen[i].name);
    EXPECT_EQ(millard[i].parameters.curves.family(), CurveFamily::DeGroote2016);
    EXPECT_EQ(thelen[i].parameters.curves.family(), CurveFamily::Thelen2003);
    EXPECT_DOUBLE_EQ(millard[i].parameters.max_isometric_force, thelen[i].parameters.max_isometric_force);
    EXPECT_DOUBLE_EQ(millard[i].parameters.optimal_fibre_length, thelen[i].parameters.optimal_fibre_length);
    EXPECT_DOUBLE_EQ(millard[i].parameters.tendon_slack_length, thelen[i].parameters.tendon_slack_length);
    EXPECT_EQ(millard[i].path.opensim_wraps.size(), thelen[i].path.opensim_wraps.size());
  }
  const auto note = std::find_if(millard_warnings.begin(), millard_warnings.end(), [](const std::string& w) {
    return w.find("Millard2012EquilibriumMuscle (TRIlong, TRIlat") != std::string::npos &&
           w.find("De Groote 2016 curves") != std::string::npos;
  });
  EXPECT_NE(note, millard_warnings.end());
  const std::string other = errorOf(replaced(replaced(fileText(), "<Thelen2003Muscle name=\"TRIlong\">",
                                                      "<McKibbenActuator name=\"TRIlong\">"),
                                             "</Thelen2003Muscle>", "</McKibbenActuator>"));
  EXPECT_NE(other.find("McKibbenActuator TRIlong"), std::string::npos) << other;
  EXPECT_NE(other.find("Thelen2003Muscle and Millard2012EquilibriumMuscle forces only"), std::string::npos) << other;
}
