// A measured joint load over time, as instrumented implants record it: time (s), the force
// components (N) in the implant's frame and their resultant. Two formats, told apart by
// their content, not their name:
//
//   OrthoLoad text   free-text header lines, then a label line whose first tab-separated
//                    field is `Time` (e.g. `Time Fgx Fgy Fgz Fg Mgx ... Marker`), an optional
//                    units line (`[s] [N] ...`; force columns must be in [N]), then numeric
//                    rows separated by tabs or spaces. Force columns by name: Fgx|Fx, Fgy|Fy,
//                    Fgz|Fz, Fg|F; other columns (moments, marker status) are ignored.
//   CSV              first line a header with `time` and Fx, Fy, Fz (and optionally F),
//                    case-insensitive; other columns are ignored.
//
// Either all three components or the resultant must be there; without a resultant column it
// is |F| of the components. Rows: a field that is not a number, or a row with the wrong number
// of fields, is an error naming the file, line and column (a broken file is not data). A row
// with an empty or `nan` value in a used column is a gap in the recording: it is skipped and
// its line number recorded (`skipped_lines`), never dropped silently. Time must increase.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace girdle {

struct MeasuredLoadError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct MeasuredLoad {
  std::string source;  ///< file path (or the name given to parseMeasuredLoad)
  std::string format;  ///< "orthoload" or "csv"
  std::vector<double> time_s;
  std::vector<double> Fx_N, Fy_N, Fz_N;  ///< empty when the file has the resultant only
  std::vector<double> F_N;               ///< resultant
  bool resultant_computed = false;       ///< no resultant column: |F| of the components
  std::vector<int> skipped_lines;        ///< 1-based lines of rows skipped as gaps

  bool hasComponents() const { return !Fx_N.empty(); }
};

/// Throws MeasuredLoadError naming `path` (and line, column) when the file cannot be read, is
/// in neither format, lacks a needed column, has a malformed row, fewer than 2 samples, or a
/// time that does not increase.
MeasuredLoad readMeasuredLoad(const std::string& path);
/// The same on text already in memory; `source` names it in messages.
MeasuredLoad parseMeasuredLoad(const std::string& text, const std::string& source);

}  // namespace girdle
