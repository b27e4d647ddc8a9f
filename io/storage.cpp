#include "io/storage.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <system_error>

#include "io/output_file.hpp"
#include "io/text.hpp"
#include "io/text_file.hpp"

namespace girdle {

namespace {

std::string compose(const std::string& file, int line, int data_row, const std::string& column,
                    const std::string& problem) {
  std::string where = file.empty() ? std::string("table") : file;
  if (line > 0) where += " line " + std::to_string(line);
  if (data_row > 0) where += " (data row " + std::to_string(data_row) + ")";
  if (!column.empty()) where += ", column '" + column + "'";
  return where + ": " + problem;
}

constexpr const char* kWhitespace = " \t\r\n\f\v";

bool endsWithMot(const std::string& path) { return path.size() >= 4 && lower(path.substr(path.size() - 4)) == ".mot"; }

/// Tab-separated fields, each trimmed; trailing empty fields (a line padded with tabs) dropped.
std::vector<std::string> splitTabs(const std::string& s) {
  std::vector<std::string> out = splitFields(s, '\t');
  while (!out.empty() && out.back().empty()) out.pop_back();
  return out;
}

enum class Parsed { kOk, kNotANumber, kNonFinite };

Parsed parseDouble(const std::string& token, double& value) {
  const auto number = parseNumber(token);
  if (!number) return Parsed::kNotANumber;
  value = *number;
  return std::isfinite(value) ? Parsed::kOk : Parsed::kNonFinite;
}

std::optional<int> parseCount(const std::string& text) {
  int n = 0;
  const std::string t = trim(text);
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), n);
  if (ec != std::errc() || ptr != t.data() + t.size() || n < 0) return std::nullopt;
  return n;
}

/// True when a header line reads as `key=value` (a key without whitespace before the '=').
bool readsAsKeyValue(const std::string& line, std::size_t& eq) {
  eq = line.find('=');
  if (eq == std::string::npos) return false;
  const std::string key = trim(line.substr(0, eq));
  return !key.empty() && key.find_first_of(kWhitespace) == std::string::npos;
}

/// The header keys that give the row and column counts, in legacy, short and SIMM spellings.
bool isRowCountKey(const std::string& k) { return k == "nrows" || k == "nr" || k == "datarows"; }
bool isColumnCountKey(const std::string& k) { return k == "ncolumns" || k == "nc" || k == "datacolumns"; }

}  // namespace

StorageError::StorageError(const std::string& file, int line, int data_row, const std::string& column,
                           const std::string& problem)
    : Error(compose(file, line, data_row, column, problem)),
      file_(file),
      line_(line),
      data_row_(data_row),
      column_(column),
      problem_(problem) {}

std::optional<int> Table::findColumn(const std::string& label) const {
  const auto it = std::find(labels.begin(), labels.end(), label);
  if (it == labels.end()) return std::nullopt;
  return static_cast<int>(it - labels.begin());
}

int Table::column(const std::string& label) const {
  const auto c = findColumn(label);
  if (!c) throw StorageError(name, 0, 0, label, "no such column");
  return *c;
}

int Table::nearestRow(double t) const {
  if (data.rows() == 0) throw StorageError(name, 0, 0, "time", "the table has no rows");
  int best = 0;
  for (int r = 1; r < data.rows(); ++r)
    if (std::abs(data(r, 0) - t) < std::abs(data(best, 0) - t)) best = r;
  return best;
}

