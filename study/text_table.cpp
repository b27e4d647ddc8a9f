#include "study/text_table.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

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
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", value == 0.0 ? 0.0 : value);  // no "-0"
  return buf;
}

namespace {
std::string quoted(const std::string& field) {
  if (field.find_first_of(",\"\n\r") == std::string::npos) return field;
  std::string out = "\"";
  for (char c : field) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}
void appendRow(std::string& out, const std::vector<std::string>& row) {
  for (std::size_t c = 0; c < row.size(); ++c) out += (c ? "," : "") + quoted(row[c]);
  out += "\n";
}
}  // namespace

std::string toCsv(const TextTable& t) {
  std::string out;
  appendRow(out, t.header);
  for (const auto& r : t.rows) appendRow(out, r);
  return out;
}

TextTable parseCsv(const std::string& text, const std::string& source) {
  TextTable t;
  std::vector<std::string> row;
  std::string field;
  bool in_quotes = false, any = false;
  int line = 1, row_line = 1;
  const auto endRow = [&] {
    row.push_back(field);
    field.clear();
    if (t.header.empty()) {
      t.header = row;
    } else if (row.size() != t.header.size()) {
      throw StudyError(source + " line " + std::to_string(row_line) + ": " + std::to_string(row.size()) +
                       " fields, the header has " + std::to_string(t.header.size()));
    } else {
      t.rows.push_back(row);
    }
    row.clear();
    any = false;
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_quotes) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') field += '"', ++i;
      else if (c == '"') in_quotes = false;
      else field += c, line += c == '\n';
      continue;
    }
    if (c == '"') in_quotes = true, any = true;
    else if (c == ',') row.push_back(field), field.clear(), any = true;
    else if (c == '\n') endRow(), row_line = ++line;
    else if (c != '\r') field += c, any = true;
  }
  if (in_quotes) throw StudyError(source + " line " + std::to_string(row_line) + ": unterminated quoted field");
  if (any || !field.empty()) endRow();
  return t;
}

TextTable readCsv(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw StudyError("cannot read " + path);
  std::ostringstream s;
  s << f.rdbuf();
  return parseCsv(s.str(), path);
}

}  // namespace girdle::study
