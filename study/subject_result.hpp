// One subject's result: the small JSON a study keeps of a `girdle solve` output folder, so
// that 1000 subjects stay a few MB — the status, the scalar outputs and the curves the study
// asks for. Written to RUN/results/ID.json (under .partial first).
//
// Scalar outputs (all from summary.json, or from the curves):
//   peak_reaction_N.J, peak_reaction_BW.J   peak |reaction| of each joint J, N and % body weight
//   peak_force_N.SEG                         peak tendon force of each muscle segment
//   peak_muscle_force_N.MUSCLE               peak of the sum of a muscle's segments (per frame)
//   min_gh_stability_margin, max_gh_utilisation, min_st_compression_N, reserves_max,
//   max_equation_residual, objective, iterations, body_weight_N
//   CURVE@Edeg                               each requested curve at humeral elevation E
#pragma once

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "study/motion_elevation.hpp"

namespace girdle::study {

/// How a subject's solve ended: ok, infeasible, failed or timeout (and, in a merge, missing).
struct SubjectOutcome {
  std::string status;
  std::string message;
  int exit_code = 0;
  double seconds = 0.0;
};

/// The result JSON of a finished solve folder. `elevation` may be null (no at-elevation outputs).
nlohmann::json reduceSolveOutput(const std::filesystem::path& solve_dir, const std::vector<std::string>& curves,
                                 const ElevationCurve* elevation, const std::vector<double>& at_elevation_deg);

/// The status of a solve from its exit code, summary.json (if any) and log tail.
SubjectOutcome classifySolve(int exit_code, bool timed_out, double timeout_s, const std::filesystem::path& solve_dir,
                             const std::filesystem::path& log_file);

}  // namespace girdle::study
