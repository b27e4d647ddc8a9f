#include "motion/opensim_marker_locations.hpp"

#include "io/text.hpp"
#include "motion/measured_rows.hpp"

namespace girdle::motion {

MarkerTable readOpenSimMarkerLocations(const std::string& text, const std::string& source) {
  const std::vector<std::string> lines = splitLines(text);
  StorageHeader h;
  try {
    h = readStorageHeader(lines, source, "an OpenSim marker-locations .sto table");
  } catch (const StorageError& e) {
    throw MotionError(e.what());
  }
  const Table& t = h.table;
  const int label_line = h.label_line;
  const std::string at = source + " line " + std::to_string(label_line + 1);

  double scale = 1.0;
  std::string unit = "m";
  for (const auto& [key, value] : t.header)
    if (lower(key) == "units") {
      scale = markerUnitScale(value, source + ", header 'Units'");
      unit = value;
    }

  MarkerTable out;
  out.source = source;
  for (const std::string& w : t.warnings) out.warnings.push_back(source + ": " + w);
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
  rows.storageRows(lines, label_line + 1, t.labels.size());
  finishMarkerTable(out, rows, scale);
  if (out.frames() == 0)
    throw MotionError(source + ": no data rows after the labels (line " + std::to_string(label_line + 1) + ")");
  return out;
}

}  // namespace girdle::motion
