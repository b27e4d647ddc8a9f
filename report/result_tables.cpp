#include "report/result_tables.hpp"

#include "io/csv.hpp"
#include "io/text_file.hpp"

namespace girdle::report {

std::optional<std::size_t> ResultTable::find(const std::string& label) const {
  for (std::size_t c = 0; c < labels.size(); ++c)
    if (labels[c] == label) return c;
  return std::nullopt;
}

ResultTable readResultTable(const std::string& path) {
  std::string problem;
  const auto text = readTextFile(path, problem);
  if (!text) throw ReportError("cannot read " + path);
  std::vector<CsvRecord> records;
  try {
    records = readCsvRecords(*text, path);
  } catch (const CsvError& e) {
    throw ReportError(e.what());
  }
  if (records.empty()) throw ReportError(path + " is empty");
  const std::vector<std::string>& header = records.front().fields;
  if (header[0] != "time") throw ReportError(path + " line 1: the first column must be 'time'");
  ResultTable t;
  t.path = path;
  t.labels.assign(header.begin() + 1, header.end());
  t.columns.resize(t.labels.size());
  for (std::size_t r = 1; r < records.size(); ++r) {
    const CsvRecord& record = records[r];
    if (record.fields.size() == 1 && record.fields[0].empty()) continue;  // an empty line
    const std::string at = path + " line " + std::to_string(record.line);
    if (record.fields.size() != header.size())
      throw ReportError(at + ": " + std::to_string(record.fields.size()) + " fields, the header has " +
                        std::to_string(header.size()));
    for (std::size_t c = 0; c < header.size(); ++c) {
      // parseNumber reads "nan", "inf" and "-inf", which the solve writes for undefined values.
      const auto v = parseNumber(record.fields[c]);
      if (!v) throw ReportError(at + ", column '" + header[c] + "': '" + record.fields[c] + "' is not a number");
      if (c == 0)
        t.time.push_back(*v);
      else
        t.columns[c - 1].push_back(*v);
    }
  }
  return t;
}

}  // namespace girdle::report
