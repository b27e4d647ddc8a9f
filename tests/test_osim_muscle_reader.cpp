// The .osim muscle reader on arm26: wrap objects are refused by default (naming the muscle
// and the wrap); with drop_wrap_objects the six Thelen2003Muscles come in with the file's
// parameters, their path points shifted into girdle's centre-of-mass frames, and a
// MusculoskeletalModel accepts them.
#include <gtest/gtest.h>

#include "io/osim_muscle_reader.hpp"
#include "multibody/assembly.hpp"
#include "multibody/workspace.hpp"

using namespace girdle;

namespace {
const std::string kFile = std::string(GIRDLE_TEST_DATA) + "/opensim-arm26/arm26.osim";
}

TEST(OsimMuscleReader, Arm26WrapObjectsAreRefused) {
  const OsimModel osim = readOsimFile(kFile);
  std::vector<std::string> warnings;
  try {
    readOsimMusclesFile(kFile, osim, {}, warnings);
    FAIL() << "no error";
  } catch (const ModelError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("Thelen2003Muscle TRIlong"), std::string::npos) << m;
    EXPECT_NE(m.find("'TRI'"), std::string::npos) << m;
    EXPECT_NE(m.find("drop_wrap_objects"), std::string::npos) << m;
  }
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
