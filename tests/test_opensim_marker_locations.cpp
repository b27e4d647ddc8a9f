// OpenSim's marker-locations tables (motion/opensim_marker_locations.hpp): the layout OpenSim's
// IK tool writes as _ik_model_marker_locations.sto, read as landmark trajectories; its errors
// name the file and line; landmarks given in it drive the model exactly as the same landmarks
// in a .trc do.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "io/storage.hpp"
#include "motion/measured_motion.hpp"
#include "motion/opensim_marker_locations.hpp"

#include "marker_fixtures.hpp"
#include "quental_fixtures.hpp"

using namespace girdle;
using namespace girdle::motion;

namespace {

// As InverseKinematicsTool::run prints it (Storage::print: name, version=1, nRows, nColumns
// with time, inDegrees=no, endheader, tab-separated labels and rows with leading spaces).
std::string ikTable() {
  return "Model Marker Locations from IK\n"
         "version=1\n"
         "nRows=3\n"
         "nColumns=7\n"
         "inDegrees=no\n"
         "endheader\n"
         "time\tij_tx\tij_ty\tij_tz\tEpL_tx\tEpL_ty\tEpL_tz\n"
         "      0.00000000\t     -0.00052625\t     -0.00056307\t      0.00201645\t      0.10000000\t     -0.30000000\t "
         "     0.20000000\n"
         "      0.01000000\t     -0.00052000\t     -0.00056000\t      0.00201000\t      0.10100000\t     -0.30100000\t "
         "     0.20100000\n"
         "      0.02000000\t     -0.00051000\t     -0.00055000\t      0.00200000\t      0.10200000\t     -0.30200000\t "
         "     0.20200000\n";
}

template <class F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const MotionError& e) {
    return e.what();
  }
  return "(no MotionError)";
}

std::string dump(const std::vector<FrameIssue>& issues) {
  std::string s;
  for (const auto& i : issues) s += "  [" + i.column + "] " + i.message + "\n";
  return s;
}

}  // namespace

TEST(OpenSimMarkerLocations, ReadsTheIkToolLayout) {
  const MarkerTable t = readMarkerText(ikTable(), "trial_ik_model_marker_locations.sto");
  ASSERT_EQ(t.markers, (std::vector<std::string>{"ij", "EpL"}));
  ASSERT_EQ(t.frames(), 3);
  EXPECT_EQ(t.time(1), 0.01);
  EXPECT_EQ(t.position(0, 0), Vec3(-0.00052625, -0.00056307, 0.00201645));  // metres, as written
  EXPECT_EQ(t.position(2, 1), Vec3(0.102, -0.302, 0.202));
  EXPECT_EQ(t.lines, (std::vector<int>{8, 9, 10}));
  EXPECT_TRUE(t.issues.empty()) << dump(t.issues);
  EXPECT_TRUE(t.warnings.empty());
  // The markers are found without regard to case, as in the other layouts.
  EXPECT_EQ(t.find("IJ"), 0);
  EXPECT_EQ(t.find("epl"), 1);
}

