// The OpenSim table reader and writer (io/storage.hpp): both header styles, the degrees rule
// of OpenSim 4, spreadsheet-damaged headers, short files, NaN and time errors, and an exact
// round trip. Real files come from tests/data/opensim-joint-reaction/ (opensim-core data).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <string>

#include "io/output_file.hpp"
#include "io/storage.hpp"

using namespace girdle;

namespace {

const std::string kDir = std::string(GIRDLE_TEST_DATA) + "/opensim-joint-reaction/";

bool hasWarningContaining(const Table& t, const std::string& text) {
  for (const auto& w : t.warnings)
    if (w.find(text) != std::string::npos) return true;
  return false;
}

/// The StorageError that reading `text` as `source` throws (fails the test if none).
StorageError readError(const std::string& text, const std::string& source = "test.sto") {
  try {
    readStorageString(text, source);
  } catch (const StorageError& e) {
    return e;
  }
  ADD_FAILURE() << "no StorageError for:\n" << text;
  return StorageError(source, 0, 0, "", "none");
}

const std::string kLegacyHeader = "states\nnRows=3\nnColumns=3\nendheader\n";

}  // namespace

// ---- real files ------------------------------------------------------------------------------

TEST(Storage, ReadsLegacyStatesFile) {
  const Table t = readStorage(kDir + "SinglePin_states.sto");
  EXPECT_EQ(t.name, "SinglePin_states");
  EXPECT_EQ(t.version, 0);
  EXPECT_FALSE(t.in_degrees);  // a legacy .sto without inDegrees: radians
  EXPECT_EQ(t.labels, (std::vector<std::string>{"time", "r1_z", "r1_z_u"}));
  ASSERT_EQ(t.rows(), 302);
  EXPECT_TRUE(t.warnings.empty());
  EXPECT_EQ(t.data(0, 0), 0.0);
  EXPECT_EQ(t.data(0, t.column("r1_z")), 1.0);
  EXPECT_EQ(t.data(1, t.column("r1_z_u")), -0.14560103003432862);
  // The last two rows are 2e-14 s apart and both kept.
  EXPECT_EQ(t.data(300, 0), 2.99999999999998);
  EXPECT_EQ(t.data(301, 0), 3.0);
  EXPECT_EQ(t.nearestRow(3.0), 301);
  EXPECT_EQ(t.nearestRow(2.9999999999999), 300);
}

TEST(Storage, ReadsSpreadsheetSavedFileWithFewerRowsThanDeclared) {
  // Header lines padded with tabs, a quoted "Units ..." line, nRows=302 but 301 rows.
  const Table t = readStorage(kDir + "std_SinglePin_JointReaction_ReactionLoads.sto");
  EXPECT_EQ(t.name, "Joint Reaction Loads");
  EXPECT_EQ(t.version, 1);
  EXPECT_FALSE(t.in_degrees);
  EXPECT_EQ(t.header.at("nRows"), "302");
  EXPECT_EQ(t.header.at("inDegrees"), "no");
  EXPECT_EQ(t.columns(), 28);
  EXPECT_EQ(t.rows(), 301);
  EXPECT_TRUE(hasWarningContaining(t, "302 rows, the file has 301"));
  EXPECT_NE(
      std::find(t.description.begin(), t.description.end(), "Units are S.I. units (seconds, meters, Newtons, ...)"),
      t.description.end());
  EXPECT_EQ(t.labels[1], "pin1_on_rod1_in_rod1_fx");
  EXPECT_EQ(t.labels.back(), "pin1_on_rod1_in_ground_pz");
  EXPECT_EQ(t.data(300, 0), 3.0);
  EXPECT_EQ(t.data(300, t.column("pin1_on_rod1_in_rod1_fy")), 9.067119217);
  EXPECT_EQ(t.data(300, t.column("pin1_on_rod1_in_rod1_mz")), -1.6653E-16);
}

TEST(Storage, LegacyMotIsInDegrees) {
  const Table mot = readStorage(kDir + "DoublePendulum3D_states_degrees.mot");
  const Table sto = readStorage(kDir + "DoublePendulum3D_states.sto");
  EXPECT_TRUE(mot.in_degrees);
  EXPECT_FALSE(sto.in_degrees);
  EXPECT_EQ(mot.version, 0);
  // The SIMM block ("datarows 302", "range 0.000000 3.000000") is description, not data.
  EXPECT_NE(std::find(mot.description.begin(), mot.description.end(), "datarows 302"), mot.description.end());
  EXPECT_TRUE(mot.warnings.empty());
  ASSERT_EQ(mot.rows(), sto.rows());
  ASSERT_EQ(mot.labels, sto.labels);
  for (int c = 1; c < mot.columns(); ++c)
    for (int r = 0; r < mot.rows(); ++r)
      EXPECT_NEAR(mot.data(r, c) * std::numbers::pi / 180.0, sto.data(r, c), 1e-12) << mot.labels[c] << " row " << r;
}

