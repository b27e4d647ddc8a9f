// OpenSim's marker-locations tables: the `<trial>_ik_model_marker_locations.sto` that OpenSim's
// InverseKinematicsTool writes with `report_marker_locations` (and the tables of
// validation/osim_forward_kinematics.py), read as landmark trajectories for `girdle motion
// markers` and `girdle subject fit`.
//
// Layout (InverseKinematicsTool.cpp: a Storage named "Model Marker Locations from IK", printed by
// Storage::print): a legacy .sto header — name line, `version=1`, `nRows=`, `nColumns=` (time
// included), `inDegrees=no`, `endheader` — then the labels `time` and NAME_tx NAME_ty NAME_tz
// for each marker, and rows of time and positions. Positions are in the model's ground frame and
// its length unit, metres in OpenSim models; a header entry `Units=mm` (or cm, m) is honoured.
// The header and labels are parsed by io/storage (legacy and version-3 files; a version-3 Vec3
// table, one column per marker, is refused with io/storage's message); the rows by the keep-going
// rules of motion/measured_rows.hpp (a bad value is missing, with an issue naming file, line,
// frame and column). Labels that are not x, y, z triples of one marker (in that order, suffixes
// _tx, _ty, _tz in any case) are a MotionError naming the file, the label line and the column.
#pragma once

#include <string>

#include "motion/measured_input.hpp"

namespace girdle::motion {

/// The table in `text` (`source` names it in messages).
MarkerTable readOpenSimMarkerLocations(const std::string& text, const std::string& source);

}  // namespace girdle::motion
