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
#include "multibody/model_error.hpp"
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
  EXPECT_TRUE(std::any_of(warnings.begin(), warnings.end(), [](const std::string& w) {
    return w.find("BIClonghh uses the 'hybrid' method") != std::string::npos;
  }));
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

  const std::string missing =
      errorOf(replaced(text, "<wrap_object>BIClonghh</wrap_object>", "<wrap_object>BIC</wrap_object>"));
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
  const std::vector<Vec3> pts = {
      Vec3(-0.05365, -0.01373, 0.14723), hum.pointToGlobal(Vec3(-0.02714, -0.11441, -0.00664)),
      hum.pointToGlobal(Vec3(-0.03184, -0.22637, -0.01217)), hum.pointToGlobal(Vec3(-0.01743, -0.26757, -0.01208)),
      ulna.pointToGlobal(Vec3(-0.0219, 0.01046, -0.00078))};
  double length = 0.0;
  for (std::size_t i = 1; i < pts.size(); ++i) length += (pts[i] - pts[i - 1]).norm();
  EXPECT_NEAR(states[0].length, length, 1e-12);
}

std::string asMillard(std::string xml) {
  for (std::size_t at = xml.find("Thelen2003Muscle"); at != std::string::npos; at = xml.find("Thelen2003Muscle", at))
    xml.replace(at, std::string("Thelen2003Muscle").size(), "Millard2012EquilibriumMuscle");
  return xml;
}

// Millard2012EquilibriumMuscle: the shared parameters as for Thelen, OpenSim's Bézier curves
// with its defaults, the damped model's minimum_value 0 with one warning for all muscles, and
// the Millard default min_control (0.01) where the file gives none.
TEST(OsimMuscleReader, MillardMusclesComeInWithOpenSimsCurves) {
  const std::string xml = asMillard(fileText());
  const OsimModel osim = readOsimFile(kFile);
  std::vector<std::string> thelen_warnings, millard_warnings;
  const std::vector<MuscleSegment> thelen = readOsimMusclesFile(kFile, osim, {}, thelen_warnings);
  const std::vector<MuscleSegment> millard =
      readOsimMuscles(xml, "arm26 with Millard muscles", osim, {}, millard_warnings);
  ASSERT_EQ(millard.size(), thelen.size());
  for (std::size_t i = 0; i < millard.size(); ++i) {
    EXPECT_EQ(millard[i].name, thelen[i].name);
    ASSERT_EQ(millard[i].parameters.curves.family(), CurveFamily::kMillard2012);
    EXPECT_EQ(thelen[i].parameters.curves.family(), CurveFamily::kThelen2003);
    EXPECT_DOUBLE_EQ(millard[i].parameters.max_isometric_force, thelen[i].parameters.max_isometric_force);
    EXPECT_DOUBLE_EQ(millard[i].parameters.optimal_fibre_length, thelen[i].parameters.optimal_fibre_length);
    EXPECT_DOUBLE_EQ(millard[i].parameters.tendon_slack_length, thelen[i].parameters.tendon_slack_length);
    EXPECT_DOUBLE_EQ(millard[i].parameters.min_activation, 1e-5);
    EXPECT_EQ(millard[i].path.opensim_wraps.size(), thelen[i].path.opensim_wraps.size());
    const Millard2012Curves& c = *millard[i].parameters.curves.millard();
    EXPECT_EQ(c.parameters()->active_force_length.minimum_value, 0.0);  // damped model
    EXPECT_NEAR(c.activeForceLength(1.0).value, 1.0, 1e-15);
    EXPECT_NEAR(c.forceVelocity(1.0).value, 1.4, 1e-15);
  }
  const auto note = std::find_if(millard_warnings.begin(), millard_warnings.end(), [](const std::string& w) {
    return w.find(
               "Millard2012EquilibriumMuscle (TRIlong, TRIlat, TRImed, BIClong, BICshort, BRA): "
               "ActiveForceLengthCurve minimum_value 0.1 -> 0") != std::string::npos;
  });
  EXPECT_NE(note, millard_warnings.end());
  for (const std::string& w : millard_warnings) EXPECT_EQ(w.find("De Groote"), std::string::npos) << w;
  // Without min_control the Millard default 0.01 (set from the default minimum_activation).
  std::string no_min = xml;
  for (auto at = no_min.find("<min_control>0.00001</min_control>"); at != std::string::npos;
       at = no_min.find("<min_control>0.00001</min_control>"))
    no_min.erase(at, std::string("<min_control>0.00001</min_control>").size());
  std::vector<std::string> w2;
  EXPECT_DOUBLE_EQ(readOsimMuscles(no_min, "no min_control", osim, {}, w2)[0].parameters.min_activation, 0.01);
  const std::string other = errorOf(
      replaced(replaced(fileText(), "<Thelen2003Muscle name=\"TRIlong\">", "<McKibbenActuator name=\"TRIlong\">"),
               "</Thelen2003Muscle>", "</McKibbenActuator>"));
  EXPECT_NE(other.find("McKibbenActuator TRIlong"), std::string::npos) << other;
  EXPECT_NE(other.find("girdle imports Thelen2003Muscle, Millard2012EquilibriumMuscle and CoordinateActuator forces"),
            std::string::npos)
      << other;
}

