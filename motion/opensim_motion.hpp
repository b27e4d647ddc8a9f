// A girdle motion from an OpenSim coordinates file (an IK .mot or .sto) for a model read
// from an .osim file, prepared as OpenSim's AnalyzeTool and InverseDynamicsTool prepare it
// (shared/peers/opensim-arm26/README.md):
//   1. the model's coordinate columns are taken (others, e.g. marker columns, ignored);
//   2. with a cut-off > 0: padded, resampled and low-passed (motion/opensim_filter.hpp);
//      without: the file's own rows;
//   3. degrees converted to radians when the file says so, for the rotational coordinates
//      (translations are in metres, as OpenSim writes them);
//   4. a spline per coordinate gives q, q̇ and q̈ at the grid times (OpenSim differentiates
//      a quintic interpolating spline; girdle uses its cubic one, which agrees with
//      OpenSim's inverse dynamics on arm26 to 6e-4 N·m RMS);
//   5. frames: from the last grid time ≤ the initial time to the last grid time ≤ the final
//      time (OpenSim's rule), by default the file's first and last time;
//   6. each frame's Cartesian q, v, v̇ composed down the joint tree (composeState).
// Locked coordinates keep their default value. A coordinate without a column is an error
// naming it.
#pragma once

#include <optional>

#include "io/osim_reader.hpp"
#include "io/storage.hpp"
#include "motion/motion.hpp"
#include "motion/shoulder_kinematics.hpp"  // MotionError

namespace girdle::motion {

struct OpenSimMotionOptions {
  double lowpass_hz = -1.0;            ///< ≤ 0: no filtering (OpenSim's default −1)
  std::optional<double> initial_time;  ///< s
  std::optional<double> final_time;    ///< s
};

/// Throws MotionError for a missing coordinate column, a time range outside the file, or
/// fewer than 4 rows.
Motion openSimCoordinateMotion(const OsimModel& osim, const Table& coordinates, const OpenSimMotionOptions& options,
                               const std::string& source_name = "coordinates file");

}  // namespace girdle::motion
