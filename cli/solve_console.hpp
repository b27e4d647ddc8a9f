// What `girdle solve` prints when it is done: status, solver figures, failed and acceptable
// frames, reserves, a reverse prosthesis' impingement, the largest muscle forces and the peak
// joint reactions, and where the files are.
#pragma once

#include <ostream>
#include <string>

#include "pipeline/result_folder.hpp"

namespace girdle::cli {

void printSolveResults(std::ostream& os, const pipeline::SolveRun& run, const pipeline::WrittenResults& written,
                       const std::string& dir);

}  // namespace girdle::cli