// The file's curve objects override OpenSim's defaults property by property; minimum_value
// survives only in the classic model (fiber_damping below 0.001 with an elastic tendon), where
// OpenSim raises it to at least 0.1.
TEST(OsimMuscleReader, MillardCurveObjectsOverrideTheDefaults) {
  const OsimModel osim = readOsimFile(kFile);
  const std::string curves =
      "<ActiveForceLengthCurve name=\"x\"><max_norm_active_fiber_length>1.6</max_norm_active_fiber_length>"
      "<minimum_value>0.2</minimum_value></ActiveForceLengthCurve>"
      "<ForceVelocityCurve><max_eccentric_velocity_force_multiplier>1.8</max_eccentric_velocity_force_multiplier>"
      "</ForceVelocityCurve><FiberForceLengthCurve><strain_at_one_norm_force>0.5</strain_at_one_norm_force>"
      "</FiberForceLengthCurve><fiber_damping>0</fiber_damping>"
      "</Millard2012EquilibriumMuscle>\n\t\t\t\t<Millard2012EquilibriumMuscle name=\"TRIlat\">";
  // TRIlong's own min_control and minimum_activation are the first in the file.
  std::string xml =
      replaced(asMillard(fileText()),
               "</Millard2012EquilibriumMuscle>\n\t\t\t\t<Millard2012EquilibriumMuscle name=\"TRIlat\">", curves);
  xml = replaced(xml, "<min_control>0.00001</min_control>", "<min_control>0.02</min_control>");
  xml =
      replaced(xml, "<minimum_activation> 0.0 </minimum_activation>", "<minimum_activation>0.01</minimum_activation>");
  std::vector<std::string> warnings;
  const std::vector<MuscleSegment> segments = readOsimMuscles(xml, "edited", osim, {}, warnings);
  const Millard2012Curves& tri_long = *segments[0].parameters.curves.millard();
  EXPECT_NEAR(tri_long.activeForceLength(1.6).value, 0.2, 1e-15);  // the file's l3 and floor (classic model)
  EXPECT_NEAR(tri_long.activeForceLength(2.0).value, 0.2, 1e-15);
  EXPECT_NEAR(tri_long.forceVelocity(1.0).value, 1.8, 1e-15);
  EXPECT_NEAR(tri_long.passiveForceLength(1.5).value, 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(tri_long.parameters()->force_velocity.concentric_slope_at_vmax, 0.125);  // raised: classic model
  // The min_control given wins over the Millard default (it is, as in OpenSim, not below
  // minimum_activation); TRIlat keeps today's defaults and the damped model.
  EXPECT_DOUBLE_EQ(segments[0].parameters.min_activation, 0.02);
  const Millard2012Curves& tri_lat = *segments[1].parameters.curves.millard();
  EXPECT_GT(tri_lat.activeForceLength(1.6).value, 0.1);
  EXPECT_EQ(tri_lat.activeForceLength(2.0).value, 0.0);
  EXPECT_NEAR(tri_lat.forceVelocity(1.0).value, 1.4, 1e-15);
}

// A parameter OpenSim refuses is refused naming the muscle, the curve property and the line.
TEST(OsimMuscleReader, MillardBadParametersAreRefusedByName) {
  const std::string xml = asMillard(fileText());
  const std::string at = "</Millard2012EquilibriumMuscle>\n\t\t\t\t<Millard2012EquilibriumMuscle name=\"TRIlat\">";
  const std::string slope = errorOf(
      replaced(xml, at, "<ForceVelocityCurve><isometric_slope>0.5</isometric_slope></ForceVelocityCurve>" + at));
  EXPECT_NE(slope.find("Millard2012EquilibriumMuscle TRIlong"), std::string::npos) << slope;
  EXPECT_NE(slope.find("ForceVelocityCurve.isometric_slope"), std::string::npos) << slope;
  EXPECT_NE(slope.find("line"), std::string::npos) << slope;
  const std::string partial =
      errorOf(replaced(xml, at, "<FiberForceLengthCurve><curviness>0.5</curviness></FiberForceLengthCurve>" + at));
  EXPECT_NE(partial.find("all three or none"), std::string::npos) << partial;
  const std::string control = errorOf(
      replaced(xml, "<minimum_activation> 0.0 </minimum_activation>", "<minimum_activation>0.05</minimum_activation>"));
  EXPECT_NE(control.find("min_control"), std::string::npos) << control;
  const std::string flag = errorOf(replaced(xml, at, "<ignore_tendon_compliance>yes</ignore_tendon_compliance>" + at));
  EXPECT_NE(flag.find("ignore_tendon_compliance"), std::string::npos) << flag;
}
