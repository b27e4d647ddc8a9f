// Reading and writing OpenSim tables (.sto, .mot): motions, states and analysis results.
//
// Format. A table file is a header, the line `endheader`, a line of column labels and rows
// of numbers. Two header styles are read (shared/reference/opensim-formats.md §8):
//   * legacy "Storage" (OpenSim 1.x-3.x, SIMM): a free-text name line, then `nRows=`,
//     `nColumns=` (which counts the time column), optionally `version=1`, `inDegrees=`,
//     description lines and SIMM keys (`datacolumns 12`, `range 0 1`). Labels are split on
//     tabs and spaces.
//   * OpenSim 4 (`version=` >= 2, the TimeSeriesTable writer): `key=value` metadata lines.
//     Labels are split on tabs only, so a label may contain spaces. Only DataType=double is
//     accepted.
// Both: lines are trimmed (spreadsheets pad header lines with tabs and quote them), CRLF is
// accepted, blank lines after `endheader` are skipped, numbers in a row are separated by any
// whitespace, and rows are read to the end of the file whatever `nRows` says (OpenSim's own
// legacy reader ends up doing the same when a file is short; a mismatch is kept as a
// warning).
//
// Time. Column 0 is always time, labelled "time". A file whose first label is "time" (any
// case) or "range" (SIMM) has one; a file with neither gets row numbers 0, 1, 2, ... as time
// (as OpenSim does) and a warning. Time must be strictly increasing: a row whose time is
// not larger than the previous one is an error naming both rows, unless
// StorageReadOptions::allow_non_increasing_time, in which case it is a warning.
//
// Values. Every value must be a finite number; a NaN, an infinity or a token that is not a
// number is a StorageError naming the file, line, data row and column label.
//
// Degrees (`in_degrees`). It says whether the file's *rotational coordinate* columns are in
// degrees; the reader converts nothing, because it does not know which columns those are.
// The rule is OpenSim 4's: `inDegrees=yes` (or `y`, any case) means degrees, anything else
// or nothing means radians, except that a legacy file with no `version` line and the
// extension `.mot` is always in degrees (OpenSim applies this after the header, so it
// overrides `inDegrees=no`). So a legacy .mot without `inDegrees` is degrees and a legacy
// .sto without it is radians.
//
// Writing. writeStorage writes what OpenSim's Storage::print writes and both OpenSim 4
// readers accept: the name, `version=1`, `nRows=`, `nColumns=`, `inDegrees=`, the other
// header entries as `key=value`, `endheader`, tab-separated labels and tab-separated rows.
// Numbers are written in the shortest form that reads back to the same double, so a round
// trip is exact. Labels must be non-empty and contain no whitespace (the legacy reader
// splits labels on spaces).
#pragma once

#include <Eigen/Core>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>
#include "multibody/error.hpp"

namespace girdle {

/// A table read from or written to a .sto/.mot file. Column 0 is time (labelled "time").
struct Table {
  std::string name;                           // the free-text name line ("" if none)
  std::vector<std::string> labels;            // one per column of data, labels[0] == "time"
  Eigen::MatrixXd data;                       // rows × labels.size()
  bool in_degrees = false;                    // rotational coordinate columns in degrees
  int version = 0;                            // the `version=` line (0 when absent)
  std::map<std::string, std::string> header;  // every `key=value` header line, as written
  std::vector<std::string> description;       // other non-empty header lines, trimmed
  std::vector<std::string> warnings;          // things a user should know (nRows mismatch, ...)

  int rows() const { return static_cast<int>(data.rows()); }
  int columns() const { return static_cast<int>(labels.size()); }
  /// Index of the column labelled `label`, if any (the first one if labels repeat).
  std::optional<int> findColumn(const std::string& label) const;
  /// Index of the column labelled `label`; throws StorageError naming it if absent.
  int column(const std::string& label) const;
  /// The time column.
  Eigen::VectorXd time() const { return data.col(0); }
  /// Index of the row whose time is nearest to t (ties: the earlier row).
  int nearestRow(double t) const;
};

/// A problem in a table file: names the file and, when it applies, the line (1-based), the
/// data row (1-based, counting data rows only) and the column label.
class StorageError : public Error {
 public:
  StorageError(const std::string& file, int line, int data_row, const std::string& column, const std::string& problem);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int dataRow() const { return data_row_; }
  const std::string& column() const { return column_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string file_;
  int line_;
  int data_row_;
  std::string column_;
  std::string problem_;
};

struct StorageReadOptions {
  /// Accept rows whose time does not increase (recorded in Table::warnings) instead of
  /// throwing.
  bool allow_non_increasing_time = false;
};

/// Reads the table at `path`; the extension (.mot or not) matters for the degrees rule.
/// Throws StorageError on any problem, including a file that cannot be opened.
Table readStorage(const std::string& path, const StorageReadOptions& options = {});
/// Reads a table from text; `source_name` plays the role of the path (in messages and for
/// the .mot rule).
Table readStorageString(const std::string& text, const std::string& source_name,
                        const StorageReadOptions& options = {});

/// The text writeStorage writes. `name` is the first header line (non-empty, one line).
/// Throws StorageError if the table is malformed (label count, labels, non-finite values).
std::string formatStorage(const Table& table, const std::string& name);
/// Writes `table` to `path` in the 4.x Storage style described above, via `path`.partial
/// renamed when complete (io/output_file.hpp); OutputError if it cannot.
void writeStorage(const std::string& path, const Table& table, const std::string& name);

}  // namespace girdle
