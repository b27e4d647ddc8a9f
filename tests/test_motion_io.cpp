// Motion files (motion/motion_file.hpp) and the readers of measured kinematics
// (motion/measured_input.hpp): round trips, the thoracoscapular IK solution, and the messages
// for bad input (NaN, non-monotonic time, wrong counts, unknown columns).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/builtin_models.hpp"
#include "io/storage.hpp"
#include "motion/abduction.hpp"
#include "motion/consistent_kinematics.hpp"
#include "motion/isb_angles.hpp"
#include "motion/measured_input.hpp"
#include "motion/measured_motion.hpp"
#include "motion/motion_file.hpp"

#include "quental_fixtures.hpp"

using namespace girdle;
using namespace girdle::motion;

namespace {

using test::quental;

const Motion& loadedAbduction() {
  static const Motion m = [] {
    AbductionOptions o;
    o.load.mass_kg = 2.0;
    return generateAbduction(quental(), o);
  }();
  return m;
}

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("girdle_test_motion_" + name)).string();
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

/// The issue whose message contains every part, or nullptr.
const FrameIssue* findIssue(const std::vector<FrameIssue>& issues, std::initializer_list<std::string> parts) {
  for (const FrameIssue& i : issues) {
    bool all = true;
    for (const auto& p : parts) all = all && contains(i.message, p);
    if (all) return &i;
  }
  return nullptr;
}

std::string dump(const std::vector<FrameIssue>& issues) {
  std::string s;
  for (const auto& i : issues) s += "  " + i.message + "\n";
  return s;
}

}  // namespace

TEST(MotionFile, WriteAndReadBackGivesTheSameMotion) {
  const Model& model = quental();
  const Motion& m = loadedAbduction();
  const std::string path = tempPath("roundtrip.sto");
  writeMotion(path, model, m);
  const Motion r = readMotion(path, model);
  std::remove(path.c_str());
  ASSERT_EQ(r.frames(), m.frames());
  EXPECT_EQ(r.time, m.time);
  EXPECT_EQ(r.q, m.q);  // identical poses, bit for bit
  EXPECT_EQ(r.v, m.v);
  EXPECT_EQ(r.vdot, m.vdot);
  EXPECT_EQ(r.angles, m.angles);
  EXPECT_EQ(r.max_residual_m, m.max_residual_m);  // recomputed from q
  EXPECT_EQ(r.status, m.status);
  EXPECT_EQ(r.description, m.description);
  EXPECT_EQ(r.model_name, "quental2012");
  ASSERT_EQ(r.loads.size(), 1u);
  EXPECT_EQ(r.loads[0].name, m.loads[0].name);
  EXPECT_EQ(r.loads[0].body, "Radius");
  EXPECT_EQ(r.loads[0].p_B, m.loads[0].p_B);
  EXPECT_EQ(r.loads[0].mass_kg, 2.0);
  for (int k : {0, 70, 140}) {
    const auto a = m.pointLoads(model, k), b = r.pointLoads(model, k);
    EXPECT_EQ(a[0].force_G, b[0].force_G);
  }
  EXPECT_TRUE(r.issues.empty()) << dump(r.issues);
}

TEST(MotionFile, TableHasTheDocumentedColumns) {
  const Table t = motionToTable(quental(), loadedAbduction());
  EXPECT_EQ(t.labels[0], "time");
  EXPECT_EQ(t.labels[1], "Thorax_rx");
  EXPECT_EQ(t.labels[49], "Radius_e3");
  EXPECT_EQ(t.labels[50], "Thorax_vx");
  EXPECT_EQ(t.labels[92], "Thorax_ax");
  EXPECT_EQ(t.labels[134], "clavicle_protraction");
  EXPECT_TRUE(t.findColumn("status"));
  EXPECT_TRUE(t.findColumn("max_residual_m"));
  EXPECT_TRUE(t.findColumn("load_hand_mass_Fy"));
  EXPECT_FALSE(t.in_degrees);
  EXPECT_EQ(t.header.at("girdle_motion"), "1");
  EXPECT_EQ(t.header.at("load.hand_mass.mass_kg"), "2");
  // At rest (first frame) the hand load is the weight of 2 kg.
  EXPECT_NEAR(t.data(0, *t.findColumn("load_hand_mass_Fy")), -2.0 * 9.80665, 1e-4);
  // The text is what io/storage writes, and io/storage reads it back strictly.
  const Table back = readStorageString(formatStorage(t, "girdle motion"), "m.sto");
  EXPECT_EQ(back.data, t.data);
}

