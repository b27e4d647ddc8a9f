#include "motion/opensim_marker_locations.hpp"

#include "io/storage.hpp"
#include "io/text_trim.hpp"
#include "motion/measured_rows.hpp"

namespace girdle::motion {

MarkerTable readOpenSimMarkerLocations(const std::string& text, const std::string& source) {
  const std::vector<std::string> lines = splitLines(text);
  int end = -1;
  for (int i = 0; i < static_cast<int>(lines.size()); ++i)
    if (lower(unquoteField(lines[i])) == "endheader") {
      end = i;
      break;
    }
  if (end < 0) throw MotionError(source + ": no 'endheader' line (not an OpenSim marker-locations .sto table)");
  int label_line = end + 1;
  while (label_line < static_cast<int>(lines.size()) && trim(lines[label_line]).empty()) ++label_line;
  if (label_line >= static_cast<int>(lines.size())) throw MotionError(source + ": no column labels after 'endheader'");
  std::string header;
  for (int i = 0; i <= label_line; ++i) header += lines[i] + "\n";
  Table t;
  try {
    t = readStorageString(header, source);  // header and labels only
  } catch (const StorageError& e) {
    throw MotionError(e.what());
  }
  const std::string at = source + " line " + std::to_string(label_line + 1);
  for (const std::string& w : t.warnings)
    if (w.find("no time column") != std::string::npos)
      throw MotionError(at + ": the first column must be 'time' (got '" + t.labels[1] + "')");

  double scale = 1.0;
  std::string unit = "m";
  for (const auto& [key, value] : t.header)
    if (lower(key) == "units") {
      scale = markerUnitScale(value, source + ", header 'Units'");
      unit = value;
    }

  MarkerTable out;
  out.source = source;
  for (const std::string& w : t.warnings)
    if (w.find(" rows, the file has ") == std::string::npos) out.warnings.push_back(source + ": " + w);
  const std::vector<std::string> columns(t.labels.begin() + 1, t.labels.end());
  if (columns.empty()) throw MotionError(at + ": no marker columns after 'time'");
  if (columns.size() % 3 != 0)
    throw MotionError(at + ": " + std::to_string(columns.size()) +
                      " coordinate columns is not a multiple of 3 (NAME_tx, NAME_ty, NAME_tz per marker)");
  static const char* const kSuffix[3] = {"_tx", "_ty", "_tz"};
  for (std::size_t c = 0; c < columns.size(); c += 3) {
    std::string name;
    for (std::size_t a = 0; a < 3; ++a) {
      const std::string& label = columns[c + a];
      const std::string low = lower(label);
      const bool suffixed = low.size() > 3 && low.compare(low.size() - 3, 3, kSuffix[a]) == 0;
      const std::string stem = suffixed ? label.substr(0, label.size() - 3) : std::string();
      if (a == 0 && suffixed) name = stem;
      if (!suffixed || stem != name)
        throw MotionError(at + ", column " + std::to_string(c + a + 2) + " '" + label + "': expected " +
                          (name.empty() ? std::string("<marker>") : name) + kSuffix[a] +
                          " (OpenSim's marker locations: NAME_tx, NAME_ty, NAME_tz per marker)");
    }
    out.markers.push_back(name);
  }

  MeasuredRows rows(source, columns, kMaxMarkerCoordinate_m / scale, unit);
  const std::size_t expected = t.labels.size();
  for (int i = label_line + 1; i < static_cast<int>(lines.size()); ++i) {
    const auto tok = splitWhitespace(lines[i]);
    if (tok.empty()) continue;
    std::string problem;
    if (tok.size() != expected)
      problem = "the row has " + std::to_string(tok.size()) + " values for " + std::to_string(expected) + " columns";
    rows.row(i + 1, tok[0], std::vector<std::string>(tok.begin() + 1, tok.end()), problem);
  }
  finishMarkerTable(out, rows, scale);
  if (out.frames() == 0) throw MotionError(source + ": no data rows after the labels (line " + std::to_string(label_line + 1) + ")");
  return out;
}

}  // namespace girdle::motion
