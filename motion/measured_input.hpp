// Readers for measured kinematics: joint-angle tables (.mot/.sto, CSV) and landmark
// trajectories (.trc, CSV). Unlike io/storage.hpp (strict: the first bad value ends the
// read), these keep going: a bad value is recorded as missing (NaN) with a FrameIssue that
// names the file, line, data row, frame and column, and the motion pipeline fills or marks
// the frame. Nothing is dropped silently.
//
// Rules, for every format:
//   * a value that is NaN, infinite, empty or not a number → missing, one issue; so is a value
//     that cannot be a measurement (a marker coordinate beyond ±1 km, an angle-table value
//     beyond ±10⁵), which the low-pass filter would otherwise spread into every frame;
//   * a row with too few or too many values → all its values missing, one issue;
//   * a row whose time is not a finite number, or is not larger than the time of the last
//     kept row (non-monotonic or repeated) → the row cannot be placed in time: it is not
//     kept as a frame, and its issue says so (frame = −1, the data row is named);
//   * columns that the caller does not know are reported by the caller (the reader keeps
//     every column).
// Frame numbers in messages are the 0-based indices of the kept rows, which are the frames
// of the motion built from the table.
//
// .mot/.sto: the header and labels are parsed by io/storage (so `inDegrees` and the .mot rule
// are OpenSim's); the rows by the rules above. CSV: the first non-comment line ('#' starts a
// comment) holds the labels, the first column is time ("time", "t", "Time (s)" ...), the
// delimiter is ',' (or ';' or a tab, whichever the label line uses); angles are in degrees
// unless `csv_in_degrees` is false.
//
// .trc (the OpenSim/Motion Analysis marker format): line 1 `PathFileType`, line 2 the keys
// (DataRate ... Units ...), line 3 their values, line 4 `Frame# Time` and the marker names
// (each followed by two empty fields), line 5 the X1 Y1 Z1 ... labels, then rows of
// frame number, time and x y z per marker, tab-separated; a missing marker is empty fields
// (or fewer fields at the end of the row). Units mm, cm or m are converted to metres.
// Marker CSV: labels time, <name>_x, <name>_y, <name>_z (or .X/.Y/.Z, any case), units
// given by the caller (default metres). Marker .sto: OpenSim's marker-locations table (IK's
// _ik_model_marker_locations.sto; labels NAME_tx, NAME_ty, NAME_tz, metres),
// motion/opensim_marker_locations.hpp. The rows of every format: motion/measured_rows.hpp.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "motion/motion.hpp"

namespace girdle::motion {

/// A sampled table of a measured motion: time and data columns, NaN where missing.
struct SampledTable {
  std::string source;
  std::vector<std::string> columns;  // data column labels (time excluded)
  Eigen::VectorXd time;              // of the kept rows, strictly increasing
  Eigen::MatrixXd values;            // kept rows × columns; NaN = missing
  std::vector<int> data_rows;        // 1-based data row in the file, per kept row
  std::vector<int> lines;            // 1-based line in the file, per kept row
  bool in_degrees = false;           // angle tables: rotational columns in degrees
  std::vector<FrameIssue> issues;
  std::vector<std::string> warnings;  // header-level notes (e.g. from io/storage)
};

struct AngleReadOptions {
  bool csv_in_degrees = true;
};

/// Joint-angle table from .mot, .sto or .csv (by extension; other extensions: tried as .sto).
SampledTable readAngleFile(const std::string& path, const AngleReadOptions& options = {});
/// The same from text; `source` names it in messages and selects the format by extension.
SampledTable readAngleText(const std::string& text, const std::string& source, const AngleReadOptions& options = {});

/// Landmark trajectories: per marker three columns (x, y, z) in metres.
struct MarkerTable {
  std::string source;
  std::vector<std::string> markers;
  Eigen::VectorXd time;
  Eigen::MatrixXd xyz;  // kept rows × 3·markers (m); NaN = missing
  std::vector<int> data_rows, lines;
  std::vector<FrameIssue> issues;
  std::vector<std::string> warnings;

  int frames() const { return static_cast<int>(time.size()); }
  Vec3 position(int frame, int marker) const { return xyz.row(frame).segment<3>(3 * marker).transpose(); }
  bool present(int frame, int marker) const { return position(frame, marker).allFinite(); }
  /// A value in some frame.
  bool hasValues(int marker) const { return xyz.middleCols(3 * marker, 3).array().isFinite().any(); }
  /// Index of the first marker named `name` (without regard to case; with `with_values`, the
  /// first such marker that has a value), −1 if there is none.
  int find(const std::string& name, bool with_values = false) const;
};

struct MarkerReadOptions {
  double csv_units_to_m = 1.0;  // scale of CSV coordinates (0.001 for mm)
};

/// Renames markers (OLD → NEW, names matched without regard to case), for labs whose names
/// differ from the ISB ones (e.g. US2 → US). MotionError if OLD is not a marker of the table,
/// or NEW is already the name of another marker that has values (an empty declared column of
/// that name is dropped, since files often declare both).
void renameMarkers(MarkerTable& table, const std::vector<std::pair<std::string, std::string>>& renames);
/// Parses "OLD=NEW,OLD2=NEW2" (MotionError naming the bad entry).
std::vector<std::pair<std::string, std::string>> parseMarkerMap(const std::string& text);

/// .trc, .csv or an OpenSim marker-locations .sto (motion/opensim_marker_locations.hpp), by
/// extension (.trc: by its first line).
MarkerTable readMarkerFile(const std::string& path, const MarkerReadOptions& options = {});
MarkerTable readMarkerText(const std::string& text, const std::string& source, const MarkerReadOptions& options = {});

}  // namespace girdle::motion
