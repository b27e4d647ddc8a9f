// The motions the muscle-path commands (`girdle paths`, `girdle model reference-lengths`)
// evaluate, chosen by one word or a file:
//   abduction  the default job: motion/abduction.hpp with its default options (coronal plane,
//              humeral elevation 13° → 109° in 7 s at 20 Hz, girdle by the bone-pin rhythm of Ludewig et al. 2009);
//   sweep      a simple built-in humeral elevation sweep without shoulder rhythm: the arm
//              (humerus, ulna, radius) turned rigidly about the glenohumeral centre Scapula GH,
//              about the thorax's −X axis (coronal abduction of the right arm), from the
//              reference pose by 0° → 100° at 10°/s, 20 Hz; clavicle and scapula stay at the
//              reference pose. Each pose is put on the constraints by projectPositions with
//              the humerus rotation held (it already satisfies them to the assembly tolerance);
//              velocities are the exact rigid-rotation rates, projected;
//   elbow      the elbow and forearm ranges with the shoulder at the default abduction's first
//              pose (in a '+' list of `model reference-lengths`: the previous motion's first pose)
//              (motion/elbow_range.hpp);
//   shrug      the built-in shrug with its default options (motion/abduction.hpp);
//   FILE       a motion file written by `girdle motion ... --out FILE` (motion/motion_file.hpp).
// Frames are SI; the sweep's angle is reported in degrees only in its description.
#pragma once

#include <string>
#include <vector>

#include "motion/motion.hpp"
#include "multibody/model.hpp"

namespace girdle::pipeline {

/// The names of the built-in motions above, for every command that takes --motion.
const std::vector<std::string>& builtinMotionNames();
bool isBuiltinMotion(const std::string& spec);
/// The built-in motions a solve accepts: those whose accelerations are computed (the sweep
/// and the elbow range carry none).
std::vector<std::string> solvableBuiltinMotions();

/// The motion named by `spec` (a built-in name or a motion file) for `model`; a misspelt name
/// is a MotionError listing the built-in ones (pipeline/named_inputs.hpp).
motion::Motion pathMotion(const Model& model, const std::string& spec);

/// The built-in sweep described above (rate in Hz, total rotation in degrees).
motion::Motion humeralElevationSweep(const Model& model, double total_deg = 100.0, double rate_deg_per_s = 10.0,
                                     double frame_rate_hz = 20.0);

}  // namespace girdle::pipeline
