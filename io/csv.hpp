// CSV as every girdle file reads and writes it (result tables, study tables, lab CSV of angles,
// markers, EMG and joint loads): records of fields separated by a comma (or the separator a
// lab file uses), a field quoted when it holds the separator, a quote or a line end, a quote in
// a quoted field doubled (RFC 4180); LF or CRLF line ends. The reader knows the line each record
// starts on, so that every caller's message names the file and line; what a record must hold
// (a header, a field count, numbers) is the caller's.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "io/text.hpp"
#include "multibody/error.hpp"

namespace girdle {

/// Malformed CSV (an unterminated quoted field); the message names the source and line.
struct CsvError : Error {
  explicit CsvError(const std::string& message) : Error(message) {}
};

/// One record: its fields (quotes removed, nothing trimmed) and the 1-based line it starts on.
struct CsvRecord {
  int line = 0;
  std::vector<std::string> fields;
  /// True for a line of nothing but whitespace.
  bool blank() const { return fields.size() == 1 && trim(fields[0]).empty(); }
};

/// The records of `text`, blank lines included (a final line end ends the last record, it
/// starts none). Throws CsvError ("SOURCE line N: unterminated quoted field").
std::vector<CsvRecord> readCsvRecords(const std::string& text, const std::string& source, char separator = ',');

/// CSV text written a record at a time; fields are quoted only where they must be, so that a
/// table of plain labels and numbers is written as it reads.
class CsvWriter {
 public:
  /// `numbers`: how number fields are written (io/text.hpp).
  explicit CsvWriter(NumberFormat numbers = kShortestNumber) : numbers_(numbers) {}

  CsvWriter& field(const std::string& text);
  CsvWriter& field(double value);
  /// Ends the current record (a line end).
  CsvWriter& endRecord();
  /// A whole record of text fields.
  CsvWriter& record(const std::vector<std::string>& fields);

  const std::string& text() const { return text_; }

 private:
  NumberFormat numbers_;
  std::string text_;
  bool first_field_ = true;
};

}  // namespace girdle
