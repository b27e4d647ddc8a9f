// The CSV files of a study (subject table, merged outputs, status): a header row and rows of
// text fields, read and written by io/csv.hpp (a setting such as `--disable: SUPR,INFR` is
// quoted). Numbers are written with formatValue so that the same double always gives the same
// text — the merged result of a resumed run is compared byte for byte.
#pragma once

#include "io/output_file.hpp"

#include <string>
#include <vector>

namespace girdle::study {

struct TextTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  /// Index of a header column, or -1.
  int column(const std::string& name) const;
};

/// %.10g; "nan" for NaN, "inf"/"-inf"; "" never.
std::string formatValue(double value);

std::string toCsv(const TextTable& table);
/// Throws StudyError naming the file and line for a row with the wrong field count.
TextTable readCsv(const std::string& path);
TextTable parseCsv(const std::string& text, const std::string& source);

// Files are written with girdle::writeFileAtomically (NAME.partial, renamed when complete).
using girdle::writeFileAtomically;

}  // namespace girdle::study