// ---- the degrees rule -----------------------------------------------------------------------

TEST(Storage, DegreesRuleOfOpenSim4) {
  const std::string body = "endheader\ntime\tq\n0\t1\n";
  struct Case {
    const char* header;
    const char* source;
    bool degrees;
  };
  const Case cases[] = {
      {"legacy\n", "a.mot", true},                 // version 0 .mot: degrees
      {"legacy\ninDegrees=no\n", "a.mot", true},   // ... even when it says no
      {"legacy\n", "a.MOT", true},                 // extension case does not matter
      {"legacy\n", "a.sto", false},                // version 0 .sto: radians
      {"legacy\ninDegrees=yes\n", "a.sto", true},  // ... unless it says yes
      {"legacy\ninDegrees=Y\n", "a.sto", true},
      {"named\nversion=1\n", "a.mot", false},  // version 1: only inDegrees counts
      {"named\nversion=1\ninDegrees=yes\n", "a.mot", true},
      {"named\nversion=1\ninDegrees=no\n", "a.mot", false},
      {"version=3\ninDegrees=yes\nDataType=double\n", "a.sto", true},
      {"version=3\ninDegrees=no\n", "a.mot", false},
  };
  for (const Case& c : cases) {
    const Table t = readStorageString(std::string(c.header) + body, c.source);
    EXPECT_EQ(t.in_degrees, c.degrees) << c.source << " with header\n" << c.header;
  }
}

// ---- header styles --------------------------------------------------------------------------

TEST(Storage, ReadsOpenSim4StyleWithTabSeparatedLabels) {
  const std::string text =
      "DataRate=100.000000\r\nDataType=double\r\nversion=3\r\nOpenSimVersion=4.5\r\nendheader\r\n"
      "time\tknee angle\t/jointset/pin1/r1_z/value\t\t\r\n"
      "0.0\t1.5\t-2\r\n"
      "0.01\t1.25\t+3e-3\r\n";
  const Table t = readStorageString(text, "new.sto");
  EXPECT_EQ(t.version, 3);
  EXPECT_EQ(t.name, "");
  EXPECT_EQ(t.header.at("OpenSimVersion"), "4.5");
  EXPECT_EQ(t.labels, (std::vector<std::string>{"time", "knee angle", "/jointset/pin1/r1_z/value"}));
  ASSERT_EQ(t.rows(), 2);
  EXPECT_EQ(t.data(1, 2), 3e-3);
}

TEST(Storage, Version3NeedsTimeFirstAndPlainNumbers) {
  const StorageError no_time = readError("version=3\nendheader\nframe\tq\n0\t1\n");
  EXPECT_EQ(no_time.column(), "frame");
  EXPECT_NE(std::string(no_time.what()).find("'time'"), std::string::npos);
  const StorageError vec3 = readError("version=3\nDataType=Vec3\nendheader\ntime\tp\n0\t1,2,3\n");
  EXPECT_NE(std::string(vec3.what()).find("DataType=Vec3"), std::string::npos);
  EXPECT_EQ(vec3.line(), 2);
}

TEST(Storage, LegacyLabelsSplitOnSpacesToo) {
  const Table t = readStorageString("legacy\nnRows=1\nnColumns=3\nendheader\ntime  a   b\n 0.5  1 2\n", "x.sto");
  EXPECT_EQ(t.labels, (std::vector<std::string>{"time", "a", "b"}));
  EXPECT_EQ(t.data(0, 2), 2.0);
}

TEST(Storage, FileWithoutTimeColumnGetsRowNumbers) {
  const Table t = readStorageString("legacy\nendheader\na\tb\n5\t6\n7\t8\n", "x.sto");
  EXPECT_EQ(t.labels, (std::vector<std::string>{"time", "a", "b"}));
  EXPECT_EQ(t.data(0, 0), 0.0);
  EXPECT_EQ(t.data(1, 0), 1.0);
  EXPECT_EQ(t.data(1, 1), 7.0);
  EXPECT_TRUE(hasWarningContaining(t, "no time column"));
}

TEST(Storage, MissingEndheaderIsAnError) {
  const StorageError e = readError("legacy\nnRows=1\ntime\tq\n0\t1\n");
  EXPECT_NE(std::string(e.what()).find("endheader"), std::string::npos);
  EXPECT_NE(std::string(e.what()).find("line 4 looks like data"), std::string::npos);
}

// ---- short files, NaN, bad rows, time -------------------------------------------------------

