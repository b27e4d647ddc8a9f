// Model activity against EMG on/off: which model segments a channel stands for (a map file),
// and per channel how often the model's on/off agrees with the EMG's.
//
// Map file: one line per channel, `channel name: SEG1, SEG2, ...` (the channel name as in the
// EMG file's column label, the segment names as in the model); blank lines and lines
// starting with '#' are ignored. Errors name the file and line.
//
// Model on/off at frame t: on when the largest activation of the channel's segments exceeds
// `activation_threshold`. EMG on/off at the model's frame times from the detected intervals.
// Per channel:
//   agreement        fraction of model frames where both say the same;
//   onset_diff_s     first model onset − first EMG onset (NaN if either is never on);
//   offset_diff_s    last model offset − last EMG offset (NaN if either is never on);
//   mae              mean |envelope/max(envelope) − a/max(a)| over the model frames (seed 001's
//                    measure, meant for envelope input; NaN if either is zero throughout).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "emg/emg_onoff.hpp"

namespace girdle::emg {

struct ChannelMap {
  std::string channel;
  std::vector<std::string> segments;
  int line = 0;  ///< in the map file
};

std::vector<ChannelMap> readChannelMap(const std::string& path);
std::vector<ChannelMap> parseChannelMap(const std::string& text, const std::string& source);

struct ChannelAgreement {
  std::string channel;
  std::vector<std::string> segments;
  double agreement = 0.0;
  double onset_diff_s = 0.0;
  double offset_diff_s = 0.0;
  double mae = 0.0;
  std::vector<Interval> model_intervals;  ///< model on at frame times
};

struct CompareOptions {
  double activation_threshold = 0.01;
};

/// `time` and `activations` (frames × segments, columns named by `segments`) of a solve;
/// `emg` the detected channels (with their envelopes at `emg_time`). Throws EmgError when a
/// mapped channel or segment does not exist, naming it and the map line.
std::vector<ChannelAgreement> compareWithEmg(const Eigen::VectorXd& time, const Eigen::MatrixXd& activations,
                                             const std::vector<std::string>& segments,
                                             const std::vector<ChannelMap>& map, const Eigen::VectorXd& emg_time,
                                             const std::vector<ChannelOnOff>& emg, const CompareOptions& options = {});

}  // namespace girdle::emg