namespace {

/// What the header says besides the entries it stores in the Table.
struct HeaderCounts {
  std::optional<int> declared_rows, declared_columns;
  std::optional<std::string> in_degrees_text;
};

/// One `key=value` header entry: stored in the table, and the version, counts, degrees flag and
/// data type taken from it.
void readKeyValue(const std::string& line, std::size_t eq, int line_no, const std::string& source, Table& table,
                  HeaderCounts& counts) {
  const std::string key = trim(line.substr(0, eq));
  const std::string value = trim(line.substr(eq + 1));
  table.header[key] = value;
  const std::string k = lower(key);
  if (k == "version") {
    const auto v = parseCount(value);
    if (!v) throw StorageError(source, line_no, 0, "", "version must be a non-negative integer, got '" + value + "'");
    table.version = *v;
  } else if (isRowCountKey(k) || isColumnCountKey(k)) {
    const auto v = parseCount(value);
    if (!v) throw StorageError(source, line_no, 0, "", key + " must be a non-negative integer, got '" + value + "'");
    (isRowCountKey(k) ? counts.declared_rows : counts.declared_columns) = *v;
  } else if (k == "indegrees") {
    counts.in_degrees_text = value;
  } else if (k == "datatype" && lower(value) != "double") {
    throw StorageError(source, line_no, 0, "",
                       "DataType=" + value + " is not supported (only tables of plain numbers)");
  }
}

/// A header line that is not `key=value`: a SIMM key line ("datarows 121") or free description.
void readDescriptionLine(const std::string& line, Table& table, HeaderCounts& counts) {
  const auto words = splitWhitespace(line);
  const std::string k = lower(words.front());
  if (words.size() == 2 && (isRowCountKey(k) || isColumnCountKey(k))) {
    // "nRows=" style entries take precedence over the SIMM block.
    if (const auto v = parseCount(words[1])) {
      auto& slot = isRowCountKey(k) ? counts.declared_rows : counts.declared_columns;
      if (!slot) slot = *v;
    }
  }
  table.description.push_back(line);
}

/// The header up to `endheader` into `table`; returns the index of the line after it.
std::size_t readHeader(const std::vector<std::string>& lines, const std::string& source, Table& table,
                       HeaderCounts& counts) {
  bool first = true;
  int first_data_like_line = 0;
  for (std::size_t li = 0; li < lines.size(); ++li) {
    const std::string line = unquote(lines[li]);
    if (line.empty()) continue;
    if (lower(line) == "endheader") return li + 1;
    std::size_t eq = 0;
    const bool key_value = readsAsKeyValue(line, eq);
    if (first && !key_value) {
      table.name = line;  // the free-text name line
      first = false;
      continue;
    }
    first = false;
    double dummy = 0.0;
    if (first_data_like_line == 0 && parseDouble(splitWhitespace(line).front(), dummy) != Parsed::kNotANumber)
      first_data_like_line = static_cast<int>(li) + 1;
    if (key_value)
      readKeyValue(line, eq, static_cast<int>(li) + 1, source, table, counts);
    else
      readDescriptionLine(line, table, counts);
  }
  std::string problem = "no 'endheader' line";
  if (first_data_like_line > 0)
    problem += " (line " + std::to_string(first_data_like_line) + " looks like data: is the header incomplete?)";
  throw StorageError(source, 0, 0, "", problem);
}

/// The degrees rule of OpenSim 4 (Storage.cpp): inDegrees=yes|y, and a version-0 .mot is always
/// in degrees.
void applyDegreesRule(const HeaderCounts& counts, const std::string& source, Table& table) {
  if (counts.in_degrees_text) {
    const std::string v = lower(*counts.in_degrees_text);
    table.in_degrees = v == "yes" || v == "y";
  }
  if (table.version == 0 && endsWithMot(source)) table.in_degrees = true;
}

struct LabelLine {
  std::vector<std::string> labels;  ///< as in the file, a time-like first label renamed "time"
  int line = 0;                     ///< 1-based
  bool has_time = false;
};

/// The labels line, the first non-blank line from `li` (advanced past it), with its warnings.
LabelLine readLabels(const std::vector<std::string>& lines, std::size_t& li, const std::string& source,
                     const HeaderCounts& counts, Table& table) {
  while (li < lines.size() && trim(lines[li]).empty()) ++li;
  if (li >= lines.size()) throw StorageError(source, 0, 0, "", "no column labels after 'endheader'");
  LabelLine out;
  out.line = static_cast<int>(li) + 1;
  std::vector<std::string>& labels = out.labels;
  labels = table.version >= 2 ? splitTabs(lines[li]) : splitWhitespace(lines[li]);
  ++li;
  for (std::size_t c = 0; c < labels.size(); ++c)
    if (labels[c].empty())
      throw StorageError(source, out.line, 0, "", "column " + std::to_string(c + 1) + " has an empty label");
  if (labels.empty()) throw StorageError(source, out.line, 0, "", "the labels line is empty");
  const std::string first_label = lower(labels.front());
  out.has_time = first_label == "time" || (table.version < 2 && first_label == "range");
  if (!out.has_time && table.version >= 2)
    throw StorageError(source, out.line, 0, labels.front(), "the first column must be 'time'");
  if (out.has_time && labels.front() != "time") {
    table.warnings.push_back("column '" + labels.front() + "' taken as the time column");
    labels.front() = "time";
  }
  for (std::size_t c = 1; c < labels.size(); ++c)
    if (std::find(labels.begin(), labels.begin() + static_cast<long>(c), labels[c]) !=
        labels.begin() + static_cast<long>(c))
      table.warnings.push_back("label '" + labels[c] + "' appears more than once; column() finds the first");
  if (counts.declared_columns && *counts.declared_columns != static_cast<int>(labels.size()))
    table.warnings.push_back("the header says " + std::to_string(*counts.declared_columns) +
                             " columns, the labels line has " + std::to_string(labels.size()));
  return out;
}

struct DataRows {
  std::vector<std::vector<double>> values;
  std::vector<int> lines;  ///< 1-based line of each row
};

/// Every non-blank line from `li` to the end of the file, one value per label.
DataRows readRows(const std::vector<std::string>& lines, std::size_t li, const std::string& source,
                  const std::vector<std::string>& labels) {
  const std::size_t file_columns = labels.size();
  DataRows rows;
  for (; li < lines.size(); ++li) {
    const auto tokens = splitWhitespace(lines[li]);
    if (tokens.empty()) continue;
    const int line_no = static_cast<int>(li) + 1;
    const int data_row = static_cast<int>(rows.values.size()) + 1;
    if (tokens.size() != file_columns)
      throw StorageError(source, line_no, data_row, "",
                         "the row has " + std::to_string(tokens.size()) + " values but there are " +
                             std::to_string(file_columns) + " column labels");
    std::vector<double> row(file_columns);
    for (std::size_t c = 0; c < file_columns; ++c) {
      switch (parseDouble(tokens[c], row[c])) {
        case Parsed::kOk: break;
        case Parsed::kNotANumber:
          throw StorageError(source, line_no, data_row, labels[c],
                             "'" + clipForMessage(tokens[c]) + "' is not a number");
        case Parsed::kNonFinite:
          throw StorageError(
              source, line_no, data_row, labels[c],
              std::string("value is ") + (std::isnan(row[c]) ? "NaN" : "infinite") + " ('" + tokens[c] + "')");
      }
    }
    rows.values.push_back(std::move(row));
    rows.lines.push_back(line_no);
  }
  return rows;
}

/// The table's labels and data, with a time column first (rows numbered 0, 1, 2, ... if the
/// file has none).
void assemble(const LabelLine& labels, const DataRows& rows, Table& table) {
  const int offset = labels.has_time ? 0 : 1;
  const int file_columns = static_cast<int>(labels.labels.size());
  table.labels.clear();
  if (!labels.has_time) {
    table.labels.push_back("time");
    table.warnings.push_back("no time column: rows numbered 0, 1, 2, ... as time");
  }
  table.labels.insert(table.labels.end(), labels.labels.begin(), labels.labels.end());
  table.data.resize(static_cast<Eigen::Index>(rows.values.size()), file_columns + offset);
  for (std::size_t r = 0; r < rows.values.size(); ++r) {
    if (!labels.has_time) table.data(static_cast<Eigen::Index>(r), 0) = static_cast<double>(r);
    for (int c = 0; c < file_columns; ++c) table.data(static_cast<Eigen::Index>(r), c + offset) = rows.values[r][c];
  }
}

/// Time must increase: a StorageError, or a warning if the options allow it.
void checkTimeIncreases(const DataRows& rows, const std::string& source, const StorageReadOptions& options,
                        Table& table) {
  for (std::size_t r = 1; r < rows.values.size(); ++r) {
    const double t0 = table.data(static_cast<Eigen::Index>(r) - 1, 0);
    const double t1 = table.data(static_cast<Eigen::Index>(r), 0);
    if (t1 > t0) continue;
    const std::string problem = "time does not increase: " + formatNumber(t1) + " s after " + formatNumber(t0) +
                                " s (data row " + std::to_string(r) + ", line " + std::to_string(rows.lines[r - 1]) +
                                ")";
    if (!options.allow_non_increasing_time)
      throw StorageError(source, rows.lines[r], static_cast<int>(r) + 1, "time", problem);
    table.warnings.push_back("line " + std::to_string(rows.lines[r]) + ": " + problem);
  }
}

}  // namespace

