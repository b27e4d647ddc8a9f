#include "emg/emg_compare.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "io/text.hpp"

namespace girdle::emg {

namespace {

/// Linear interpolation of y(x) at xi (clamped at the ends).
double interpolate(const Eigen::VectorXd& x, const Eigen::VectorXd& y, double xi) {
  if (xi <= x[0]) return y[0];
  if (xi >= x[x.size() - 1]) return y[y.size() - 1];
  const auto it = std::upper_bound(x.data(), x.data() + x.size(), xi);
  const Eigen::Index j = it - x.data();
  const double w = (xi - x[j - 1]) / (x[j] - x[j - 1]);
  return (1.0 - w) * y[j - 1] + w * y[j];
}

std::vector<Interval> intervalsOf(const Eigen::VectorXd& time, const std::vector<bool>& on) {
  std::vector<Interval> out;
  for (std::size_t i = 0; i < on.size(); ++i) {
    if (!on[i]) continue;
    std::size_t j = i;
    while (j + 1 < on.size() && on[j + 1]) ++j;
    out.push_back({time[static_cast<Eigen::Index>(i)], time[static_cast<Eigen::Index>(j)]});
    i = j;
  }
  return out;
}

}  // namespace

std::vector<ChannelMap> parseChannelMap(const std::string& text, const std::string& source) {
  std::vector<ChannelMap> out;
  std::istringstream in(text);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const auto colon = t.rfind(':');
    const std::string where = source + " line " + std::to_string(number);
    if (colon == std::string::npos) throw EmgError(where + ": expected 'channel: SEG1, SEG2, ...'");
    ChannelMap m;
    m.channel = trim(t.substr(0, colon));
    m.line = number;
    for (const std::string& s : splitFields(t.substr(colon + 1), ','))
      if (!s.empty()) m.segments.push_back(s);
    if (m.channel.empty()) throw EmgError(where + ": no channel name before ':'");
    if (m.segments.empty()) throw EmgError(where + ": channel '" + m.channel + "' maps to no segment");
    for (const ChannelMap& seen : out)
      if (seen.channel == m.channel)
        throw EmgError(where + ": channel '" + m.channel + "' is mapped twice (also line " + std::to_string(seen.line) +
                       ")");
    out.push_back(m);
  }
  if (out.empty()) throw EmgError(source + ": the map names no channel");
  return out;
}

std::vector<ChannelMap> readChannelMap(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw EmgError("cannot read the channel map " + path);
  std::stringstream ss;
  ss << f.rdbuf();
  return parseChannelMap(ss.str(), path);
}

std::vector<ChannelAgreement> compareWithEmg(const Eigen::VectorXd& time, const Eigen::MatrixXd& activations,
                                             const std::vector<std::string>& segments,
                                             const std::vector<ChannelMap>& map, const Eigen::VectorXd& emg_time,
                                             const std::vector<ChannelOnOff>& emg, const CompareOptions& options) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Eigen::Index frames = time.size();
  if (activations.rows() != frames || activations.cols() != static_cast<Eigen::Index>(segments.size()))
    throw EmgError("activations must be frames x segments");
  std::vector<ChannelAgreement> out;
  for (const ChannelMap& m : map) {
    const auto channel =
        std::find_if(emg.begin(), emg.end(), [&](const ChannelOnOff& c) { return c.channel == m.channel; });
    if (channel == emg.end())
      throw EmgError("map line " + std::to_string(m.line) + ": the EMG file has no channel '" + m.channel + "'");
    Eigen::VectorXd a = Eigen::VectorXd::Zero(frames);
    for (const std::string& s : m.segments) {
      const auto it = std::find(segments.begin(), segments.end(), s);
      if (it == segments.end())
        throw EmgError("map line " + std::to_string(m.line) + ": the results have no segment '" + s + "'");
      a = a.cwiseMax(activations.col(it - segments.begin()));
    }
    ChannelAgreement r;
    r.channel = m.channel;
    r.segments = m.segments;
    std::vector<bool> model_on(static_cast<std::size_t>(frames));
    int same = 0;
    for (Eigen::Index t = 0; t < frames; ++t) {
      model_on[static_cast<std::size_t>(t)] = a[t] > options.activation_threshold;
      same += model_on[static_cast<std::size_t>(t)] == isOn(channel->intervals, time[t]);
    }
    r.agreement = static_cast<double>(same) / static_cast<double>(frames);
    r.model_intervals = intervalsOf(time, model_on);
    const bool both = !r.model_intervals.empty() && !channel->intervals.empty();
    r.onset_diff_s = both ? r.model_intervals.front().on_s - channel->intervals.front().on_s : nan;
    r.offset_diff_s = both ? r.model_intervals.back().off_s - channel->intervals.back().off_s : nan;
    const double emax = channel->envelope.maxCoeff(), amax = a.maxCoeff();
    if (emax > 0.0 && amax > 0.0) {
      double sum = 0.0;
      for (Eigen::Index t = 0; t < frames; ++t)
        sum += std::abs(interpolate(emg_time, channel->envelope, time[t]) / emax - a[t] / amax);
      r.mae = sum / static_cast<double>(frames);
    } else {
      r.mae = nan;
    }
    out.push_back(r);
  }
  return out;
}

}  // namespace girdle::emg
