// OpenSim tool setup files (io/opensim_setup.hpp) and the coordinates motion they drive
// (motion/opensim_motion.hpp): what is read, and what is refused by name.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/opensim_setup.hpp"
#include "io/storage.hpp"
#include "motion/opensim_motion.hpp"

using namespace girdle;

namespace {

const std::string kDir = std::string(GIRDLE_TEST_DATA) + "/opensim-arm26/";

std::string text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string errorOfSetup(std::string xml, const std::string& from, const std::string& to) {
  const auto at = xml.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  xml.replace(at, from.size(), to);
  const std::string path = ::testing::TempDir() + "girdle_setup_test.xml";
  std::ofstream(path) << xml;
  try {
    readOpenSimSetup(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(OpenSimSetup, AnalyzeToolWithStaticOptimization) {
  const OpenSimSetup s = readOpenSimSetup(kDir + "arm26_Setup_StaticOptimization.xml");
  EXPECT_EQ(s.tool, "AnalyzeTool");
  EXPECT_TRUE(s.static_optimization);
  EXPECT_DOUBLE_EQ(*s.initial_time, 0.25);
  EXPECT_DOUBLE_EQ(*s.final_time, 0.75);
  EXPECT_DOUBLE_EQ(s.lowpass_hz, 6.0);
  EXPECT_DOUBLE_EQ(s.activation_exponent, 2.0);
  EXPECT_TRUE(std::filesystem::equivalent(s.model_file, kDir + "arm26.osim"));
  EXPECT_TRUE(std::filesystem::equivalent(s.coordinates_file, kDir + "arm26_InverseKinematics.mot"));
}

TEST(OpenSimSetup, InverseDynamicsTool) {
  const OpenSimSetup s = readOpenSimSetup(kDir + "ID/arm26_Setup_InverseDynamics.xml");
  EXPECT_EQ(s.tool, "InverseDynamicsTool");
  EXPECT_FALSE(s.static_optimization);
  EXPECT_DOUBLE_EQ(*s.initial_time, 0.0);
  EXPECT_DOUBLE_EQ(*s.final_time, 1.0);
  EXPECT_DOUBLE_EQ(s.lowpass_hz, 6.0);
}

TEST(OpenSimSetup, WhatGirdleWouldNotHonourIsRefusedByName) {
  const std::string so = text(kDir + "arm26_Setup_StaticOptimization.xml");
  std::string m = errorOfSetup(so, "<external_loads_file>  </external_loads_file>",
                               "<external_loads_file>x.xml</external_loads_file>");
  EXPECT_NE(m.find("<external_loads_file> is set"), std::string::npos) << m;
  m = errorOfSetup(so, "<use_muscle_physiology> true", "<use_muscle_physiology> false");
  EXPECT_NE(m.find("<use_muscle_physiology> is false"), std::string::npos) << m;
  m = errorOfSetup(so, "<activation_exponent>       2.00000000", "<activation_exponent> two");
  EXPECT_NE(m.find("'two' is not a finite number"), std::string::npos) << m;
  m = errorOfSetup(so, "<on> true </on>", "<on> false </on>");
  EXPECT_NE(m.find("no active <StaticOptimization>"), std::string::npos) << m;
  m = errorOfSetup("<OpenSimDocument><CMCTool name=\"x\"/></OpenSimDocument>", "x", "arm26");
  EXPECT_NE(m.find("<CMCTool> is not a tool girdle reads"), std::string::npos) << m;
}

TEST(OpenSimMotion, FrameRuleAndMissingCoordinate) {
  const OsimModel osim = readOsimFile(kDir + "arm26.osim");
  const Table ik = readStorage(kDir + "arm26_InverseKinematics.mot");
  // Unfiltered: the file's rows; the frame rule picks the last row at or before each time.
  const motion::Motion all = motion::openSimCoordinateMotion(osim, ik, {});
  EXPECT_EQ(all.frames(), 121);
  EXPECT_LT(all.max_residual_m.maxCoeff(), 1e-12);
  const motion::Motion part = motion::openSimCoordinateMotion(osim, ik, {-1.0, 0.26, 0.5});
  EXPECT_NEAR(part.time[0], 0.25833333, 1e-8);  // the row at 31/120 s
  EXPECT_NEAR(part.time[part.frames() - 1], 0.5, 1e-8);
  EXPECT_THROW(motion::openSimCoordinateMotion(osim, ik, {-1.0, 0.5, 2.0}), motion::MotionError);
  Table no_elbow = ik;
  no_elbow.labels[static_cast<std::size_t>(ik.column("r_elbow_flex"))] = "elbow";
  try {
    motion::openSimCoordinateMotion(osim, no_elbow, {}, "ik.mot");
    FAIL() << "no error";
  } catch (const motion::MotionError& e) {
    EXPECT_NE(std::string(e.what()).find("ik.mot: no column for coordinate 'r_elbow_flex'"), std::string::npos)
        << e.what();
  }
}
