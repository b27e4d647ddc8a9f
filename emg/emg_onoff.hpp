// EMG on/off detection, the method of Quental et al. (2012) §3.3 and of Seth et al. (2019):
// a muscle is "on" where its EMG envelope rises above the resting baseline by k standard
// deviations.
//
// Processing of one channel x(t) sampled at a constant rate (raw input):
//   1. remove the mean of the resting interval (electrode offset);
//   2. rectify: |x|;
//   3. envelope: centred moving RMS over `rms_window_s` (the window shrinks at the ends);
//   4. baseline: mean μ and standard deviation σ of the envelope over the resting interval;
//   5. threshold θ = μ + k σ; on where envelope > θ;
//   6. on-intervals shorter than `min_on_s` are dropped (a spike is not an activation), then
//      off-gaps shorter than `min_off_s` are closed (a dip inside a burst is not a switch-off).
// With `envelope_input` the signal is taken as an envelope already (steps 1–3 skipped).
// Interval ends are sample times: the first sample on and the last sample on. A detected
// edge is within about half an RMS window of the true one for a clean step in amplitude.
#pragma once

#include <Eigen/Core>
#include <stdexcept>
#include <string>
#include <vector>
#include "multibody/error.hpp"

namespace girdle::emg {

class EmgError : public Error {
 public:
  explicit EmgError(const std::string& message) : Error(message) {}
};

struct OnOffOptions {
  double rms_window_s = 0.1;
  double rest_start_s = 0.0;  ///< resting interval for the baseline
  double rest_end_s = 0.5;
  double k_sd = 3.0;  ///< threshold in baseline standard deviations
  double min_on_s = 0.05;
  double min_off_s = 0.05;
  bool envelope_input = false;
};

struct Interval {
  double on_s = 0.0;
  double off_s = 0.0;
};

struct ChannelOnOff {
  std::string channel;
  Eigen::VectorXd envelope;  ///< per sample (same units as the input)
  double baseline_mean = 0.0;
  double baseline_sd = 0.0;
  double threshold = 0.0;
  std::vector<Interval> intervals;
};

/// On/off of one channel. Throws EmgError if the time is not strictly increasing, a value
/// is not finite (naming the sample), the resting interval holds fewer than 3 samples, or
/// an option is out of range.
ChannelOnOff detectOnOff(const Eigen::VectorXd& time, const Eigen::VectorXd& signal, const OnOffOptions& options,
                         const std::string& channel = "");

/// Whether t lies in one of the intervals (ends included).
bool isOn(const std::vector<Interval>& intervals, double t);

}  // namespace girdle::emg
