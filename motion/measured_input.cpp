#include "motion/measured_input.hpp"

#include <algorithm>
#include <map>

#include "io/csv.hpp"
#include "io/storage.hpp"
#include "io/text.hpp"
#include "io/text_file.hpp"
#include "motion/measured_rows.hpp"
#include "motion/opensim_marker_locations.hpp"

namespace girdle::motion {

namespace {
// Beyond this an angle-table value is not a measurement (no joint turns through 10^5 degrees):
// it is treated as missing, with an issue (markers: kMaxMarkerCoordinate_m).
constexpr double kMaxAngleValue = 1e5;

std::string extension(const std::string& path) {
  const auto slash = path.find_last_of("/\\");
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return {};
  return lower(path.substr(dot));
}

std::string readText(const std::string& path) {
  std::string problem;
  const auto text = readTextFile(path, problem);
  if (!text) throw MotionError(path + ": " + problem);
  return *text;
}

bool isTimeLabel(const std::string& label) {
  const std::string l = lower(unquote(label));
  return l == "time" || l == "t" || l.rfind("time ", 0) == 0 || l.rfind("time(", 0) == 0 || l.rfind("time_", 0) == 0 ||
         l.rfind("time[", 0) == 0;
}

char csvDelimiter(const std::string& label_line) {
  for (char c : {',', ';', '\t'})
    if (label_line.find(c) != std::string::npos) return c;
  return ',';
}

bool isComment(const std::string& line) {
  const std::string t = trim(line);
  return !t.empty() && t[0] == '#';
}

/// The records of a lab CSV table without its blank and '#' comment lines, fields trimmed: the
/// first is the label line, whose first ',', ';' or tab is the separator of the whole table.
std::vector<CsvRecord> labCsvRecords(const std::string& text, const std::string& source) {
  const std::vector<std::string> lines = splitLines(text);
  const auto label_line =
      std::find_if(lines.begin(), lines.end(), [](const std::string& l) { return !trim(l).empty() && !isComment(l); });
  if (label_line == lines.end()) throw MotionError(source + ": empty file (no label line)");
  std::vector<CsvRecord> records;
  try {
    records = readCsvRecords(text, source, csvDelimiter(*label_line));
  } catch (const CsvError& e) {
    throw MotionError(e.what());
  }
  std::erase_if(records, [](const CsvRecord& r) { return r.blank() || isComment(r.fields[0]); });
  if (records.empty()) throw MotionError(source + ": empty file (no label line)");  // a quoted comment took it
  for (CsvRecord& r : records)
    for (std::string& f : r.fields) f = trim(f);
  return records;
}

/// The labels of a lab CSV table's label record, trailing empty ones (a line padded with
/// separators) dropped.
std::vector<std::string> csvLabels(const CsvRecord& label_record) {
  std::vector<std::string> labels = label_record.fields;
  while (!labels.empty() && labels.back().empty()) labels.pop_back();
  return labels;
}

// ------------------------------------------------------------------ angle tables

SampledTable readStorageLike(const std::vector<std::string>& lines, const std::string& source) {
  const StorageHeader h = readStorageHeader(lines, source, "an OpenSim .mot/.sto table");
  const Table& t = h.table;
  const int label_line = h.label_line;
  SampledTable out;
  out.source = source;
  out.in_degrees = t.in_degrees;
  out.warnings = t.warnings;
  out.columns.assign(t.labels.begin() + 1, t.labels.end());
  MeasuredRows rows(source, out.columns, kMaxAngleValue, "in the file's units");
  rows.storageRows(lines, label_line + 1, t.labels.size());
  rows.finish(out.time, out.values, out.data_rows, out.lines, out.issues);
  return out;
}

/// The data records of a CSV table (all but its label record; trailing empty fields dropped):
/// time and values into `rows`, a wrong field count as the row's problem.
void collectCsvRows(const std::vector<CsvRecord>& records, std::size_t fields, MeasuredRows& rows) {
  for (std::size_t i = 1; i < records.size(); ++i) {
    std::vector<std::string> f = records[i].fields;
    while (f.size() > fields && f.back().empty()) f.pop_back();
    std::string problem;
    if (f.size() != fields)
      problem = "the row has " + std::to_string(f.size()) + " fields for " + std::to_string(fields) + " columns";
    rows.row(records[i].line, f[0], std::vector<std::string>(f.begin() + 1, f.end()), problem);
  }
}

SampledTable readCsvTable(const std::string& text, const std::string& source) {
  const std::vector<CsvRecord> records = labCsvRecords(text, source);
  const std::vector<std::string> labels = csvLabels(records.front());
  const std::string at = source + " line " + std::to_string(records.front().line);
  if (labels.empty() || !isTimeLabel(labels[0]))
    throw MotionError(at + ": the first column must be the time (labelled 'time'), got '" +
                      (labels.empty() ? std::string() : clipForMessage(labels[0])) + "'");
  for (std::size_t c = 1; c < labels.size(); ++c)
    if (labels[c].empty()) throw MotionError(at + ": column " + std::to_string(c + 1) + " has no label");
  SampledTable out;
  out.source = source;
  out.columns.assign(labels.begin() + 1, labels.end());
  MeasuredRows rows(source, out.columns, kMaxAngleValue, "in the file's units");
  collectCsvRows(records, labels.size(), rows);
  rows.finish(out.time, out.values, out.data_rows, out.lines, out.issues);
  return out;
}

}  // namespace

SampledTable readAngleText(const std::string& text, const std::string& source, const AngleReadOptions& options) {
  if (extension(source) == ".csv") {
    SampledTable t = readCsvTable(text, source);
    t.in_degrees = options.csv_in_degrees;
    return t;
  }
  return readStorageLike(splitLines(text), source);
}

SampledTable readAngleFile(const std::string& path, const AngleReadOptions& options) {
  return readAngleText(readText(path), path, options);
}

// ------------------------------------------------------------------ markers

namespace {

MarkerTable readTrc(const std::vector<std::string>& lines, const std::string& source) {
  if (lines.size() < 5)
    throw MotionError(source + ": a .trc file needs 5 header lines, it has " + std::to_string(lines.size()));
  const auto keys = splitFields(lines[1], '\t');
  const auto vals = splitFields(lines[2], '\t');
  std::map<std::string, std::string> header;
  for (std::size_t i = 0; i < keys.size() && i < vals.size(); ++i)
    if (!keys[i].empty()) header[lower(keys[i])] = vals[i];
  const auto units = header.find("units");
  if (units == header.end()) throw MotionError(source + " line 2: no 'Units' entry in the .trc header");
  const double scale = markerUnitScale(units->second, source + " line 3");

  const auto names_line = splitFields(lines[3], '\t');
  if (names_line.size() < 2 || lower(names_line[0]).rfind("frame", 0) != 0 || lower(names_line[1]) != "time")
    throw MotionError(source + " line 4: expected 'Frame#', 'Time' and the marker names");
  MarkerTable out;
  out.source = source;
  for (std::size_t i = 2; i < names_line.size(); ++i)
    if (!names_line[i].empty()) out.markers.push_back(names_line[i]);
  if (out.markers.empty()) throw MotionError(source + " line 4: no marker names");
  if (const auto nm = header.find("nummarkers");
      nm != header.end() && trim(nm->second) != std::to_string(out.markers.size()))
    out.warnings.push_back(source + ": the header says NumMarkers " + trim(nm->second) + ", line 4 names " +
                           std::to_string(out.markers.size()));
  std::vector<std::string> columns;
  for (const auto& m : out.markers)
    for (const char* a : {"_x", "_y", "_z"}) columns.push_back(m + a);
  MeasuredRows rows(source, columns, kMaxMarkerCoordinate_m / scale, trim(units->second));
  for (int i = 5; i < static_cast<int>(lines.size()); ++i) {
    if (trim(lines[i]).empty()) continue;
    std::vector<std::string> f =
        lines[i].find('\t') != std::string::npos ? splitFields(lines[i], '\t') : splitWhitespace(lines[i]);
    while (f.size() > columns.size() + 2 && f.back().empty()) f.pop_back();
    std::string problem;
    if (f.size() < 2)
      problem = "the row has no time";
    else if (f.size() > columns.size() + 2)
      problem = "the row has " + std::to_string(f.size() - 2) + " coordinates for " +
                std::to_string(out.markers.size()) + " markers";
    const std::string time_token = f.size() >= 2 ? f[1] : std::string();
    std::vector<std::string> values(f.size() > 2 ? f.begin() + 2 : f.end(), f.end());
    values.resize(columns.size());  // trailing missing markers are empty fields
    rows.row(i + 1, time_token, values, problem);
  }
  finishMarkerTable(out, rows, scale);
  if (const auto nf = header.find("numframes"); nf != header.end() && trim(nf->second) != std::to_string(out.frames()))
    out.warnings.push_back(source + ": the header says NumFrames " + trim(nf->second) + ", the file has " +
                           std::to_string(out.frames()) + " frames with a time");
  return out;
}

MarkerTable readMarkerCsv(const std::string& text, const std::string& source, double scale) {
  const std::vector<CsvRecord> records = labCsvRecords(text, source);
  const std::vector<std::string> labels = csvLabels(records.front());
  const int li = records.front().line - 1;
  if (labels.empty() || !isTimeLabel(labels[0]))
    throw MotionError(source + " line " + std::to_string(li + 1) + ": the first column must be the time");
  MarkerTable out;
  out.source = source;
  // Columns come in x, y, z triples of one marker.
  if ((labels.size() - 1) % 3 != 0)
    throw MotionError(source + " line " + std::to_string(li + 1) + ": " + std::to_string(labels.size() - 1) +
                      " coordinate columns is not a multiple of 3 (x, y, z per marker)");
  for (std::size_t c = 1; c < labels.size(); c += 3) {
    std::string name;
    for (int a = 0; a < 3; ++a) {
      const std::string& l = labels[c + static_cast<std::size_t>(a)];
      const std::string low = lower(l);
      const char axis = "xyz"[a];
      const bool ok =
          low.size() > 2 && low.back() == axis && (low[low.size() - 2] == '_' || low[low.size() - 2] == '.');
      if (!ok)
        throw MotionError(source + " line " + std::to_string(li + 1) + ", column " + std::to_string(c + a + 1) + " '" +
                          l + "': expected <marker>_" + axis + " (x, y, z columns per marker)");
      const std::string stem = l.substr(0, l.size() - 2);
      if (a == 0)
        name = stem;
      else if (stem != name)
        throw MotionError(source + " line " + std::to_string(li + 1) + ", column '" + l + "': expected " + name + "_" +
                          axis);
    }
    out.markers.push_back(name);
  }
  std::vector<std::string> columns(labels.begin() + 1, labels.end());
  MeasuredRows rows(source, columns, kMaxMarkerCoordinate_m / scale, "in the file's units");
  collectCsvRows(records, labels.size(), rows);
  finishMarkerTable(out, rows, scale);
  return out;
}

}  // namespace

MarkerTable readMarkerText(const std::string& text, const std::string& source, const MarkerReadOptions& options) {
  if (extension(source) == ".csv") return readMarkerCsv(text, source, options.csv_units_to_m);
  const auto lines = splitLines(text);
  if (!lines.empty() && lower(trim(lines[0])).rfind("pathfiletype", 0) == 0) return readTrc(lines, source);
  if (extension(source) == ".sto") return readOpenSimMarkerLocations(text, source);
  throw MotionError(source +
                    ": not a .trc file (line 1 must start with 'PathFileType'), a .csv file nor an OpenSim "
                    "marker-locations .sto");
}

MarkerTable readMarkerFile(const std::string& path, const MarkerReadOptions& options) {
  return readMarkerText(readText(path), path, options);
}

int MarkerTable::find(const std::string& name, bool with_values) const {
  for (std::size_t i = 0; i < markers.size(); ++i)
    if (lower(markers[i]) == lower(name) && (!with_values || hasValues(static_cast<int>(i))))
      return static_cast<int>(i);
  return -1;
}

void renameMarkers(MarkerTable& table, const std::vector<std::pair<std::string, std::string>>& renames) {
  for (const auto& [from, to] : renames) {
    const int i = table.find(from);
    if (i < 0)
      throw MotionError(table.source + ": marker map " + from + "=" + to + ": the file has no marker '" + from + "'");
    const int j = table.find(to);
    if (j >= 0 && j != i) {
      if (table.hasValues(j))
        throw MotionError(table.source + ": marker map " + from + "=" + to + ": the file already has a marker '" +
                          table.markers[static_cast<std::size_t>(j)] + "' with values");
      // Drop the empty declared column of the new name.
      const Eigen::Index cols = table.xyz.cols();
      Eigen::MatrixXd kept(table.xyz.rows(), cols - 3);
      kept << table.xyz.leftCols(3 * j), table.xyz.rightCols(cols - 3 * j - 3);
      table.xyz = kept;
      table.markers.erase(table.markers.begin() + j);
      table.markers[static_cast<std::size_t>(table.find(from))] = to;
      continue;
    }
    table.markers[static_cast<std::size_t>(i)] = to;
  }
}

std::vector<std::pair<std::string, std::string>> parseMarkerMap(const std::string& text) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const std::string& item : splitFields(text, ',')) {
    if (item.empty()) continue;
    const auto eq = item.find('=');
    const std::string from = eq == std::string::npos ? "" : trim(item.substr(0, eq));
    const std::string to = eq == std::string::npos ? "" : trim(item.substr(eq + 1));
    if (from.empty() || to.empty())
      throw MotionError("marker map entry '" + item + "': expected OLD=NEW (e.g. US2=US,RS2=RS)");
    out.emplace_back(from, to);
  }
  return out;
}

}  // namespace girdle::motion