TEST(MotionFile, PosesOnlyGetVelocitiesFromSplines) {
  const Model& model = quental();
  const Motion& m = loadedAbduction();
  Table t = motionToTable(model, m);
  Table q_only;
  q_only.labels.push_back("time");
  std::vector<int> cols{0};
  for (const auto& l : poseLabels(model)) {
    q_only.labels.push_back(l);
    cols.push_back(*t.findColumn(l));
  }
  q_only.data.resize(t.rows(), static_cast<Eigen::Index>(cols.size()));
  for (std::size_t c = 0; c < cols.size(); ++c) q_only.data.col(static_cast<Eigen::Index>(c)) = t.data.col(cols[c]);
  const Motion r = motionFromTable(model, q_only, "q_only.sto");
  EXPECT_EQ(r.q, m.q);
  EXPECT_TRUE(findIssue(r.issues, {"no velocity or acceleration columns"})) << dump(r.issues);
  Workspace ws(model);
  double dv = 0.0, vmax = 0.0;
  for (int k = 0; k < r.frames(); ++k) {
    const ConsistencyCheck c = checkFrame(model, ws, r, k);
    EXPECT_LT(c.velocity, 1e-12);
    EXPECT_LT(c.acceleration, 1e-12);
    dv = std::max(dv, (r.v.col(k) - m.v.col(k)).cwiseAbs().maxCoeff());
    vmax = std::max(vmax, m.v.col(k).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(dv, 1e-2 * vmax);
  EXPECT_TRUE(r.loads.empty());  // no header: no load
}

TEST(MotionFile, MissingPoseColumnIsNamed) {
  const Model& model = quental();
  Table t = motionToTable(model, loadedAbduction());
  const int c = *t.findColumn("Scapula_e2");
  t.labels[static_cast<std::size_t>(c)] = "Scapula_e9";
  try {
    motionFromTable(model, t, "broken.sto");
    FAIL() << "expected MotionError";
  } catch (const MotionError& e) {
    EXPECT_TRUE(contains(e.what(), "broken.sto: no column 'Scapula_e2'")) << e.what();
  }
  t = motionToTable(model, loadedAbduction());
  t.data(5, *t.findColumn("status")) = 7.0;
  try {
    motionFromTable(model, t, "broken.sto");
    FAIL() << "expected MotionError";
  } catch (const MotionError& e) {
    EXPECT_TRUE(contains(e.what(), "data row 6 (frame 5), column 'status'")) << e.what();
  }
}

// ---------------------------------------------------------------- measured joint angles

// One of the thoracoscapular IK solutions (tests/data/motion/README.md): parsed, time column and
// coordinates read exactly (compared with an independent parse of the same text).
TEST(MeasuredInput, ReadsTheThoracoscapularIkSolutionExactly) {
  const std::string path = std::string(GIRDLE_TEST_DATA) + "/motion/SHRUG21.mot";
  const SampledTable t = readAngleFile(path);
  EXPECT_TRUE(t.issues.empty()) << dump(t.issues);
  EXPECT_TRUE(t.in_degrees);
  ASSERT_EQ(t.columns.size(), 17u);
  EXPECT_EQ(t.columns[0], "ground_thorax_rot_x");
  EXPECT_EQ(t.columns[7], "clav_elev");
  EXPECT_EQ(t.columns[16], "pro_sup");
  ASSERT_EQ(t.time.size(), 433);
  EXPECT_EQ(t.time[0], 0.0);
  EXPECT_EQ(t.time[432], 4.32);
  for (int k = 1; k < 433; ++k) EXPECT_NEAR(t.time[k] - t.time[k - 1], 0.01, 1e-12);
  EXPECT_EQ(t.values(0, 0), 3.28064364);
  EXPECT_EQ(t.values(0, 6), -22.95710073);
  EXPECT_EQ(t.values(432, 16), 34.32);

  // Independent parse: every number of every data line, by the C++ stream extractor.
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line) && line.rfind("endheader", 0) != 0) {
  }
  std::getline(in, line);  // labels
  int row = 0;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    double x;
    ASSERT_TRUE(s >> x);
    EXPECT_EQ(t.time[row], x);
    for (int c = 0; c < 17; ++c) {
      ASSERT_TRUE(s >> x);
      ASSERT_EQ(t.values(row, c), x) << "row " << row << " column " << t.columns[c];
    }
    ++row;
  }
  EXPECT_EQ(row, 433);
  // And the strict reader of io/storage agrees.
  const Table strict = readStorage(path);
  EXPECT_EQ(strict.time(), t.time);
  EXPECT_EQ(strict.data.rightCols(17), t.values);
}

