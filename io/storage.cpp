#include "io/storage.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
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

bool endsWithMot(const std::string& path) {
  return path.size() >= 4 && lower(path.substr(path.size() - 4)) == ".mot";
}

/// Tab-separated fields, each trimmed; trailing empty fields (a line padded with tabs) dropped.
std::vector<std::string> splitTabs(const std::string& s) {
  std::vector<std::string> out = splitFields(s, '\t');
  while (!out.empty() && out.back().empty()) out.pop_back();
  return out;
}

enum class Parsed { ok, not_a_number, non_finite };

Parsed parseDouble(const std::string& token, double& value) {
  const auto number = parseNumber(token);
  if (!number) return Parsed::not_a_number;
  value = *number;
  return std::isfinite(value) ? Parsed::ok : Parsed::non_finite;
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
    : std::runtime_error(compose(file, line, data_row, column, problem)),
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

Table readStorageString(const std::string& text, const std::string& source, const StorageReadOptions& options) {
  std::vector<std::string> lines;
  {
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) lines.push_back(line);
  }
  const int n_lines = static_cast<int>(lines.size());

  Table table;
  // --- header ---
  int li = 0;
  bool found_end = false;
  bool first = true;
  std::optional<int> declared_rows, declared_columns;
  std::optional<std::string> in_degrees_text;
  int first_data_like_line = 0;
  for (; li < n_lines; ++li) {
    const std::string line = unquote(lines[li]);
    if (line.empty()) continue;
    if (lower(line) == "endheader") {
      found_end = true;
      ++li;
      break;
    }
    std::size_t eq = 0;
    const bool key_value = readsAsKeyValue(line, eq);
    if (first && !key_value) {
      table.name = line;  // the free-text name line
      first = false;
      continue;
    }
    first = false;
    double dummy = 0.0;
    if (first_data_like_line == 0 && parseDouble(splitWhitespace(line).front(), dummy) != Parsed::not_a_number)
      first_data_like_line = li + 1;
    if (key_value) {
      const std::string key = trim(line.substr(0, eq));
      const std::string value = trim(line.substr(eq + 1));
      table.header[key] = value;
      const std::string k = lower(key);
      if (k == "version") {
        const auto v = parseCount(value);
        if (!v) throw StorageError(source, li + 1, 0, "", "version must be a non-negative integer, got '" + value + "'");
        table.version = *v;
      } else if (isRowCountKey(k) || isColumnCountKey(k)) {
        const auto v = parseCount(value);
        if (!v) throw StorageError(source, li + 1, 0, "", key + " must be a non-negative integer, got '" + value + "'");
        (isRowCountKey(k) ? declared_rows : declared_columns) = *v;
      } else if (k == "indegrees") {
        in_degrees_text = value;
      } else if (k == "datatype" && lower(value) != "double") {
        throw StorageError(source, li + 1, 0, "",
                           "DataType=" + value + " is not supported (only tables of plain numbers)");
      }
      continue;
    }
    // A SIMM key line ("datarows 121") or free description.
    const auto words = splitWhitespace(line);
    const std::string k = lower(words.front());
    if (words.size() == 2 && (isRowCountKey(k) || isColumnCountKey(k))) {
      // "nRows=" style entries take precedence over the SIMM block.
      if (const auto v = parseCount(words[1])) {
        auto& slot = isRowCountKey(k) ? declared_rows : declared_columns;
        if (!slot) slot = *v;
      }
    }
    table.description.push_back(line);
  }
  if (!found_end) {
    std::string problem = "no 'endheader' line";
    if (first_data_like_line > 0)
      problem += " (line " + std::to_string(first_data_like_line) + " looks like data: is the header incomplete?)";
    throw StorageError(source, 0, 0, "", problem);
  }

  // The degrees rule of OpenSim 4 (Storage.cpp): inDegrees=yes|y, and a version-0 .mot is
  // always in degrees.
  if (in_degrees_text) {
    const std::string v = lower(*in_degrees_text);
    table.in_degrees = v == "yes" || v == "y";
  }
  if (table.version == 0 && endsWithMot(source)) table.in_degrees = true;

  // --- labels ---
  while (li < n_lines && trim(lines[li]).empty()) ++li;
  if (li >= n_lines) throw StorageError(source, 0, 0, "", "no column labels after 'endheader'");
  const int label_line = li + 1;
  std::vector<std::string> labels = table.version >= 2 ? splitTabs(lines[li]) : splitWhitespace(lines[li]);
  ++li;
  for (std::size_t c = 0; c < labels.size(); ++c)
    if (labels[c].empty())
      throw StorageError(source, label_line, 0, "", "column " + std::to_string(c + 1) + " has an empty label");
  if (labels.empty()) throw StorageError(source, label_line, 0, "", "the labels line is empty");
  const int file_columns = static_cast<int>(labels.size());
  const std::string first_label = lower(labels.front());
  bool has_time = first_label == "time" || (table.version < 2 && first_label == "range");
  if (!has_time && table.version >= 2)
    throw StorageError(source, label_line, 0, labels.front(), "the first column must be 'time'");
  if (has_time && labels.front() != "time") {
    table.warnings.push_back("column '" + labels.front() + "' taken as the time column");
    labels.front() = "time";
  }
  for (std::size_t c = 1; c < labels.size(); ++c)
    if (std::find(labels.begin(), labels.begin() + static_cast<long>(c), labels[c]) != labels.begin() + static_cast<long>(c))
      table.warnings.push_back("label '" + labels[c] + "' appears more than once; column() finds the first");
  if (declared_columns && *declared_columns != file_columns)
    table.warnings.push_back("the header says " + std::to_string(*declared_columns) + " columns, the labels line has " +
                             std::to_string(file_columns));

  // --- rows, to the end of the file ---
  std::vector<std::vector<double>> rows;
  std::vector<int> row_lines;
  for (; li < n_lines; ++li) {
    const auto tokens = splitWhitespace(lines[li]);
    if (tokens.empty()) continue;
    const int line_no = li + 1;
    const int data_row = static_cast<int>(rows.size()) + 1;
    if (static_cast<int>(tokens.size()) != file_columns)
      throw StorageError(source, line_no, data_row, "",
                         "the row has " + std::to_string(tokens.size()) + " values but there are " +
                             std::to_string(file_columns) + " column labels");
    std::vector<double> row(file_columns);
    for (int c = 0; c < file_columns; ++c) {
      switch (parseDouble(tokens[c], row[c])) {
        case Parsed::ok:
          break;
        case Parsed::not_a_number:
          throw StorageError(source, line_no, data_row, labels[c], "'" + clipForMessage(tokens[c]) + "' is not a number");
        case Parsed::non_finite:
          throw StorageError(source, line_no, data_row, labels[c],
                             std::string("value is ") + (std::isnan(row[c]) ? "NaN" : "infinite") + " ('" + tokens[c] +
                                 "')");
      }
    }
    rows.push_back(std::move(row));
    row_lines.push_back(line_no);
  }
  if (declared_rows && *declared_rows != static_cast<int>(rows.size()))
    table.warnings.push_back("the header says " + std::to_string(*declared_rows) + " rows, the file has " +
                             std::to_string(rows.size()) + " (all were read)");

  // --- assemble, with a time column first ---
  const int offset = has_time ? 0 : 1;
  table.labels.clear();
  if (!has_time) {
    table.labels.push_back("time");
    table.warnings.push_back("no time column: rows numbered 0, 1, 2, ... as time");
  }
  table.labels.insert(table.labels.end(), labels.begin(), labels.end());
  table.data.resize(static_cast<Eigen::Index>(rows.size()), file_columns + offset);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (!has_time) table.data(static_cast<Eigen::Index>(r), 0) = static_cast<double>(r);
    for (int c = 0; c < file_columns; ++c) table.data(static_cast<Eigen::Index>(r), c + offset) = rows[r][c];
  }

  // --- time must increase ---
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const double t0 = table.data(static_cast<Eigen::Index>(r) - 1, 0);
    const double t1 = table.data(static_cast<Eigen::Index>(r), 0);
    if (t1 > t0) continue;
    const std::string problem = "time does not increase: " + formatNumber(t1) + " s after " + formatNumber(t0) +
                                " s (data row " + std::to_string(r) + ", line " + std::to_string(row_lines[r - 1]) + ")";
    if (!options.allow_non_increasing_time)
      throw StorageError(source, row_lines[r], static_cast<int>(r) + 1, "time", problem);
    table.warnings.push_back("line " + std::to_string(row_lines[r]) + ": " + problem);
  }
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
    throw fail("", std::to_string(table.labels.size()) + " labels for " + std::to_string(table.data.cols()) +
                       " data columns");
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
    if (key.empty() || key.find_first_of(" \t=\r\n") != std::string::npos || value.find_first_of("\r\n") != std::string::npos)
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
