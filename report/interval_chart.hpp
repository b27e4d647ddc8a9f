// On/off bars against time: per EMG channel one bar row for the EMG's on intervals and one
// for the model's, so onset and offset differences read directly off the page.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace girdle::report {

struct IntervalRow {
  std::string channel;
  std::vector<std::pair<double, double>> emg_on;    ///< [on_s, off_s]
  std::vector<std::pair<double, double>> model_on;  ///< [on_s, off_s]
  std::string note;                                 ///< shown after the name (e.g. agreement)
};

/// One <svg> for all channels over [t0, t1] s.
std::string intervalChart(const std::vector<IntervalRow>& rows, double t0, double t1, int width = 900);

}  // namespace girdle::report
