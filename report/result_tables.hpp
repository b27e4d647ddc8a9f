// The files `girdle solve` writes, read back for the report: CSV tables (a `time` column and
// one column per quantity) and summary.json. A table may hold nan/inf (e.g. the GH margin
// when there is no compression); the plots break their lines there.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>
#include "multibody/error.hpp"

namespace girdle::report {

/// Bad or missing report input; the message names the file (and line).
struct ReportError : Error {
  explicit ReportError(const std::string& message) : Error(message) {}
};

struct ResultTable {
  std::string path;
  std::vector<std::string> labels;           ///< column labels without "time"
  std::vector<double> time;                  ///< s
  std::vector<std::vector<double>> columns;  ///< columns[c][row]

  /// Index of a column by label, or nullopt.
  std::optional<std::size_t> find(const std::string& label) const;
};

/// Reads a CSV written by `girdle solve`. Throws ReportError if it cannot be opened, has no
/// `time` column first, or a row has the wrong number of fields or a non-number.
ResultTable readResultTable(const std::string& path);

}  // namespace girdle::report
