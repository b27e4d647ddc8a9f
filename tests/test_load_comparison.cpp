// Predicted against measured joint loads: the OrthoLoad and CSV readers (exact values, gaps,
// errors with file and line), the metrics on a series small enough to compute by hand, frame
// exclusion, the automatic time offset, and the reading of a solve's folder.
#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "io/measured_load_reader.hpp"
#include "report/load_comparison.hpp"
#include "report/load_comparison_output.hpp"
#include "report/predicted_load.hpp"
#include "report/result_tables.hpp"

using namespace girdle;
using namespace girdle::report;

namespace {

const std::string kS8R = std::string(GIRDLE_TEST_DATA) + "/orthoload-s8r/S8R_200809_1_39_MSffkg1_tx_first40.txt";

std::string readText(const std::string& path) {
  std::ifstream f(path);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

// The message of the MeasuredLoadError that parsing `text` throws ("" if none).
std::string parseError(const std::string& text) {
  try {
    parseMeasuredLoad(text, "m.csv");
  } catch (const MeasuredLoadError& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

PredictedLoad predicted(std::vector<double> t, std::vector<double> F) {
  PredictedLoad p;
  p.load.time_s = std::move(t);
  p.load.F_N = std::move(F);
  return p;
}

LoadSeries measured(std::vector<double> t, std::vector<double> F) { return {std::move(t), std::move(F), {}, {}, {}}; }

// A folder with reactions_N.csv (joints GH and SC), frames.csv and optionally gh_stability.csv.
std::filesystem::path resultDir(const std::string& name, const std::string& frames_csv) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("girdle_load_cmp_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "reactions_N.csv") << "time,SC_fx,SC_fy,SC_fz,SC_f,GH_fx,GH_fy,GH_fz,GH_f\n"
                                            "0,1,0,0,1,3,4,0,5\n0.1,1,0,0,1,0,6,8,10\n0.2,1,0,0,1,0,0,7,7\n";
  std::ofstream(dir / "frames.csv") << frames_csv;
  return dir;
}

}  // namespace

TEST(MeasuredLoadReader, ReadsTheOrthoLoadS8RRowsExactly) {
  const MeasuredLoad m = readMeasuredLoad(kS8R);
  EXPECT_EQ(m.format, "orthoload");
  ASSERT_EQ(m.time_s.size(), 40u);
  ASSERT_TRUE(m.hasComponents());
  EXPECT_FALSE(m.resultant_computed);
  EXPECT_TRUE(m.skipped_lines.empty());
  // First and last rows as in the file: 0.812 -36.30 -135.01 -102.72 173.48 / 1.213 ... 164.74.
  EXPECT_DOUBLE_EQ(m.time_s.front(), 0.812);
  EXPECT_DOUBLE_EQ(m.Fx_N.front(), -36.30);
  EXPECT_DOUBLE_EQ(m.Fy_N.front(), -135.01);
  EXPECT_DOUBLE_EQ(m.Fz_N.front(), -102.72);
  EXPECT_DOUBLE_EQ(m.F_N.front(), 173.48);
  EXPECT_DOUBLE_EQ(m.time_s.back(), 1.213);
  EXPECT_DOUBLE_EQ(m.Fz_N.back(), -98.41);
  EXPECT_DOUBLE_EQ(m.F_N.back(), 164.74);
  // Fg is the resultant of the components (to the file's rounding).
  for (std::size_t i = 0; i < m.time_s.size(); ++i)
    EXPECT_NEAR(std::hypot(m.Fx_N[i], m.Fy_N[i], m.Fz_N[i]), m.F_N[i], 0.02) << i;
}

TEST(MeasuredLoadReader, RefusesAForceUnitOtherThanNewton) {
  std::string text = readText(kS8R);
  const auto units = text.find("[s]\t[N]");
  ASSERT_NE(units, std::string::npos);
  text.replace(units, 7, "[s]\t[kN]");
  const std::string e = parseError(text);
  EXPECT_TRUE(contains(e, "m.csv line 27, column 'Fgx': unit [kN], expected [N]")) << e;
}

TEST(MeasuredLoadReader, CsvWithoutResultantComputesIt) {
  const MeasuredLoad m = parseMeasuredLoad("Time,FX,fy,Fz,Mx\n0,3,4,0,9\n0.1,0,0,2,9\n0.2,1,2,2,9\n", "m.csv");
  EXPECT_EQ(m.format, "csv");
  EXPECT_TRUE(m.resultant_computed);
  EXPECT_EQ(m.F_N, (std::vector<double>{5.0, 2.0, 3.0}));
  EXPECT_EQ(m.Fx_N, (std::vector<double>{3.0, 0.0, 1.0}));
  // A resultant column is taken as given.
  const MeasuredLoad r = parseMeasuredLoad("time,F\n0,10\n1,12\n", "m.csv");
  EXPECT_FALSE(r.resultant_computed);
  EXPECT_FALSE(r.hasComponents());
  EXPECT_EQ(r.F_N, (std::vector<double>{10.0, 12.0}));
}

TEST(MeasuredLoadReader, GapRowsAreSkippedAndTheirLinesKept) {
  const MeasuredLoad m = parseMeasuredLoad("time,Fx,Fy,Fz\n0,1,0,0\n0.1,,0,0\n0.2,nan,0,0\n0.3,0,1,0\n", "m.csv");
  EXPECT_EQ(m.time_s, (std::vector<double>{0.0, 0.3}));
  EXPECT_EQ(m.skipped_lines, (std::vector<int>{3, 4}));
}

TEST(MeasuredLoadReader, MalformedFilesNameFileLineAndColumn) {
  EXPECT_TRUE(
      contains(parseError("time,Fx,Fy,Fz\n0,1,2,3\n0.1,1,x2,3\n"), "m.csv line 3, column 'Fy': 'x2' is not a number"));
  EXPECT_TRUE(contains(parseError("time,Fx,Fy,Fz\n0,1,2,3\n0.1,1,2\n"), "m.csv line 3: 3 fields, the header has 4"));
  EXPECT_TRUE(contains(parseError("time,Fx,Fy,Fz\n0,1,2,3\n0,1,2,3\n"), "m.csv line 3: time 0 does not increase"));
  EXPECT_TRUE(contains(parseError("time,Fx,Fy\n0,1,2\n0.1,1,2\n"), "column Fz missing"));
  EXPECT_TRUE(contains(parseError("time,Mx\n0,1\n"), "no force columns"));
  EXPECT_TRUE(contains(parseError("time,F\n0,1\n"), "1 usable samples, need at least 2"));
  EXPECT_TRUE(contains(parseError("Patient: S8R\nTime:\nsome text\n"), "not a measured-load file"));
  EXPECT_TRUE(contains(parseError(""), "m.csv is empty"));
  // OrthoLoad rows are checked the same way.
  std::string text = readText(kS8R);
  const auto row = text.find("0.822\t-37.59");
  ASSERT_NE(row, std::string::npos);
  text.replace(row, 12, "0.822\t-37,59");
  EXPECT_TRUE(contains(parseError(text), "m.csv line 29, column 'Fgx': '-37,59' is not a number")) << parseError(text);
  try {
    readMeasuredLoad("/nonexistent/m.txt");
    ADD_FAILURE();
  } catch (const MeasuredLoadError& e) {
    EXPECT_TRUE(contains(e.what(), "/nonexistent/m.txt: cannot open the file")) << e.what();
  }
}

TEST(LoadComparison, MetricsMatchHandComputedValues) {
  // d = predicted − measured = 0, 1, −1, 1: bias 1/4, RMSE sqrt(3/4);
  // r = Σ dp·dm / sqrt(Σ dp² Σ dm²) = 4.5 / sqrt(5 · 6.75).
  const LoadComparison c =
      compareLoads(predicted({0, 1, 2, 3}, {1, 2, 3, 4}), measured({0, 1, 2, 3}, {1, 1, 4, 3}), 0.0);
  EXPECT_EQ(c.compared, 4);
  EXPECT_DOUBLE_EQ(c.resultant.bias_N, 0.25);
  EXPECT_DOUBLE_EQ(c.resultant.rmse_N, std::sqrt(0.75));
  EXPECT_NEAR(c.resultant.correlation, 4.5 / std::sqrt(5.0 * 6.75), 1e-14);
  EXPECT_DOUBLE_EQ(c.measured_peak.F_N, 4.0);
  EXPECT_DOUBLE_EQ(c.measured_peak.time_s, 2.0);
  EXPECT_DOUBLE_EQ(c.predicted_peak.F_N, 4.0);
  EXPECT_DOUBLE_EQ(c.predicted_peak.time_s, 3.0);
  EXPECT_DOUBLE_EQ(c.rmse_percent_of_measured_peak, 100.0 * std::sqrt(0.75) / 4.0);
}

TEST(LoadComparison, InterpolatesTheMeasurementAtTheOffsetTime) {
  // Measured F = 10 t; predicted frame t is compared with t + 0.5.
  const LoadComparison c =
      compareLoads(predicted({0.0, 0.25, 1.0}, {5.0, 7.5, 15.0}), measured({0, 1, 2}, {0, 10, 20}), 0.5);
  EXPECT_DOUBLE_EQ(c.measured_F_N[1], 7.5);
  EXPECT_DOUBLE_EQ(c.measured_time_s[2], 1.5);
  EXPECT_NEAR(c.resultant.rmse_N, 0.0, 1e-12);
  // The measured peak within the overlap (t_meas 0.5 … 1.5) is the value at its end, not 20 N.
  EXPECT_DOUBLE_EQ(c.measured_peak.F_N, 15.0);
  EXPECT_DOUBLE_EQ(c.measured_peak.measured_time_s, 1.5);
}

TEST(LoadComparison, ExcludesUnsolvedAndOutOfSpanFramesAndCountsThem) {
  PredictedLoad p = predicted({0, 1, 2, 3, 4, 5}, {1, 1000, 3, 4, 7, 9});
  p.kept = {true, false, true, true, true, true};
  p.load.F_N[4] = std::nan("");  // a frame without a finite result
  const LoadComparison c = compareLoads(p, measured({0, 1, 2, 3}, {1, 1, 4, 3}), 0.0);
  EXPECT_EQ(c.frames, 6);
  EXPECT_EQ(c.compared, 3);
  EXPECT_EQ(c.not_solved, 1);
  EXPECT_EQ(c.non_finite, 1);
  EXPECT_EQ(c.outside_measured, 1);
  EXPECT_EQ(c.status[1], FrameStatus::kNotSolved);
  EXPECT_EQ(c.status[5], FrameStatus::kOutsideMeasured);
  // The same as comparing frames 0, 2, 3 alone: d = 0, −1, 1.
  EXPECT_DOUBLE_EQ(c.resultant.bias_N, 0.0);
  EXPECT_DOUBLE_EQ(c.resultant.rmse_N, std::sqrt(2.0 / 3.0));
  EXPECT_DOUBLE_EQ(c.predicted_peak.F_N, 4.0);
  // No frame left: an error, not a table of NaN.
  EXPECT_THROW(compareLoads(p, measured({0, 1, 2, 3}, {1, 1, 4, 3}), 100.0), std::invalid_argument);
}

TEST(LoadComparison, FramesInAGapOfTheMeasurementAreExcluded) {
  // Samples every 0.1 s with a 1-s hole (rows skipped): 5 × the median spacing is the limit.
  std::vector<double> t, F;
  for (int k = 0; k <= 30; ++k)
    if (k <= 10 || k >= 20) t.push_back(0.1 * k), F.push_back(1.0);
  const LoadComparison c = compareLoads(predicted({0.5, 1.5, 2.5}, {1, 1, 1}), measured(t, F), 0.0);
  EXPECT_EQ(c.in_measured_gap, 1);
  EXPECT_EQ(c.status[1], FrameStatus::kInMeasuredGap);
  EXPECT_EQ(c.compared, 2);
}

TEST(LoadComparison, ComponentsAndElevationBands) {
  PredictedLoad p = predicted({0, 1, 2, 3}, {1, 2, 3, 4});
  p.load.Fx_N = {1, 2, 3, 4};
  p.load.Fy_N = {0, 0, 0, 0};
  p.load.Fz_N = {-1, -1, -1, -1};
  p.elevation_deg = {10, 20, 40, 50};
  LoadSeries m = measured({0, 1, 2, 3}, {1, 1, 4, 3});
  m.Fx_N = {1, 1, 4, 3};
  m.Fy_N = {1, 1, 1, 1};
  m.Fz_N = {-1, -1, -1, -1};
  const LoadComparison c = compareLoads(p, m, 0.0);
  ASSERT_TRUE(c.has_components);
  EXPECT_DOUBLE_EQ(c.components[0].rmse_N, std::sqrt(0.75));
  EXPECT_DOUBLE_EQ(c.components[1].bias_N, -1.0);
  EXPECT_DOUBLE_EQ(c.components[2].rmse_N, 0.0);
  EXPECT_TRUE(std::isnan(c.components[2].correlation));  // constant: r undefined
  ASSERT_EQ(c.elevation_bands.size(), 2u);
  EXPECT_EQ(c.elevation_bands[0].from_deg, 0.0);
  EXPECT_EQ(c.elevation_bands[0].metrics.n, 2);
  EXPECT_DOUBLE_EQ(c.elevation_bands[0].metrics.bias_N, 0.5);  // d = 0, 1
  EXPECT_DOUBLE_EQ(c.elevation_bands[1].mean_measured_N, 3.5);
  EXPECT_DOUBLE_EQ(c.measured_peak.elevation_deg, 40.0);
  // The JSON has every figure, null where undefined.
  LoadComparisonInputs in;
  in.joint = "GH";
  in.offset_method = "default";
  in.components_source = "test";
  const nlohmann::json j = loadComparisonJson(c, in, p, m);
  EXPECT_EQ(j["frames"]["compared"], 4);
  EXPECT_TRUE(j["components"]["Fz"]["correlation"].is_null());
  EXPECT_EQ(j["by_elevation"]["bands"].size(), 2u);
  EXPECT_EQ(j["alignment"]["convention"], "t_measured = t_predicted + offset_s");
  const std::string csv = loadComparisonCsv(c, p);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "time,measured_time,humerus_elevation_deg,measured_F_N,predicted_F_N,measured_Fx_N,measured_Fy_N,"
            "measured_Fz_N,predicted_Fx_N,predicted_Fy_N,predicted_Fz_N,status");
  const std::string html = loadComparisonHtml(c, in, p, m);
  EXPECT_EQ(std::count(html.begin(), html.end(), '\0'), 0);
  std::size_t svgs = 0;
  for (auto k = html.find("<svg"); k != std::string::npos; k = html.find("<svg", k + 1)) ++svgs;
  EXPECT_EQ(svgs, 2u);  // against time and against elevation
}

TEST(LoadComparison, AutoOffsetRecoversAKnownShiftWithinOneSample) {
  // A non-periodic measured trace at 100 Hz over 0–20 s; the prediction (20 Hz, 7 s) is the
  // same shape at t + 3.27 s, scaled and biased (correlation does not care), plus unsolved frames.
  const auto shape = [](double t) {
    return 300.0 + 800.0 * std::exp(-(t - 5.0) * (t - 5.0) / 2.0) + 400.0 * std::exp(-(t - 9.0) * (t - 9.0) / 0.5) +
           100.0 * std::sin(1.3 * t);
  };
  LoadSeries m;
  for (int k = 0; k <= 2000; ++k) m.time_s.push_back(0.01 * k), m.F_N.push_back(shape(0.01 * k));
  const double true_offset_s = 3.27;
  PredictedLoad p;
  for (int k = 0; k <= 140; ++k) {
    const double t = 0.05 * k;
    p.load.time_s.push_back(t);
    p.load.F_N.push_back(50.0 + 0.6 * shape(t + true_offset_s));
    p.kept.push_back(k % 17 != 5);
  }
  const TimeOffsetSearch s = findTimeOffset(p, m);
  EXPECT_NEAR(s.offset_s, true_offset_s, 0.01 + 1e-12);
  EXPECT_GT(s.correlation, 0.9999);
  EXPECT_FALSE(s.at_range_edge);
  // Every offset searched keeps half the predicted 7 s inside the measured 20 s.
  EXPECT_NEAR(s.range_lo_s, 0.0 - 7.0 + 3.5, 1e-12);
  EXPECT_NEAR(s.range_hi_s, 20.0 - 0.0 - 3.5, 1e-12);
  EXPECT_NEAR(s.fine_step_s, 0.01, 1e-12);
  // A measurement shorter than half the prediction cannot be aligned.
  EXPECT_THROW(findTimeOffset(p, measured({0, 1, 2}, {1, 2, 1})), std::invalid_argument);
}

TEST(PredictedJointLoad, ReadsTheJointAndDropsUnsolvedFrames) {
  // Frame 1 is neither ok nor within tolerance (excluded); frame 2 is within tolerance (kept).
  const auto dir =
      resultDir("frames", "time,ok,within_tolerance,humerus_elevation_deg\n0,1,1,10\n0.1,0,0,20\n0.2,0,1,30\n");
  std::ofstream(dir / "gh_stability.csv") << "time,glenoid_Fx_anterior_N,glenoid_Fy_superior_N,glenoid_Fz_lateral_N\n"
                                             "0,1,2,3\n0.1,4,5,6\n0.2,7,8,9\n";
  const PredictedJointLoad gh = readPredictedJointLoad(dir, "GH");
  EXPECT_EQ(gh.joints, (std::vector<std::string>{"SC", "GH"}));
  EXPECT_EQ(gh.predicted.load.F_N, (std::vector<double>{5, 10, 7}));
  EXPECT_EQ(gh.predicted.kept, (std::vector<bool>{true, false, true}));
  EXPECT_EQ(gh.predicted.elevation_deg, (std::vector<double>{10, 20, 30}));
  EXPECT_EQ(gh.predicted.load.Fz_N, (std::vector<double>{3, 6, 9}));
  EXPECT_FALSE(gh.components_source.empty());
  // Another joint has no implant-frame components.
  const PredictedJointLoad sc = readPredictedJointLoad(dir, "SC");
  EXPECT_FALSE(sc.predicted.load.hasComponents());
  // The excluded frame is not compared.
  const LoadComparison c = compareLoads(gh.predicted, measured({0, 0.2}, {5, 7}), 0.0);
  EXPECT_EQ(c.not_solved, 1);
  EXPECT_EQ(c.compared, 2);
  EXPECT_DOUBLE_EQ(c.resultant.rmse_N, 0.0);
  std::filesystem::remove_all(dir);
}

TEST(PredictedJointLoad, ErrorsNameTheJointsTheFileAndTheColumn) {
  const auto dir = resultDir("errors", "time,ok,humerus_elevation_deg\n0,1,10\n0.1,1,20\n0.2,1,30\n");
  const auto message = [&](const std::string& joint) -> std::string {
    try {
      readPredictedJointLoad(dir, joint);
    } catch (const ReportError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_TRUE(
      contains(message("ELBOW"), "unknown joint 'ELBOW': " + (dir / "reactions_N.csv").string() + " has SC, GH"))
      << message("ELBOW");
  EXPECT_TRUE(contains(message("GH"), (dir / "frames.csv").string() + ": no column 'within_tolerance'"))
      << message("GH");
  std::filesystem::remove(dir / "frames.csv");
  EXPECT_TRUE(contains(message("GH"), "missing " + (dir / "frames.csv").string())) << message("GH");
  std::filesystem::remove_all(dir);
}