// Its coordinates are the thoracoscapular model's, not girdle's joint angles: each column is
// reported, and the missing humerus angles make a clear error (mapping is a later step).
TEST(MeasuredInput, ThoracoscapularCoordinatesAreNotGirdleAngles) {
  const SampledTable t = readAngleFile(std::string(GIRDLE_TEST_DATA) + "/motion/SHRUG21.mot");
  try {
    motionFromJointAngles(quental(), t);
    FAIL() << "expected MotionError";
  } catch (const MotionError& e) {
    EXPECT_TRUE(contains(e.what(), "no column 'humerus_plane'")) << e.what();
  }
}

namespace {
const char* kMot =
    "angles\n"
    "version=1\n"
    "nRows=6\n"
    "nColumns=3\n"
    "inDegrees=yes\n"
    "endheader\n"
    "time\ta\tb\n"
    "0.00\t1.0\t10.0\n"   // line 8, data row 1, frame 0
    "0.01\t1.1\t11.0\n"   // line 9, data row 2, frame 1
    "0.02\t1.2\tNaN\n"    // line 10, data row 3, frame 2
    "0.015\t1.3\t13.0\n"  // line 11, data row 4: time goes back
    "0.03\t1.4\n"         // line 12, data row 5, frame 3: a value short
    "0.04\tabc\tinf\n";   // line 13, data row 6, frame 4
}  // namespace

TEST(MeasuredInput, BadValuesAreMissingWithFrameAndColumn) {
  const SampledTable t = readAngleText(kMot, "bad.mot");
  EXPECT_TRUE(t.in_degrees);
  ASSERT_EQ(t.time.size(), 5);  // rows 1, 2, 3, 5, 6 are frames; row 4 has no place in time
  EXPECT_EQ(t.data_rows, (std::vector<int>{1, 2, 3, 5, 6}));
  EXPECT_EQ(t.values(0, 0), 1.0);
  EXPECT_EQ(t.values(2, 0), 1.2);
  EXPECT_TRUE(std::isnan(t.values(2, 1)));

  const FrameIssue* nan =
      findIssue(t.issues, {"bad.mot line 10 (data row 3, frame 2, t = 0.02 s), column 'b'", "is NaN"});
  ASSERT_TRUE(nan) << dump(t.issues);
  EXPECT_EQ(nan->frame, 2);
  EXPECT_EQ(nan->column, "b");
  const FrameIssue* back = findIssue(
      t.issues, {"bad.mot line 11 (data row 4), column 'time': time 0.015 s is not after 0.02 s of data row 3",
                 "not used as a frame"});
  ASSERT_TRUE(back) << dump(t.issues);
  EXPECT_EQ(back->frame, -1);
  EXPECT_EQ(back->input_row, 4);
  EXPECT_TRUE(findIssue(t.issues, {"line 12 (data row 5, frame 3", "2 values for 3 columns", "treated as missing"}))
      << dump(t.issues);
  EXPECT_TRUE(std::isnan(t.values(3, 0)) && std::isnan(t.values(3, 1)));
  EXPECT_TRUE(findIssue(t.issues, {"line 13 (data row 6, frame 4", "column 'a': 'abc' is not a number"}))
      << dump(t.issues);
  EXPECT_TRUE(findIssue(t.issues, {"line 13 (data row 6, frame 4", "column 'b': 'inf' is infinite"})) << dump(t.issues);
  EXPECT_EQ(t.issues.size(), 5u) << dump(t.issues);
}

