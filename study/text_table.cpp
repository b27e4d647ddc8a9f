#include "study/text_table.hpp"

#include <cmath>

#include "io/csv.hpp"
#include "io/text_file.hpp"
#include "study/study_file.hpp"

namespace girdle::study {

int TextTable::column(const std::string& name) const {
  for (std::size_t c = 0; c < header.size(); ++c)
    if (header[c] == name) return static_cast<int>(c);
  return -1;
}

std::string formatValue(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  return formatNumber(value == 0.0 ? 0.0 : value, significantDigits(10));  // no "-0"
}

std::string toCsv(const TextTable& t) {
  CsvWriter csv;
  csv.record(t.header);
  for (const auto& r : t.rows) csv.record(r);
  return csv.text();
}

TextTable parseCsv(const std::string& text, const std::string& source) {
  std::vector<CsvRecord> records;
  try {
    records = readCsvRecords(text, source);
  } catch (const CsvError& e) {
    throw StudyError(e.what());
  }
  TextTable t;
  for (CsvRecord& r : records) {
    if (t.header.empty()) {
      t.header = std::move(r.fields);
    } else if (r.fields.size() != t.header.size()) {
      throw StudyError(source + " line " + std::to_string(r.line) + ": " + std::to_string(r.fields.size()) +
                       " fields, the header has " + std::to_string(t.header.size()));
    } else {
      t.rows.push_back(std::move(r.fields));
    }
  }
  return t;
}

TextTable readCsv(const std::string& path) {
  std::string problem;
  const auto text = readTextFile(path, problem);
  if (!text) throw StudyError("cannot read " + path);
  return parseCsv(*text, path);
}

}  // namespace girdle::study
