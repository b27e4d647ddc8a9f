// EMG on/off detection on synthesised signals with known on/off times, noise and an
// electrode offset, and the comparison of model activations with EMG on/off.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <filesystem>
#include <fstream>

#include "emg/emg_compare.hpp"
#include "emg/emg_onoff.hpp"
#include "emg/emg_table.hpp"

using namespace girdle::emg;

namespace {

constexpr double kRate = 1000.0;  // Hz

/// Raw EMG: zero-mean Gaussian noise of amplitude `rest_sd` at rest and `burst_sd` inside the
/// bursts, plus a constant electrode offset.
Eigen::VectorXd synthesise(const Eigen::VectorXd& t, const std::vector<Interval>& bursts, double rest_sd,
                           double burst_sd, double offset, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::VectorXd x(t.size());
  for (Eigen::Index i = 0; i < t.size(); ++i) x[i] = offset + (isOn(bursts, t[i]) ? burst_sd : rest_sd) * n(rng);
  return x;
}

Eigen::VectorXd times(double duration) {
  const int n = static_cast<int>(duration * kRate) + 1;
  return Eigen::VectorXd::LinSpaced(n, 0.0, duration);
}

}  // namespace

TEST(EmgOnOff, DetectsKnownBurstsWithinOneRmsWindow) {
  const Eigen::VectorXd t = times(7.0);
  const std::vector<Interval> truth = {{1.2, 2.5}, {3.1, 3.6}, {4.8, 6.9}};
  OnOffOptions o;  // 0.1 s window, rest 0–0.5 s, 3 SD
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const ChannelOnOff c = detectOnOff(t, synthesise(t, truth, 0.01, 0.2, 0.35, seed), o, "DLT");
    ASSERT_EQ(c.intervals.size(), truth.size()) << "seed " << seed;
    for (std::size_t k = 0; k < truth.size(); ++k) {
      EXPECT_NEAR(c.intervals[k].on_s, truth[k].on_s, o.rms_window_s) << "seed " << seed << " burst " << k;
      EXPECT_NEAR(c.intervals[k].off_s, truth[k].off_s, o.rms_window_s) << "seed " << seed << " burst " << k;
    }
    EXPECT_GT(c.threshold, c.baseline_mean);
  }
}

TEST(EmgOnOff, QuietChannelIsOffAndShortSpikesAreDropped) {
  const Eigen::VectorXd t = times(5.0);
  OnOffOptions o;
  EXPECT_TRUE(detectOnOff(t, synthesise(t, {}, 0.01, 0.0, 0.0, 9), o).intervals.empty());
  // A 10 ms spike is shorter than min_on + the window's spread: dropped; a 1 s burst is kept.
  o.rms_window_s = 0.02;
  o.min_on_s = 0.1;
  const ChannelOnOff c = detectOnOff(t, synthesise(t, {{1.0, 1.01}, {2.0, 3.0}}, 0.01, 0.3, 0.0, 4), o);
  ASSERT_EQ(c.intervals.size(), 1u);
  EXPECT_NEAR(c.intervals[0].on_s, 2.0, o.rms_window_s);
}

TEST(EmgOnOff, ShortGapsAreClosedAndEnvelopeInputIsUsedAsIs) {
  const Eigen::VectorXd t = times(4.0);
  Eigen::VectorXd env = Eigen::VectorXd::Constant(t.size(), 0.1);
  for (Eigen::Index i = 0; i < t.size(); ++i)
    if ((t[i] >= 1.0 && t[i] <= 2.0) || (t[i] > 2.02 && t[i] <= 3.0)) env[i] = 1.0;
  env += (0.001 * (2.0 * M_PI * 20.0 * t.array()).sin()).matrix();  // a baseline with spread
  OnOffOptions o;
  o.envelope_input = true;
  o.min_off_s = 0.05;
  const ChannelOnOff c = detectOnOff(t, env, o);
  ASSERT_EQ(c.intervals.size(), 1u);  // the 20 ms dip does not switch the muscle off
  EXPECT_NEAR(c.intervals[0].on_s, 1.0, 1.5 / kRate);
  EXPECT_NEAR(c.intervals[0].off_s, 3.0, 1.5 / kRate);
  EXPECT_EQ(c.envelope, env);
}