Table readStorageString(const std::string& text, const std::string& source, const StorageReadOptions& options) {
  const std::vector<std::string> lines = splitLines(text);
  Table table;
  HeaderCounts counts;
  std::size_t li = readHeader(lines, source, table, counts);
  applyDegreesRule(counts, source, table);
  const LabelLine labels = readLabels(lines, li, source, counts, table);
  const DataRows rows = readRows(lines, li, source, labels.labels);
  if (counts.declared_rows && *counts.declared_rows != static_cast<int>(rows.values.size()))
    table.warnings.push_back("the header says " + std::to_string(*counts.declared_rows) + " rows, the file has " +
                             std::to_string(rows.values.size()) + " (all were read)");
  assemble(labels, rows, table);
  checkTimeIncreases(rows, source, options, table);
  return table;
}

Table readStorage(const std::string& path, const StorageReadOptions& options) {
  std::string problem;
  const auto text = readTextFile(path, problem);
  if (!text) throw StorageError(path, 0, 0, "", problem);
  return readStorageString(*text, path, options);
}

std::string formatStorage(const Table& table, const std::string& name) {
  const std::string who = name.empty() ? std::string("table") : "table '" + name + "'";
  const auto fail = [&](const std::string& column, const std::string& problem) {
    return StorageError(who, 0, 0, column, problem);
  };
  if (trim(name).empty() || name.find_first_of("\r\n") != std::string::npos)
    throw fail("", "the name must be one non-empty line");
  std::size_t eq = 0;
  if (readsAsKeyValue(trim(name), eq) || lower(trim(name)) == "endheader")
    throw fail("", "the name '" + name + "' would read back as a header entry");
  if (table.labels.empty() || table.labels.front() != "time") throw fail("", "the first label must be 'time'");
  if (static_cast<Eigen::Index>(table.labels.size()) != table.data.cols())
    throw fail(
        "", std::to_string(table.labels.size()) + " labels for " + std::to_string(table.data.cols()) + " data columns");
  for (const auto& label : table.labels)
    if (label.empty() || label.find_first_of(kWhitespace) != std::string::npos)
      throw fail(label, "labels must be non-empty and contain no whitespace");
  for (Eigen::Index r = 0; r < table.data.rows(); ++r)
    for (Eigen::Index c = 0; c < table.data.cols(); ++c)
      if (!std::isfinite(table.data(r, c)))
        throw StorageError(who, 0, static_cast<int>(r) + 1, table.labels[c], "value is not finite");

  std::string out;
  out += trim(name) + "\n";
  out += "version=1\n";
  out += "nRows=" + std::to_string(table.data.rows()) + "\n";
  out += "nColumns=" + std::to_string(table.data.cols()) + "\n";
  out += std::string("inDegrees=") + (table.in_degrees ? "yes" : "no") + "\n";
  for (const auto& [key, value] : table.header) {
    const std::string k = lower(key);
    if (k == "version" || k == "indegrees" || isRowCountKey(k) || isColumnCountKey(k)) continue;
    if (key.empty() || key.find_first_of(" \t=\r\n") != std::string::npos ||
        value.find_first_of("\r\n") != std::string::npos)
      throw fail("", "header entry '" + key + "' cannot be written as one key=value line");
    out += key + "=" + value + "\n";
  }
  for (const auto& line : table.description) {
    const auto words = splitWhitespace(line);
    if (words.empty()) continue;
    const std::string k = lower(words.front());
    if (words.size() == 2 && (isRowCountKey(k) || isColumnCountKey(k)) && parseCount(words[1]))
      continue;  // a SIMM size entry ("datarows 302"), stale once the table changed
    if (line.find_first_of("\r\n") != std::string::npos || readsAsKeyValue(line, eq) || k == "endheader")
      throw fail("", "description line '" + line + "' cannot be written as a header line");
    out += line + "\n";
  }
  out += "endheader\n";
  for (std::size_t c = 0; c < table.labels.size(); ++c) out += (c ? "\t" : "") + table.labels[c];
  out += "\n";
  for (Eigen::Index r = 0; r < table.data.rows(); ++r) {
    for (Eigen::Index c = 0; c < table.data.cols(); ++c) {
      if (c) out += '\t';
      out += formatNumber(table.data(r, c));
    }
    out += '\n';
  }
  return out;
}

void writeStorage(const std::string& path, const Table& table, const std::string& name) {
  writeFileAtomically(path, formatStorage(table, name));
}

}  // namespace girdle
