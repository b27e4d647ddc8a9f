// A table of EMG channels (or of any time series, e.g. a solve's activations.csv): time and
// one column per channel, from CSV or .sto/.mot (motion/measured_input.hpp's readers).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace girdle::emg {

struct EmgTable {
  std::string source;
  Eigen::VectorXd time;
  std::vector<std::string> channels;
  Eigen::MatrixXd data;  ///< samples × channels
};

/// Throws EmgError for an unreadable file, a missing or non-finite value (naming the line and
/// column), a time that does not increase, no channel, or two channels of one name.
EmgTable readEmgTable(const std::string& path);

}  // namespace girdle::emg
