// Why a frame has no solution: each frame Ipopt found infeasible is solved again alone (no
// coupling to its neighbours) with one requirement relaxed at a time, and the first relaxation
// that makes it feasible names the cause. Reserve moments cannot rescue the GH stability or the
// ST compression: they add moments, and those requirements are on joint forces.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "optim/sharing_problem.hpp"
#include "optim/sharing_solver.hpp"

namespace girdle {

enum class InfeasibilityCause {
  kGlenohumeralStability,       ///< feasible without the GH stability rows
  kScapulothoracicCompression,  ///< feasible without the ST compression bounds
  kStabilityAndCompression,     ///< feasible only without both
  kUnbalanced,                  ///< infeasible even without both: muscles and reserves cannot balance it
};
/// "gh_stability", "st_compression", "gh_stability_and_st_compression", "unbalanced".
const char* toString(InfeasibilityCause cause);
/// What the cause means, for a person (one clause).
const char* explanation(InfeasibilityCause cause);

struct FrameInfeasibility {
  int frame = 0;
  InfeasibilityCause cause = InfeasibilityCause::kUnbalanced;
};

/// The frames of each cause (in frame order), causes in the enum's order.
std::map<InfeasibilityCause, std::vector<int>> framesByCause(const std::vector<FrameInfeasibility>& diagnosed);

/// The cause for each frame of `solution` whose status is Infeasible (frame order).
std::vector<FrameInfeasibility> diagnoseInfeasibleFrames(const SharingProblem& problem, const SharingSolution& solution,
                                                         const SolverOptions& options = {});

}  // namespace girdle
