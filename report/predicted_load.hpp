// The predicted load of one joint, read from a folder `girdle solve` wrote:
//
//   reactions_N.csv   <JOINT>_fx, _fy, _fz, _f: the joint's force on its child body, global
//                     (thorax) axes, N. The resultant _f is what is compared.
//   frames.csv        ok, within_tolerance (a frame with both 0 was not solved: kept = false),
//                     humerus_elevation_deg when the motion has it.
//   gh_stability.csv  joint GH only, when present: the head's load on the glenoid in the
//                     glenoid frame (glenoid_Fx_anterior_N, glenoid_Fy_superior_N,
//                     glenoid_Fz_lateral_N), OrthoLoad's axes; these are the components. For
//                     other joints the global components are not in an implant's frame, so
//                     none are given.
//
// The three files must have the same frames (times equal to 1e-9 s).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "report/load_comparison.hpp"

namespace girdle::report {

struct PredictedJointLoad {
  PredictedLoad predicted;
  std::string components_source;    ///< "gh_stability.csv (glenoid frame)" or empty
  std::vector<std::string> joints;  ///< every joint reactions_N.csv has
};

/// Throws ReportError naming the file (and column) when a file or column is missing or the
/// frames disagree; an unknown joint names the joints the folder has.
PredictedJointLoad readPredictedJointLoad(const std::filesystem::path& dir, const std::string& joint);

}  // namespace girdle::report
