#include "io/measured_load_reader.hpp"

#include <cmath>
#include <optional>

#include "io/csv.hpp"
#include "io/text.hpp"
#include "io/text_file.hpp"

namespace girdle {

namespace {

std::optional<std::size_t> findColumn(const std::vector<std::string>& labels,
                                      std::initializer_list<const char*> names) {
  for (const char* name : names)
    for (std::size_t c = 0; c < labels.size(); ++c)
      if (lower(labels[c]) == name) return c;
  return std::nullopt;
}

// The columns a file uses: time, and all three components or the resultant (or both).
struct Columns {
  std::size_t time = 0;
  std::optional<std::size_t> fx, fy, fz, f;
};

Columns findForceColumns(const std::vector<std::string>& labels, const std::string& where, bool orthoload) {
  Columns c;
  c.time = *findColumn(labels, {"time"});
  c.fx = orthoload ? findColumn(labels, {"fgx", "fx"}) : findColumn(labels, {"fx"});
  c.fy = orthoload ? findColumn(labels, {"fgy", "fy"}) : findColumn(labels, {"fy"});
  c.fz = orthoload ? findColumn(labels, {"fgz", "fz"}) : findColumn(labels, {"fz"});
  c.f = orthoload ? findColumn(labels, {"fg", "f"}) : findColumn(labels, {"f"});
  const int components = int(c.fx.has_value()) + int(c.fy.has_value()) + int(c.fz.has_value());
  const std::string names = orthoload ? "Fgx, Fgy, Fgz" : "Fx, Fy, Fz";
  if (components == 0 && !c.f)
    throw MeasuredLoadError(where + ": no force columns: need " + names + " and/or " + (orthoload ? "Fg" : "F"));
  if (components != 0 && components != 3) {
    std::string missing;
    const char* n[3] = {orthoload ? "Fgx" : "Fx", orthoload ? "Fgy" : "Fy", orthoload ? "Fgz" : "Fz"};
    const bool have[3] = {c.fx.has_value(), c.fy.has_value(), c.fz.has_value()};
    for (int k = 0; k < 3; ++k)
      if (!have[k]) missing += std::string(missing.empty() ? "" : ", ") + n[k];
    throw MeasuredLoadError(where + ": column " + missing + " missing (components need all of " + names + ")");
  }
  return c;
}

enum class Field { kNumber, kGap, kBad };

constexpr double kLargestValue = 1e7;

Field parseField(const std::string& text, double& value) {
  if (text.empty()) return Field::kGap;
  const auto number = parseNumber(text);  // hexadecimal ("0x1p3"), which no lab writes, is not a number
  if (!number) return Field::kBad;
  value = *number;
  return std::isnan(value) ? Field::kGap : Field::kNumber;
}

// Fills `out` from the data rows (no blank ones, fields trimmed).
void readRows(const std::vector<CsvRecord>& rows, const std::vector<std::string>& labels, const Columns& c,
              const std::string& source, MeasuredLoad& out) {
  std::vector<std::size_t> used = {c.time};
  for (const auto& col : {c.fx, c.fy, c.fz, c.f})
    if (col) used.push_back(*col);
  for (const CsvRecord& row : rows) {
    const int line_no = row.line;
    const std::string at = source + " line " + std::to_string(line_no);
    const std::vector<std::string>& fields = row.fields;
    if (fields.size() != labels.size())
      throw MeasuredLoadError(at + ": " + std::to_string(fields.size()) + " fields, the header has " +
                              std::to_string(labels.size()));
    std::vector<double> v(labels.size(), 0.0);
    bool gap = false;
    for (std::size_t k : used) {
      const Field f = parseField(fields[k], v[k]);
      if (f == Field::kBad)
        throw MeasuredLoadError(at + ", column '" + labels[k] + "': '" + clipForMessage(fields[k]) +
                                "' is not a number");
      if (f == Field::kGap || !std::isfinite(v[k])) gap = true;
      // No joint load (N) or trial time (s) comes near 1e7: a damaged value, not a gap.
      else if (std::abs(v[k]) > kLargestValue)
        throw MeasuredLoadError(at + ", column '" + labels[k] + "': " + clipForMessage(fields[k]) +
                                " is implausibly large");
    }
    if (gap) {
      out.skipped_lines.push_back(line_no);
      continue;
    }
    if (!out.time_s.empty() && !(v[c.time] > out.time_s.back()))
      throw MeasuredLoadError(at + ": time " + fields[c.time] + " does not increase");
    out.time_s.push_back(v[c.time]);
    if (c.fx) {
      out.Fx_N.push_back(v[*c.fx]);
      out.Fy_N.push_back(v[*c.fy]);
      out.Fz_N.push_back(v[*c.fz]);
    }
    if (c.f)
      out.F_N.push_back(v[*c.f]);
    else
      out.F_N.push_back(std::sqrt(v[*c.fx] * v[*c.fx] + v[*c.fy] * v[*c.fy] + v[*c.fz] * v[*c.fz]));
  }
  out.resultant_computed = !c.f.has_value();
}

// OrthoLoad's label line: first field `Time` (the header's "Time:" paragraph is not it).
bool isOrthoLoadLabelLine(const std::string& line) {
  const std::vector<std::string> f = splitWhitespace(line);
  return f.size() >= 2 && lower(f[0]) == "time";
}

/// The CSV records of a measured-load table after its header record, fields trimmed.
std::vector<CsvRecord> csvRows(const std::string& text, const std::string& source) {
  std::vector<CsvRecord> records;
  try {
    records = readCsvRecords(text, source);
  } catch (const CsvError& e) {
    throw MeasuredLoadError(e.what());
  }
  std::erase_if(records, [](const CsvRecord& r) { return r.blank(); });
  for (CsvRecord& r : records)
    for (std::string& f : r.fields) f = trim(f);
  records.erase(records.begin());
  return records;
}

/// The rows of an OrthoLoad table from line `first` (0-based) on, fields separated by whitespace.
std::vector<CsvRecord> whitespaceRows(const std::vector<std::string>& lines, std::size_t first) {
  std::vector<CsvRecord> rows;
  for (std::size_t i = first; i < lines.size(); ++i)
    if (!trim(lines[i]).empty()) rows.push_back({static_cast<int>(i) + 1, splitWhitespace(lines[i])});
  return rows;
}

}  // namespace

MeasuredLoad parseMeasuredLoad(const std::string& text, const std::string& source) {
  const std::vector<std::string> lines = splitLines(text);
  MeasuredLoad out;
  out.source = source;
  std::size_t first = 0;
  while (first < lines.size() && trim(lines[first]).empty()) ++first;
  if (first == lines.size()) throw MeasuredLoadError(source + " is empty");

  const std::vector<std::string> csv_header = splitFields(trim(lines[first]), ',');
  if (csv_header.size() >= 2 && lower(csv_header[0]) == "time") {
    out.format = "csv";
    const std::string where = source + " line " + std::to_string(first + 1);
    const Columns c = findForceColumns(csv_header, where, false);
    readRows(csvRows(text, source), csv_header, c, source, out);
  } else {
    std::size_t label = first;
    while (label < lines.size() && !isOrthoLoadLabelLine(lines[label])) ++label;
    if (label == lines.size())
      throw MeasuredLoadError(source +
                              ": not a measured-load file: expected a CSV header 'time,Fx,Fy,Fz[,F]' on the first "
                              "line, or an OrthoLoad label line starting with 'Time' (Time Fgx Fgy Fgz Fg ...)");
    out.format = "orthoload";
    const std::vector<std::string> labels = splitWhitespace(lines[label]);
    const std::string where = source + " line " + std::to_string(label + 1);
    const Columns c = findForceColumns(labels, where, true);
    std::size_t data = label + 1;
    while (data < lines.size() && trim(lines[data]).empty()) ++data;
    if (data < lines.size() && trim(lines[data]).front() == '[') {
      // Units: a force in kN or in % body weight read as N would be silently wrong.
      const std::vector<std::string> units = splitWhitespace(lines[data]);
      if (units.size() == labels.size()) {
        for (const auto& col : {c.fx, c.fy, c.fz, c.f})
          if (col && units[*col] != "[N]")
            throw MeasuredLoadError(source + " line " + std::to_string(data + 1) + ", column '" + labels[*col] +
                                    "': unit " + units[*col] + ", expected [N]");
      }
      ++data;
    }
    readRows(whitespaceRows(lines, data), labels, c, source, out);
  }
  if (out.time_s.size() < 2)
    throw MeasuredLoadError(source + ": " + std::to_string(out.time_s.size()) + " usable samples, need at least 2");
  return out;
}

MeasuredLoad readMeasuredLoad(const std::string& path) {
  std::string problem;
  const auto text = readTextFile(path, problem);
  if (!text) throw MeasuredLoadError(path + ": " + problem);
  return parseMeasuredLoad(*text, path);
}

}  // namespace girdle
