#include "report/result_tables.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace girdle::report {

std::optional<std::size_t> ResultTable::find(const std::string& label) const {
  for (std::size_t c = 0; c < labels.size(); ++c)
    if (labels[c] == label) return c;
  return std::nullopt;
}

namespace {

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream s(line);
  while (std::getline(s, field, ',')) out.push_back(field);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

}  // namespace

ResultTable readResultTable(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw ReportError("cannot read " + path);
  ResultTable t;
  t.path = path;
  std::string line;
  if (!std::getline(f, line)) throw ReportError(path + " is empty");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  std::vector<std::string> header = splitCsv(line);
  if (header.empty() || header[0] != "time") throw ReportError(path + " line 1: the first column must be 'time'");
  t.labels.assign(header.begin() + 1, header.end());
  t.columns.resize(t.labels.size());
  int line_no = 1;
  while (std::getline(f, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> fields = splitCsv(line);
    if (fields.size() != header.size())
      throw ReportError(path + " line " + std::to_string(line_no) + ": " + std::to_string(fields.size()) +
                        " fields, the header has " + std::to_string(header.size()));
    for (std::size_t c = 0; c < fields.size(); ++c) {
      char* end = nullptr;
      // strtod reads "nan", "inf" and "-inf", which the solve writes for undefined values.
      const double v = std::strtod(fields[c].c_str(), &end);
      if (fields[c].empty() || *end != '\0')
        throw ReportError(path + " line " + std::to_string(line_no) + ", column '" + header[c] + "': '" + fields[c] +
                          "' is not a number");
      if (c == 0) t.time.push_back(v);
      else t.columns[c - 1].push_back(v);
    }
  }
  return t;
}

}  // namespace girdle::report