TEST(EmgOnOff, BadInputIsRejectedNamingTheSample) {
  Eigen::VectorXd t = times(1.0), x = Eigen::VectorXd::Zero(t.size());
  x[10] = std::nan("");
  try {
    detectOnOff(t, x, {}, "SRA");
    FAIL() << "a NaN sample must be rejected";
  } catch (const EmgError& e) {
    EXPECT_NE(std::string(e.what()).find("SRA"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("sample 11"), std::string::npos) << e.what();
  }
  OnOffOptions o;
  o.rest_start_s = 5.0;
  o.rest_end_s = 6.0;
  EXPECT_THROW(detectOnOff(t, Eigen::VectorXd::Zero(t.size()), o), EmgError);  // no sample at rest
  o = {};
  o.rms_window_s = 0.0;
  EXPECT_THROW(detectOnOff(t, Eigen::VectorXd::Zero(t.size()), o), EmgError);
}

TEST(EmgCompare, AgreementOnsetOffsetAndMae) {
  // Model at 20 Hz: SRAs on from 1.0 to 3.0 s, SRAm never; EMG channel "Serratus" on 1.2–3.0 s.
  const Eigen::VectorXd time = Eigen::VectorXd::LinSpaced(141, 0.0, 7.0);
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(141, 2);
  for (int k = 0; k < 141; ++k)
    if (time[k] >= 1.0 && time[k] <= 3.0) a(k, 0) = 0.3;
  ChannelOnOff emg;
  emg.channel = "Serratus";
  emg.intervals = {{1.2, 3.0}};
  const Eigen::VectorXd emg_time = Eigen::VectorXd::LinSpaced(701, 0.0, 7.0);
  emg.envelope = Eigen::VectorXd::Zero(701);
  for (int i = 0; i < 701; ++i)
    if (emg_time[i] >= 1.0 && emg_time[i] <= 3.0) emg.envelope[i] = 2.0;
  const auto map = parseChannelMap("# serratus\nSerratus: SRAs, SRAm\n", "map.txt");
  const auto r = compareWithEmg(time, a, {"SRAs", "SRAm"}, map, emg_time, {emg});
  ASSERT_EQ(r.size(), 1u);
  // Frames 1.0, 1.05, 1.1, 1.15 s: model on, EMG off; all others agree.
  EXPECT_NEAR(r[0].agreement, 137.0 / 141.0, 1e-12);
  EXPECT_NEAR(r[0].onset_diff_s, -0.2, 1e-9);
  EXPECT_NEAR(r[0].offset_diff_s, 0.0, 1e-9);
  EXPECT_NEAR(r[0].mae, 0.0, 1e-12);  // the normalised envelope equals the normalised activation
  ASSERT_EQ(r[0].model_intervals.size(), 1u);
}

TEST(EmgCompare, MapErrorsNameTheLine) {
  EXPECT_THROW(parseChannelMap("Serratus SRAs\n", "m.txt"), EmgError);
  try {
    parseChannelMap("A: SRAs\n\nA: SRAm\n", "m.txt");
    FAIL();
  } catch (const EmgError& e) {
    EXPECT_NE(std::string(e.what()).find("m.txt line 3"), std::string::npos) << e.what();
  }
  ChannelOnOff c;
  c.channel = "A";
  c.envelope = Eigen::VectorXd::Zero(3);
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(3, 0.0, 1.0);
  const auto map = parseChannelMap("A: NOPE\n", "m.txt");
  EXPECT_THROW(compareWithEmg(t, Eigen::MatrixXd::Zero(3, 1), {"SRAs"}, map, t, {c}), EmgError);
  const auto map2 = parseChannelMap("B: SRAs\n", "m.txt");
  EXPECT_THROW(compareWithEmg(t, Eigen::MatrixXd::Zero(3, 1), {"SRAs"}, map2, t, {c}), EmgError);
}

// EMG files are read strictly (emg/emg_table.hpp): no channel, two channels of one name and a
// bad value each stop the read with one line naming the file (issue 18: the first of two
// same-named channels was lost, a file without channels gave an empty result, and a bad value's
// error said "treated as missing" while the command stopped).
TEST(EmgTable, BadFilesAreRefusedByName) {
  const auto dir = std::filesystem::temp_directory_path() / "girdle_emg_table_test";
  std::filesystem::create_directories(dir);
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream((dir / name).string()) << text;
    return (dir / name).string();
  };
  const auto message = [](const std::string& path) {
    try {
      girdle::emg::readEmgTable(path);
    } catch (const girdle::emg::EmgError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string none = write("none.csv", "time\n0\n0.001\n0.002\n0.003\n");
  EXPECT_NE(message(none).find("none.csv: no channel"), std::string::npos) << message(none);
  const std::string twice = write("twice.csv", "time,DLT,DLT\n0,1,2\n0.001,1,2\n0.002,1,2\n");
  EXPECT_NE(message(twice).find("two channels are named 'DLT' (columns 2 and 3)"), std::string::npos) << message(twice);
  const std::string bad = write("bad.csv", "time,DLT\n0,1\n0.001,x\n0.002,1\n0.003,1\n");
  const std::string m = message(bad);
  EXPECT_NE(m.find("bad.csv line 3"), std::string::npos) << m;
  EXPECT_EQ(m.find("treated as missing"), std::string::npos) << m;
  EXPECT_NE(m.find("an EMG file may have no missing or bad value"), std::string::npos) << m;
  std::filesystem::remove_all(dir);
}