TEST(OpenSimMarkerLocations, UnitsHeaderAndVersion3Tabs) {
  std::string s = ikTable();
  s.replace(s.find("inDegrees=no\n"), 13, "inDegrees=no\nUnits=mm\n");
  const MarkerTable mm = readMarkerText(s, "mm.sto");
  EXPECT_NEAR(mm.position(2, 1).x(), 0.102e-3, 1e-18);
  // An OpenSim 4 TimeSeriesTable file of doubles (version=3, labels on tabs) reads the same.
  std::string v3 = ikTable();
  v3.replace(v3.find("version=1"), 9, "version=3");
  const MarkerTable t3 = readMarkerText(v3, "v3.sto");
  EXPECT_EQ(t3.position(1, 1), Vec3(0.101, -0.301, 0.201));
  std::string bad_units = ikTable();
  bad_units.replace(bad_units.find("inDegrees=no\n"), 13, "inDegrees=no\nUnits=inch\n");
  EXPECT_NE(errorOf([&] { readMarkerText(bad_units, "u.sto"); }).find("u.sto, header 'Units': unknown units 'inch'"),
            std::string::npos);
  // A Vec3 table (one column per marker) is not this layout: io/storage's message, file and line.
  std::string vec3 = ikTable();
  vec3.replace(vec3.find("inDegrees=no\n"), 13, "inDegrees=no\nDataType=Vec3\n");
  const std::string e = errorOf([&] { readMarkerText(vec3, "vec3.sto"); });
  EXPECT_NE(e.find("vec3.sto"), std::string::npos) << e;
  EXPECT_NE(e.find("line 6"), std::string::npos) << e;
  EXPECT_NE(e.find("DataType=Vec3"), std::string::npos) << e;
}

TEST(OpenSimMarkerLocations, BadValuesAreMissingWithLineFrameAndColumn) {
  std::string s = ikTable();
  s.replace(s.find("     -0.00056000"), 16, "NaN");
  const std::string short_row = "      0.03000000\t1\t2\t3\n";
  s += short_row;
  const MarkerTable t = readMarkerText(s, "bad.sto");
  ASSERT_EQ(t.frames(), 4);
  EXPECT_TRUE(std::isnan(t.position(1, 0).y()));
  EXPECT_TRUE(std::isfinite(t.position(1, 0).x()));
  EXPECT_FALSE(t.present(3, 0));
  EXPECT_FALSE(t.present(3, 1));
  ASSERT_EQ(t.issues.size(), 2u) << dump(t.issues);
  EXPECT_EQ(t.issues[0].message,
            "bad.sto line 9 (data row 2, frame 1, t = 0.01 s), column 'ij_ty': 'NaN' is NaN: treated as missing");
  EXPECT_EQ(t.issues[0].column, "ij_ty");
  EXPECT_NE(t.issues[1].message.find("bad.sto line 11 (data row 4, frame 3, t = 0.03 s): the row has 4 values for 7 "
                                     "columns: all its values are treated as missing"),
            std::string::npos)
      << dump(t.issues);
  // A coordinate no laboratory could measure (beyond 1 km) is missing too.
  std::string far = ikTable();
  far.replace(far.find("      0.20200000"), 16, "5000");
  const MarkerTable f = readMarkerText(far, "far.sto");
  EXPECT_TRUE(std::isnan(f.position(2, 1).z()));
  ASSERT_EQ(f.issues.size(), 1u);
  EXPECT_NE(f.issues[0].message.find("column 'EpL_tz': 5000 is not plausible (beyond ±1000 m)"), std::string::npos)
      << dump(f.issues);
  // A marker declared but never filled: one issue.
  std::string empty = ikTable();
  for (const char* v : {"      0.10000000", "      0.10100000", "      0.10200000"})
    empty.replace(empty.find(v), 16, "nan");
  for (const char* v : {"     -0.30000000", "     -0.30100000", "     -0.30200000"})
    empty.replace(empty.find(v), 16, "nan");
  for (const char* v : {"      0.20000000", "      0.20100000", "      0.20200000"})
    empty.replace(empty.find(v), 16, "nan");
  const MarkerTable e = readMarkerText(empty, "empty.sto");
  ASSERT_EQ(e.issues.size(), 1u) << dump(e.issues);
  EXPECT_EQ(e.issues[0].message, "empty.sto, marker 'EpL': declared but has no value in any frame, ignored");
}

