// Landmark files as labs write them (motion/measured_input.hpp): declared but empty marker
// columns, lab-specific names (US2, RS2), and the marker map that renames them.
#include <gtest/gtest.h>
#include <algorithm>

#include <cmath>
#include <string>

#include "motion/measured_input.hpp"

using namespace girdle;
using namespace girdle::motion;

namespace {

// A .trc as the OrthoLoad S8R file is laid out (CRLF, tabs, mm): IJ and US2, RS2 filled; US,
// RS, EM2 declared and never filled (empty fields, and at the end of the row no fields at all
// for EM2 in the second row); one missing IJ value in the third row.
std::string labTrc() {
  const std::string e = "\r\n";
  std::string s;
  s += "PathFileType\t4\t(X/Y/Z)\tlab.trc" + e;
  s += "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames" + e;
  s += "50.0\t50.0\t3\t6\tmm\t50.0\t1\t3" + e;
  s += "Frame#\tTime\tIJ\t\t\tUS\t\t\tRS\t\t\tUS2\t\t\tRS2\t\t\tEM2\t\t\t" + e;
  s += "\t\tX1\tY1\tZ1\tX2\tY2\tZ2\tX3\tY3\tZ3\tX4\tY4\tZ4\tX5\tY5\tZ5\tX6\tY6\tZ6\t" + e;
  s += "1\t0.00\t1.0\t2.0\t3.0\t\t\t\t\t\t\t100.0\t-400.0\t250.0\t120.0\t-410.0\t230.0\t\t\t\t" + e;
  s += "2\t0.02\t1.5\t2.5\t3.5\t\t\t\t\t\t\t101.0\t-401.0\t251.0\t121.0\t-411.0\t231.0" + e;
  s += "3\t0.04\t2.0\t\t4.0\t\t\t\t\t\t\t102.0\t-402.0\t252.0\t122.0\t-412.0\t232.0\t\t\t\t" + e;
  return s;
}

int markerIndex(const MarkerTable& t, const std::string& name) {
  for (std::size_t i = 0; i < t.markers.size(); ++i)
    if (t.markers[i] == name) return static_cast<int>(i);
  return -1;
}

std::string dump(const std::vector<FrameIssue>& issues) {
  std::string s;
  for (const auto& i : issues) s += "  [" + i.column + "] " + i.message + "\n";
  return s;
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

}  // namespace

TEST(MarkerInputLab, EmptyDeclaredMarkersGetOneIssueEach) {
  const MarkerTable t = readMarkerText(labTrc(), "lab.trc");
  ASSERT_EQ(t.frames(), 3);
  ASSERT_EQ(t.markers.size(), 6u);
  // mm → m.
  EXPECT_DOUBLE_EQ(t.position(0, markerIndex(t, "US2")).x(), 0.100);
  EXPECT_DOUBLE_EQ(t.position(2, markerIndex(t, "RS2")).z(), 0.232);
  EXPECT_DOUBLE_EQ(t.time[1], 0.02);
  // Issues: one per empty marker (US, RS, EM2) and one for IJ's missing y in frame 2.
  int empty = 0, per_value_of_empty = 0, ij = 0;
  for (const FrameIssue& i : t.issues) {
    const bool declared = i.message.find("declared but has no value in any frame, ignored") != std::string::npos;
    if (declared) {
      ++empty;
      EXPECT_TRUE(i.column == "US" || i.column == "RS" || i.column == "EM2") << i.column;
      EXPECT_EQ(i.frame, -1);
      EXPECT_NE(i.message.find("marker '" + i.column + "'"), std::string::npos) << i.message;
    } else if (i.column.rfind("US_", 0) == 0 || i.column.rfind("RS_", 0) == 0 || i.column.rfind("EM2", 0) == 0) {
      ++per_value_of_empty;
    } else if (i.column.rfind("IJ", 0) == 0) {
      ++ij;
      EXPECT_EQ(i.frame, 2);
    }
  }
  EXPECT_EQ(empty, 3) << dump(t.issues);
  EXPECT_EQ(per_value_of_empty, 0) << dump(t.issues);
  EXPECT_EQ(ij, 1) << dump(t.issues);
  EXPECT_EQ(t.issues.size(), 4u) << dump(t.issues);
  EXPECT_FALSE(t.present(2, markerIndex(t, "IJ")));
  EXPECT_TRUE(t.present(1, markerIndex(t, "IJ")));
}

TEST(MarkerInputLab, RenamingOntoAnEmptyColumnDropsIt) {
  MarkerTable t = readMarkerText(labTrc(), "lab.trc");
  const Eigen::MatrixXd us2 = t.xyz.middleCols(3 * markerIndex(t, "US2"), 3);
  const Eigen::MatrixXd ij = t.xyz.middleCols(3 * markerIndex(t, "IJ"), 3);
  renameMarkers(t, parseMarkerMap("us2=US, RS2=RS"));  // OLD matched without regard to case
  ASSERT_EQ(t.markers.size(), 4u);                     // the empty US and RS are gone
  EXPECT_EQ(t.xyz.cols(), 12);
  EXPECT_EQ(markerIndex(t, "US2"), -1);
  EXPECT_EQ(markerIndex(t, "RS2"), -1);
  ASSERT_GE(markerIndex(t, "US"), 0);
  ASSERT_GE(markerIndex(t, "RS"), 0);
  // The renamed columns carry the old values; the others are untouched.
  EXPECT_TRUE(t.xyz.middleCols(3 * markerIndex(t, "US"), 3).isApprox(us2));
  EXPECT_DOUBLE_EQ(t.position(1, markerIndex(t, "RS")).y(), -0.411);
  const Eigen::MatrixXd ij_after = t.xyz.middleCols(3 * markerIndex(t, "IJ"), 3);
  EXPECT_DOUBLE_EQ(ij_after(0, 0), ij(0, 0));
  EXPECT_TRUE(std::isnan(ij_after(2, 1)));
  EXPECT_EQ(ij_after(2, 2), ij(2, 2));
  // Every remaining column: IJ, US, RS have values; EM2 is still the empty one.
  EXPECT_FALSE(t.xyz.middleCols(3 * markerIndex(t, "EM2"), 3).array().isFinite().any());
  EXPECT_TRUE(t.xyz.middleCols(3 * markerIndex(t, "US"), 3).allFinite());
}

TEST(MarkerInputLab, MarkerMapErrorsNameTheEntry) {
  MarkerTable t = readMarkerText(labTrc(), "lab.trc");
  // OLD not in the file.
  const std::string missing = errorOf([&] { renameMarkers(t, {{"XYZ", "GH"}}); });
  EXPECT_NE(missing.find("lab.trc: marker map XYZ=GH: the file has no marker 'XYZ'"), std::string::npos) << missing;
  // NEW already a marker with values.
  const std::string taken = errorOf([&] { renameMarkers(t, {{"US2", "IJ"}}); });
  EXPECT_NE(taken.find("marker map US2=IJ: the file already has a marker 'IJ' with values"), std::string::npos)
      << taken;
  // The failed renames left the table as it was.
  EXPECT_GE(markerIndex(t, "US2"), 0);
  EXPECT_EQ(t.markers.size(), 6u);
  // A malformed map.
  const std::string bare = errorOf([] { parseMarkerMap("US2"); });
  EXPECT_NE(bare.find("marker map entry 'US2': expected OLD=NEW"), std::string::npos) << bare;
  const std::string half = errorOf([] { parseMarkerMap("US2=US,RS2="); });
  EXPECT_NE(half.find("marker map entry 'RS2='"), std::string::npos) << half;
  // A well-formed one: trimmed pairs in order, empty items skipped.
  const auto map = parseMarkerMap(" US2 = US ,, RS2=RS ");
  ASSERT_EQ(map.size(), 2u);
  EXPECT_EQ(map[0].first, "US2");
  EXPECT_EQ(map[0].second, "US");
  EXPECT_EQ(map[1].first, "RS2");
  EXPECT_EQ(map[1].second, "RS");
}

// An absurd value (a hostile or corrupted file: 1e300 mm, a 1e308 deg angle) is not a sample:
// it is missing, with an issue naming the line, frame and column, so that the low-pass filter
// cannot spread it into every frame (issue 18).
TEST(MarkerInputLab, ImplausibleValuesAreMissingNotFiltered) {
  std::string trc = labTrc();
  const std::string good = "2\t0.02\t1.5\t2.5\t3.5";
  const auto at = trc.find(good);
  ASSERT_NE(at, std::string::npos);
  trc.replace(at, good.size(), "2\t0.02\t1e300\t2.5\t3.5");
  const MarkerTable t = readMarkerText(trc, "lab.trc");
  const int ij = markerIndex(t, "IJ");
  ASSERT_GE(ij, 0);
  EXPECT_TRUE(std::isnan(t.xyz(1, 3 * ij)));
  EXPECT_DOUBLE_EQ(t.xyz(1, 3 * ij + 1), 2.5e-3);
  bool named = false;
  for (const FrameIssue& i : t.issues)
    named = named || (i.frame == 1 && i.column == "IJ_x" && i.message.find("line 7") != std::string::npos &&
                      i.message.find("is not plausible") != std::string::npos);
  EXPECT_TRUE(named);

  const std::string mot = "time,humerus_plane,humerus_elevation\n0,0,20\n0.1,0,1e308\n0.2,0,40\n";
  const SampledTable a = readAngleText(mot, "a.csv");
  ASSERT_EQ(a.time.size(), 3);
  EXPECT_TRUE(std::isnan(a.values(1, 1)));
  EXPECT_EQ(a.values(2, 1), 40.0);
  bool angle_named = false;
  for (const FrameIssue& i : a.issues)
    angle_named = angle_named || (i.frame == 1 && i.column == "humerus_elevation" &&
                                  i.message.find("is not plausible") != std::string::npos);
  EXPECT_TRUE(angle_named);
}

// Header counts that contradict the data are noted (issue 18: they passed unnoted), and the
// motion built from the file carries the note among its issues.
TEST(MarkerInputLab, HeaderCountsThatContradictTheDataAreNoted) {
  std::string trc = labTrc();
  const std::string counts = "50.0\t50.0\t3\t6\tmm";
  const auto at = trc.find(counts);
  ASSERT_NE(at, std::string::npos);
  trc.replace(at, counts.size(), "50.0\t50.0\t30\t7\tmm");
  const MarkerTable t = readMarkerText(trc, "lab.trc");
  const auto noted = [&](const std::string& text) {
    return std::any_of(t.warnings.begin(), t.warnings.end(),
                       [&](const std::string& w) { return w.find(text) != std::string::npos; });
  };
  EXPECT_TRUE(noted("the header says NumFrames 30, the file has 3 frames")) << ::testing::PrintToString(t.warnings);
  EXPECT_TRUE(noted("the header says NumMarkers 7, line 4 names 6")) << ::testing::PrintToString(t.warnings);
  EXPECT_TRUE(readMarkerText(labTrc(), "lab.trc").warnings.empty());
}