TEST(Storage, ShortFileIsReadToTheEnd) {
  const Table t =
      readStorageString("short\nnRows=5\nnColumns=2\nendheader\ntime\tq\n0\t1\n0.1\t2\n\n0.2\t3\n\n", "s.sto");
  EXPECT_EQ(t.rows(), 3);
  EXPECT_EQ(t.data(2, 1), 3.0);
  EXPECT_TRUE(hasWarningContaining(t, "5 rows, the file has 3"));
  // More rows than declared are read too.
  const Table more = readStorageString("more\nnRows=1\nendheader\ntime\tq\n0\t1\n0.1\t2\n", "m.sto");
  EXPECT_EQ(more.rows(), 2);
  // A file that ends right after the labels is an empty table.
  EXPECT_EQ(readStorageString("empty\nendheader\ntime\tq\n", "e.sto").rows(), 0);
}

TEST(Storage, NaNNamesRowAndColumn) {
  for (const std::string nan : {"NaN", "nan", "-nan", "NAN"}) {
    const StorageError e =
        readError(kLegacyHeader + "time\tr1_z\tr1_z_u\n0\t1\t0\n0.01\t" + nan + "\t-0.1\n0.02\t0.9\t-0.2\n",
                  "SinglePin_states.sto");
    EXPECT_EQ(e.file(), "SinglePin_states.sto");
    EXPECT_EQ(e.line(), 7);
    EXPECT_EQ(e.dataRow(), 2);
    EXPECT_EQ(e.column(), "r1_z");
    const std::string what = e.what();
    EXPECT_NE(what.find("line 7"), std::string::npos) << what;
    EXPECT_NE(what.find("data row 2"), std::string::npos) << what;
    EXPECT_NE(what.find("column 'r1_z'"), std::string::npos) << what;
    EXPECT_NE(what.find("NaN"), std::string::npos) << what;
  }
  const StorageError inf = readError(kLegacyHeader + "time\ta\tb\n0\t1\tinf\n");
  EXPECT_EQ(inf.column(), "b");
  EXPECT_NE(std::string(inf.what()).find("infinite"), std::string::npos);
  const StorageError word = readError(kLegacyHeader + "time\ta\tb\n0\t1\t1.#IND\n");
  EXPECT_EQ(word.column(), "b");
  EXPECT_NE(std::string(word.what()).find("'1.#IND' is not a number"), std::string::npos);
}

TEST(Storage, RowWithWrongValueCountIsAnError) {
  const StorageError e = readError(kLegacyHeader + "time\ta\tb\n0\t1\t2\n0.1\t1\n");
  EXPECT_EQ(e.dataRow(), 2);
  EXPECT_EQ(e.line(), 7);
  EXPECT_NE(std::string(e.what()).find("2 values but there are 3 column labels"), std::string::npos);
}

TEST(Storage, NonIncreasingTimeIsReported) {
  const std::string text = kLegacyHeader + "time\ta\tb\n0\t1\t2\n0.2\t1\t2\n0.1\t1\t2\n";
  const StorageError e = readError(text);
  EXPECT_EQ(e.dataRow(), 3);
  EXPECT_EQ(e.line(), 8);
  EXPECT_EQ(e.column(), "time");
  EXPECT_NE(std::string(e.what()).find("0.1 s after 0.2 s"), std::string::npos) << e.what();
  // A repeated time is not an increase either.
  EXPECT_EQ(readError(kLegacyHeader + "time\ta\n0\t1\n0\t2\n").dataRow(), 2);
  // On request it is a warning instead.
  StorageReadOptions lenient;
  lenient.allow_non_increasing_time = true;
  const Table t = readStorageString(text, "t.sto", lenient);
  EXPECT_EQ(t.rows(), 3);
  EXPECT_TRUE(hasWarningContaining(t, "time does not increase"));
}

TEST(Storage, ColumnLookup) {
  const Table t = readStorage(kDir + "SinglePin_states.sto");
  EXPECT_EQ(t.column("time"), 0);
  EXPECT_EQ(t.findColumn("nope"), std::nullopt);
  try {
    t.column("r2_x");
    FAIL() << "no error for a missing column";
  } catch (const StorageError& e) {
    EXPECT_EQ(e.column(), "r2_x");
  }
}

TEST(Storage, UnreadableFileIsAnError) { EXPECT_THROW(readStorage(kDir + "no_such_file.sto"), StorageError); }

// ---- writing --------------------------------------------------------------------------------