TEST(OpenSimMarkerLocations, LabelsThatAreNotTriplesAreNamed) {
  std::string s = ikTable();
  s.replace(s.find("EpL_ty"), 6, "EpM_ty");
  EXPECT_EQ(errorOf([&] { readMarkerText(s, "x.sto"); }),
            "x.sto line 7, column 6 'EpM_ty': expected EpL_ty (OpenSim's marker locations: NAME_tx, NAME_ty, NAME_tz "
            "per marker)");
  s = ikTable();
  s.replace(s.find("ij_tx"), 5, "ij_x");
  EXPECT_NE(errorOf([&] { readMarkerText(s, "x.sto"); }).find("x.sto line 7, column 2 'ij_x': expected <marker>_tx"),
            std::string::npos);
  s = ikTable();
  s.replace(s.find("\tEpL_tz"), 7, "");
  EXPECT_NE(
      errorOf([&] { readMarkerText(s, "x.sto"); }).find("x.sto line 7: 5 coordinate columns is not a multiple of 3"),
      std::string::npos);
  EXPECT_NE(
      errorOf([&] { readMarkerText("name\nversion=1\ntime\tij_tx\n", "x.sto"); }).find("x.sto: no 'endheader' line"),
      std::string::npos);
  EXPECT_NE(errorOf([&] { readMarkerText("name\nversion=1\nendheader\n", "x.sto"); }).find("no column labels"),
            std::string::npos);
  EXPECT_NE(
      errorOf([&] { readMarkerText("n\nendheader\ntime\ta_tx\ta_ty\ta_tz\n", "x.sto"); }).find("x.sto: no data rows"),
      std::string::npos);
  EXPECT_NE(errorOf([&] {
              readMarkerText("n\nversion=1\nendheader\nframe\ta_tx\ta_ty\ta_tz\n0\t1\t2\t3\n", "x.sto");
            }).find("x.sto line 4: the first column must be 'time'"),
            std::string::npos);
}

// The same landmarks as a .sto written the way OpenSim's Storage::print writes them (io/storage)
// and as a table in memory drive the model to the same poses: the layout loses nothing.
TEST(OpenSimMarkerLocations, DrivesTheModelAsTheSameLandmarksDo) {
  const Model& model = test::quental();
  const Motion& ref = test::defaultAbduction();
  const std::vector<std::pair<std::string, std::string>> lm{{"Thorax", "IJ"},   {"Clavicle", "SC"}, {"Scapula", "AC"},
                                                            {"Scapula", "TS"},  {"Scapula", "AI"},  {"Humerus", "GH"},
                                                            {"Humerus", "HUC"}, {"Ulna", "US"},     {"Radius", "RS"}};
  const MarkerTable mem = test::landmarkTable(model, ref, lm);
  Table sto;
  sto.labels = {"time"};
  for (const std::string& m : mem.markers)
    for (const char* a : {"_tx", "_ty", "_tz"}) sto.labels.push_back(m + a);
  sto.data.resize(mem.frames(), static_cast<Eigen::Index>(sto.labels.size()));
  sto.data.col(0) = mem.time;
  sto.data.rightCols(mem.xyz.cols()) = mem.xyz;
  const std::string text = formatStorage(sto, "Model Marker Locations from IK");
  const MarkerTable read = readMarkerText(text, "abduction_ik_model_marker_locations.sto");
  ASSERT_EQ(read.markers, mem.markers);
  EXPECT_EQ(read.time, mem.time);
  EXPECT_EQ(read.xyz, mem.xyz);  // bit-identical: the writer's shortest round-trip numbers
  MarkerMotionOptions o;
  o.cutoff_hz = 0.0;
  const MarkerMotion a = motionFromMarkers(model, mem, o);
  const MarkerMotion b = motionFromMarkers(model, read, o);
  ASSERT_EQ(b.motion.frames(), ref.frames());
  EXPECT_EQ(b.motion.count(FrameStatus::kOk), ref.frames()) << dump(b.motion.issues);
  EXPECT_EQ(a.motion.q, b.motion.q);
  double rms = 0.0;
  for (int k = 0; k < b.motion.frames(); ++k) rms = std::max(rms, b.residuals.rms_mm[k]);
  EXPECT_LT(rms, 1e-6);
}
