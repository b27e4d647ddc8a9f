// Every landmark's (for an .osim model: every marker's) position in ground at every frame
// of a motion, as a table in the layout of OpenSim's `_ik_model_marker_locations.sto`:
// time, then NAME_tx NAME_ty NAME_tz per marker, in metres. With it a user compares
// girdle's forward kinematics with OpenSim's for the same coordinates.
#pragma once

#include "io/storage.hpp"
#include "motion/motion.hpp"
#include "multibody/model.hpp"

namespace girdle::motion {

Table markerLocations(const Model& model, const Motion& m);

}  // namespace girdle::motion