TEST(MeasuredInput, CsvAnglesWithEmptyFields) {
  const std::string csv =
      "# a comment\n"
      "time,humerus_plane,humerus_elevation\n"
      "0,0,20\n"
      "0.1,0,\n"
      "0.2,0,24\n";
  const SampledTable t = readAngleText(csv, "a.csv");
  EXPECT_TRUE(t.in_degrees);
  ASSERT_EQ(t.time.size(), 3);
  EXPECT_EQ(t.values(2, 1), 24.0);
  EXPECT_TRUE(std::isnan(t.values(1, 1)));
  EXPECT_TRUE(findIssue(t.issues,
                        {"a.csv line 4 (data row 2, frame 1, t = 0.1 s), column 'humerus_elevation': value is empty"}))
      << dump(t.issues);
  EXPECT_THROW(readAngleText("x,y\n1,2\n", "b.csv"), MotionError);  // no time column
  AngleReadOptions rad;
  rad.csv_in_degrees = false;
  EXPECT_FALSE(readAngleText(csv, "a.csv", rad).in_degrees);
}

TEST(MeasuredInput, TrcMarkersInMillimetresWithGaps) {
  const std::string trc =
      "PathFileType\t4\t(X/Y/Z)\tt.trc\n"
      "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames\n"
      "100\t100\t3\t2\tmm\t100\t1\t3\n"
      "Frame#\tTime\tAC\t\t\tGH\t\t\n"
      "\t\tX1\tY1\tZ1\tX2\tY2\tZ2\n"
      "\n"
      "1\t0.00\t10\t20\t30\t40\t50\t60\n"
      "2\t0.01\t11\t21\t31\t\t\t\n"  // GH missing (empty fields)
      "3\t0.02\t12\t22\t32\n";       // GH missing (short row)
  const MarkerTable t = readMarkerText(trc, "t.trc");
  ASSERT_EQ(t.markers, (std::vector<std::string>{"AC", "GH"}));
  ASSERT_EQ(t.frames(), 3);
  EXPECT_NEAR(t.position(0, 1).x(), 0.040, 1e-15);
  EXPECT_NEAR(t.position(2, 0).z(), 0.032, 1e-15);
  EXPECT_TRUE(t.present(0, 1));
  EXPECT_FALSE(t.present(1, 1));
  EXPECT_FALSE(t.present(2, 1));
  EXPECT_TRUE(findIssue(t.issues, {"t.trc line 8 (data row 2, frame 1, t = 0.01 s), column 'GH_x': value is empty"}))
      << dump(t.issues);
  EXPECT_THROW(readMarkerText("PathFileType\t4\n", "x.trc"), MotionError);
}

TEST(MeasuredInput, MarkerCsvColumnsComeInTriples) {
  const MarkerTable t = readMarkerText("time,AC_x,AC_y,AC_z\n0,1,2,3\n0.5,1,2,nan\n", "m.csv");
  ASSERT_EQ(t.markers.size(), 1u);
  EXPECT_EQ(t.position(0, 0), Vec3(1, 2, 3));
  EXPECT_FALSE(t.present(1, 0));
  EXPECT_TRUE(findIssue(t.issues, {"frame 1", "column 'AC_z'", "is NaN"})) << dump(t.issues);
  try {
    readMarkerText("time,AC_x,AC_y,GH_z\n0,1,2,3\n", "m.csv");
    FAIL() << "expected MotionError";
  } catch (const MotionError& e) {
    EXPECT_TRUE(contains(e.what(), "column 'GH_z': expected AC_z")) << e.what();
  }
}

