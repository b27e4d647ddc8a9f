#include "emg/emg_onoff.hpp"

#include <cmath>

namespace girdle::emg {

namespace {

void checkOptions(const OnOffOptions& o) {
  if (!(o.rms_window_s > 0.0)) throw EmgError("the RMS window must be positive");
  if (!(o.rest_end_s > o.rest_start_s)) throw EmgError("the resting interval must end after it starts");
  if (!(o.k_sd >= 0.0)) throw EmgError("the threshold factor k must be >= 0");
  if (!(o.min_on_s >= 0.0) || !(o.min_off_s >= 0.0)) throw EmgError("minimum on and off durations must be >= 0");
}

/// Centred moving RMS with a window of w samples (shrinking at the ends), by prefix sums.
Eigen::VectorXd movingRms(const Eigen::VectorXd& x, int w) {
  const Eigen::Index n = x.size();
  Eigen::VectorXd prefix(n + 1);
  prefix[0] = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + x[i] * x[i];
  Eigen::VectorXd out(n);
  const int half = w / 2;
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Index a = std::max<Eigen::Index>(0, i - half), b = std::min<Eigen::Index>(n, i + half + 1);
    out[i] = std::sqrt((prefix[b] - prefix[a]) / static_cast<double>(b - a));
  }
  return out;
}

}  // namespace

bool isOn(const std::vector<Interval>& intervals, double t) {
  for (const Interval& i : intervals)
    if (t >= i.on_s && t <= i.off_s) return true;
  return false;
}

ChannelOnOff detectOnOff(const Eigen::VectorXd& time, const Eigen::VectorXd& signal, const OnOffOptions& o,
                         const std::string& channel) {
  checkOptions(o);
  const std::string who = channel.empty() ? "EMG" : "EMG channel '" + channel + "'";
  const Eigen::Index n = time.size();
  if (signal.size() != n) throw EmgError(who + ": time and signal differ in length");
  if (n < 3) throw EmgError(who + ": fewer than 3 samples");
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!std::isfinite(time[i]) || !std::isfinite(signal[i]))
      throw EmgError(who + ": sample " + std::to_string(i + 1) + " (t = " + std::to_string(time[i]) +
                     " s) is not finite");
    if (i > 0 && !(time[i] > time[i - 1]))
      throw EmgError(who + ": time does not increase at sample " + std::to_string(i + 1));
  }
  std::vector<Eigen::Index> rest;
  for (Eigen::Index i = 0; i < n; ++i)
    if (time[i] >= o.rest_start_s && time[i] <= o.rest_end_s) rest.push_back(i);
  if (rest.size() < 3)
    throw EmgError(who + ": the resting interval " + std::to_string(o.rest_start_s) + "-" +
                   std::to_string(o.rest_end_s) + " s holds fewer than 3 samples");

  ChannelOnOff out;
  out.channel = channel;
  if (o.envelope_input) {
    out.envelope = signal;
  } else {
    double offset = 0.0;
    for (Eigen::Index i : rest) offset += signal[i];
    offset /= static_cast<double>(rest.size());
    const double dt = (time[n - 1] - time[0]) / static_cast<double>(n - 1);
    const int w = std::max(1, static_cast<int>(std::lround(o.rms_window_s / dt)));
    out.envelope = movingRms((signal.array() - offset).abs().matrix(), w);
  }
  double mean = 0.0, sq = 0.0;
  for (Eigen::Index i : rest) mean += out.envelope[i];
  mean /= static_cast<double>(rest.size());
  for (Eigen::Index i : rest) sq += (out.envelope[i] - mean) * (out.envelope[i] - mean);
  out.baseline_mean = mean;
  out.baseline_sd = std::sqrt(sq / static_cast<double>(rest.size() - 1));
  out.threshold = mean + o.k_sd * out.baseline_sd;

  // Raw intervals, then drop short bursts, then close short gaps.
  std::vector<Interval> raw;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (out.envelope[i] <= out.threshold) continue;
    Eigen::Index j = i;
    while (j + 1 < n && out.envelope[j + 1] > out.threshold) ++j;
    raw.push_back({time[i], time[j]});
    i = j;
  }
  std::vector<Interval> kept;
  for (const Interval& r : raw)
    if (r.off_s - r.on_s >= o.min_on_s) kept.push_back(r);
  for (const Interval& k : kept) {
    if (!out.intervals.empty() && k.on_s - out.intervals.back().off_s < o.min_off_s)
      out.intervals.back().off_s = k.off_s;
    else
      out.intervals.push_back(k);
  }
  return out;
}

}  // namespace girdle::emg
