// The rows of a measured table (joint angles, landmarks) collected by the keep-going rules of
// motion/measured_input.hpp, for every reader of measured kinematics (.mot/.sto angle tables,
// .trc, CSV, OpenSim marker-locations .sto): a value that is NaN, infinite, empty, not a number
// or beyond a plausibility limit is missing (NaN) with one FrameIssue naming the file, line, data
// row, frame and column; a row with a wrong value count has all its values missing; a row whose
// time is not a number or not after the last kept row's is not kept as a frame (frame = −1).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "io/storage.hpp"
#include "motion/measured_input.hpp"
#include "motion/motion.hpp"

namespace girdle::motion {

/// Collects the data rows of one table.
class MeasuredRows {
 public:
  /// `limit`: a value of larger magnitude (in the file's units) is not plausible and is
  /// treated as missing, so that one absurd sample cannot pass the filter into every frame;
  /// `unit` names those units in the message.
  MeasuredRows(std::string source, std::vector<std::string> columns, double limit, std::string unit);

  /// One data row (1-based `line` of the file): its time token and its value tokens (one per
  /// column); a non-empty `count_problem` says the row's value count is wrong.
  void row(int line, const std::string& time_token, const std::vector<std::string>& values,
           const std::string& count_problem = {});

  /// The rows of an OpenSim table: every non-blank line from `first_line` (0-based) on, values
  /// separated by any whitespace, time first; a row of other than `fields` values (time
  /// included) has them all missing.
  void storageRows(const std::vector<std::string>& lines, int first_line, std::size_t fields);

  void finish(Eigen::VectorXd& time, Eigen::MatrixXd& values, std::vector<int>& data_rows, std::vector<int>& lines,
              std::vector<FrameIssue>& issues);
  const std::vector<std::string>& columns() const { return columns_; }

 private:
  std::string source_;
  std::vector<std::string> columns_;
  double limit_;
  std::string unit_;
  int rows_seen_ = 0;
  std::vector<double> time_;
  std::vector<std::vector<double>> rows_;
  std::vector<int> data_rows_, lines_;
  std::vector<FrameIssue> issues_;
};

/// Beyond this a marker coordinate is not a measurement (no laboratory is a kilometre wide).
constexpr double kMaxMarkerCoordinate_m = 1e3;

/// Finishes a marker table from its rows (`scale` m per file unit): positions in metres, and a
/// marker without a value in any frame gets one issue ("declared but has no value in any frame,
/// ignored") in place of one per value.
void finishMarkerTable(MarkerTable& table, MeasuredRows& rows, double scale);

/// Metres per unit of a marker file's `units` (mm, cm, m; MotionError naming `where` otherwise).
double markerUnitScale(const std::string& units, const std::string& where);

/// The header and labels of an OpenSim table (.mot/.sto) among `lines`: parsed by io/storage
/// (StorageError if malformed), `label_line` the 0-based line of the labels; the rows are left to
/// the caller. MotionError naming `source` if there is no `endheader` (`kind` names what the file
/// should be), no label line, or no `time` column first; io/storage's warning that `nRows`
/// disagrees with the rows is dropped (the rows are not read here).
struct StorageHeader {
  Table table;
  int label_line = 0;
};
StorageHeader readStorageHeader(const std::vector<std::string>& lines, const std::string& source,
                                const std::string& kind);

}  // namespace girdle::motion