TEST(MeasuredInput, UnknownAngleColumnsAreReportedAndIgnored) {
  const std::string csv =
      "time,humerus_plane,humerus_elevation,wrist_flexion\n"
      "0,0,20,5\n0.05,0,21,5\n0.1,0,22,5\n0.15,0,23,5\n";
  AngleMotionOptions o;
  o.cutoff_hz = 0.0;
  const Motion m = motionFromJointAngles(quental(), readAngleText(csv, "u.csv"), o);
  EXPECT_EQ(m.frames(), 4);
  EXPECT_TRUE(findIssue(m.issues, {"u.csv, column 'wrist_flexion' (column 4): not a girdle joint angle, ignored"}))
      << dump(m.issues);
  EXPECT_TRUE(findIssue(m.issues, {"follow de Groot & Brand 2001"})) << dump(m.issues);
}

TEST(MotionFile, IsbAngleColumnsAreWrittenAndNotNeededToRead) {
  const Model& model = quental();
  const Motion& m = loadedAbduction();
  const Table t = motionToTable(model, m);
  // After the 11 joint angles: the 15 ISB angles of the poses (rad), then status.
  const auto first = t.findColumn("isb_sc_y");
  ASSERT_TRUE(first);
  EXPECT_EQ(*first, *t.findColumn("forearm_rotation") + 1);
  EXPECT_EQ(t.labels[static_cast<std::size_t>(*first + kIsbAngleCount)], "status");
  EXPECT_NE(t.header.at("isb_angles").find("Y-X-Z"), std::string::npos);
  const Eigen::MatrixXd isb = isbAngleMatrix(IsbKinematics(model), m.q);
  for (int j = 0; j < kIsbAngleCount; ++j) {
    const int c = *t.findColumn(isbAngleNames()[static_cast<std::size_t>(j)]);
    EXPECT_EQ(c, *first + j);
    for (int k = 0; k < m.frames(); ++k) EXPECT_EQ(t.data(k, c), isb(j, k)) << j << " " << k;
  }
  // Exact through the text.
  const Table back = readStorageString(formatStorage(t, "girdle motion"), "m.sto");
  EXPECT_EQ(back.data, t.data);
  // A file without them (an older one) reads to the same motion; wrong values in them are ignored.
  Table old_file = t, edited = t;
  old_file.labels.clear();
  for (std::size_t c = 0; c < t.labels.size(); ++c) {
    if (t.labels[c].rfind("isb_", 0) == 0) continue;
    old_file.labels.push_back(t.labels[c]);
  }
  old_file.data.resize(t.rows(), static_cast<Eigen::Index>(old_file.labels.size()));
  for (std::size_t c = 0, o = 0; c < t.labels.size(); ++c) {
    if (t.labels[c].rfind("isb_", 0) == 0) continue;
    old_file.data.col(static_cast<Eigen::Index>(o++)) = t.data.col(static_cast<Eigen::Index>(c));
  }
  old_file.header.erase("isb_angles");
  edited.data.col(*first + 7).setConstant(99.0);
  for (const Table* file : {&old_file, &edited}) {
    const Motion r = motionFromTable(model, *file, "m.sto");
    EXPECT_EQ(r.q, m.q);
    EXPECT_EQ(r.v, m.v);
    EXPECT_EQ(r.angles, m.angles);
    EXPECT_TRUE(r.issues.empty()) << dump(r.issues);
    // Written again, the ISB columns are those of the poses.
    const Table again = motionToTable(model, r);
    EXPECT_EQ(again.data, t.data);
  }
}
