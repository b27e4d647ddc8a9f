// Inverse dynamics along a motion, as OpenSim's InverseDynamicsTool reports it: the
// generalised force of every coordinate at every frame (multibody/generalised_forces.hpp),
// named `<coordinate>_moment` for an angle and `<coordinate>_force` for a length, muscle
// forces left out, the motion's own loads (a hand-held mass) in.
//
// Coordinates (model_coordinates.hpp): an .osim model's own; for a shoulder model the arm's
// five (GH plane of elevation, elevation, axial rotation, elbow flexion, forearm rotation).
// Motion: an .osim model takes an OpenSim coordinates file prepared as OpenSim's tools do
// (opensim_motion.hpp: low-pass, spline derivatives, frame rule); a girdle model takes
// "abduction" (the built-in default) or a girdle motion file. An OpenSim setup file
// (io/opensim_setup.hpp, OpenSimJob::kInverseDynamics) gives model, coordinates, cut-off and
// time range, with paths relative to the setup file; explicit request fields win.
// Frames that are not assembled (status unassembled) are left out and named in `notes`.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "io/storage.hpp"

namespace girdle::motion {

struct InverseDynamicsRequest {
  std::string model;                 ///< empty: the setup's, else quental2012
  std::string motion;                ///< empty: the setup's, else abduction
  std::string setup;                 ///< OpenSim setup file, or empty
  std::optional<double> lowpass_hz;  ///< .osim models: overrides the setup's cut-off
  std::vector<double> time_range;    ///< {t0, t1} or empty
};

struct InverseDynamicsRun {
  std::string model_name;
  std::string motion_description;
  Table forces;                    ///< time, then one column per coordinate (N m or N)
  std::vector<std::string> notes;  ///< frames left out, with their cause
  std::string results_directory;   ///< the setup's (resolved), or empty
  std::string output_name;         ///< the setup's output file name without extension, or empty
};

/// Throws std::runtime_error (or MotionError, ModelError) naming what is wrong.
InverseDynamicsRun runInverseDynamics(const InverseDynamicsRequest& request);

}  // namespace girdle::motion
