#include "io/csv.hpp"

namespace girdle {

std::vector<CsvRecord> readCsvRecords(const std::string& text, const std::string& source, char separator) {
  std::vector<CsvRecord> records;
  CsvRecord record{1, {}};
  std::string field;
  bool in_quotes = false;
  bool any = false;  // the current record has a character, quote or separator
  int line = 1;
  const auto endRecord = [&] {
    record.fields.push_back(field);
    field.clear();
    records.push_back(std::move(record));
    record = CsvRecord{line, {}};
    any = false;
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_quotes) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"')
        field += '"', ++i;
      else if (c == '"')
        in_quotes = false;
      else
        field += c, line += c == '\n';
      continue;
    }
    if (c == '"')
      in_quotes = true, any = true;
    else if (c == separator)
      record.fields.push_back(field), field.clear(), any = true;
    else if (c == '\n')
      ++line, endRecord();
    else if (c != '\r')
      field += c, any = true;
  }
  if (in_quotes) throw CsvError(source + " line " + std::to_string(record.line) + ": unterminated quoted field");
  if (any) endRecord();
  return records;
}

CsvWriter& CsvWriter::field(const std::string& text) {
  if (!first_field_) text_ += ',';
  first_field_ = false;
  if (text.find_first_of(",\"\n\r") == std::string::npos) {
    text_ += text;
    return *this;
  }
  text_ += '"';
  for (char c : text) text_ += c == '"' ? std::string("\"\"") : std::string(1, c);
  text_ += '"';
  return *this;
}

CsvWriter& CsvWriter::field(double value) { return field(formatNumber(value, numbers_)); }

CsvWriter& CsvWriter::endRecord() {
  text_ += '\n';
  first_field_ = true;
  return *this;
}

CsvWriter& CsvWriter::record(const std::vector<std::string>& fields) {
  for (const std::string& f : fields) field(f);
  return endRecord();
}

}  // namespace girdle