TEST(Storage, RoundTripIsExact) {
  Table t;
  t.labels = {"time", "r1_z", "pin1_on_rod1_in_ground_fx"};
  t.data.resize(4, 3);
  t.data << 0.0, 1.0 / 3.0, -0.0,                                                         //
      0.01, std::numbers::pi, 1e-300,                                                     //
      2.99999999999998, -123456789.123456789, std::numeric_limits<double>::denorm_min(),  //
      3.0, 5e-324, -1.7976931348623157e308;
  t.in_degrees = true;
  t.header["OpenSimVersion"] = "4.5";
  t.header["nRows"] = "999";  // stale counts are not copied: the writer writes its own
  t.description = {"Units are S.I. units (second, meters, Newtons, ...)"};
  const std::string path = ::testing::TempDir() + "girdle_storage_round_trip.mot";
  writeStorage(path, t, "Round trip");

  const Table back = readStorage(path);
  EXPECT_EQ(back.name, "Round trip");
  EXPECT_EQ(back.version, 1);
  EXPECT_TRUE(back.in_degrees);  // a version-1 .mot: from inDegrees=yes
  EXPECT_EQ(back.labels, t.labels);
  EXPECT_EQ(back.header.at("OpenSimVersion"), "4.5");
  EXPECT_EQ(back.header.at("nRows"), "4");
  EXPECT_EQ(back.header.at("nColumns"), "3");
  EXPECT_EQ(back.description, t.description);
  EXPECT_TRUE(back.warnings.empty());
  ASSERT_EQ(back.rows(), 4);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(back.data(r, c), t.data(r, c)) << r << "," << c;
  EXPECT_TRUE(std::signbit(back.data(0, 2)));

  // What OpenSim's Storage::print writes at the top, in this order.
  const std::string text = formatStorage(t, "Round trip");
  EXPECT_EQ(text.rfind("Round trip\nversion=1\nnRows=4\nnColumns=3\ninDegrees=yes\n", 0), 0u) << text;
  EXPECT_NE(text.find("endheader\ntime\tr1_z\tpin1_on_rod1_in_ground_fx\n0\t"), std::string::npos) << text;
}

TEST(Storage, RoundTripOfARealFile) {
  const Table t = readStorage(kDir + "std_DoublePendulum3D_JointReaction_ReactionLoads.sto");
  const std::string path = ::testing::TempDir() + "girdle_storage_round_trip.sto";
  writeStorage(path, t, t.name);
  const Table back = readStorage(path);
  EXPECT_EQ(back.name, t.name);
  EXPECT_EQ(back.labels, t.labels);
  EXPECT_EQ(back.description, t.description);
  EXPECT_FALSE(back.in_degrees);
  EXPECT_TRUE((back.data.array() == t.data.array()).all());

  // A legacy .mot (degrees by the version-0 rule) stays in degrees when written as version 1
  // (inDegrees=yes), even under a .sto name; its SIMM size lines are not carried over.
  const Table mot = readStorage(kDir + "DoublePendulum3D_states_degrees.mot");
  const std::string mot_path = ::testing::TempDir() + "girdle_storage_round_trip_from_mot.sto";
  writeStorage(mot_path, mot, mot.name);
  const Table mot_back = readStorage(mot_path);
  EXPECT_TRUE(mot_back.in_degrees);
  EXPECT_TRUE(mot_back.warnings.empty());
  EXPECT_EQ(std::find(mot_back.description.begin(), mot_back.description.end(), "datarows 302"),
            mot_back.description.end());
  EXPECT_TRUE((mot_back.data.array() == mot.data.array()).all());
}

TEST(Storage, WriterRejectsWhatCannotBeReadBack) {
  Table t;
  t.labels = {"time", "a"};
  t.data = Eigen::MatrixXd::Zero(2, 2);
  t.data(1, 0) = 1.0;
  EXPECT_NO_THROW(formatStorage(t, "ok"));
  EXPECT_THROW(formatStorage(t, ""), StorageError);
  EXPECT_THROW(formatStorage(t, "two\nlines"), StorageError);
  EXPECT_THROW(formatStorage(t, "nRows=3"), StorageError);

  Table spaced = t;
  spaced.labels[1] = "knee angle";  // the legacy reader would split it
  EXPECT_THROW(formatStorage(spaced, "x"), StorageError);
  Table no_time = t;
  no_time.labels[0] = "frame";
  EXPECT_THROW(formatStorage(no_time, "x"), StorageError);
  Table wrong_count = t;
  wrong_count.labels.push_back("b");
  EXPECT_THROW(formatStorage(wrong_count, "x"), StorageError);

  Table nan = t;
  nan.data(1, 1) = std::numeric_limits<double>::quiet_NaN();
  try {
    formatStorage(nan, "x");
    FAIL() << "NaN written";
  } catch (const StorageError& e) {
    EXPECT_EQ(e.dataRow(), 2);
    EXPECT_EQ(e.column(), "a");
  }
  EXPECT_THROW(writeStorage("/nonexistent-dir/x.sto", t, "x"), OutputError);
}
