// The obstacle statuses of a muscle path as one CSV field (`girdle paths`, `girdle model
// reference-lengths`).
#pragma once

#include <string>

#include "geometry/path_state.hpp"

namespace girdle::cli {

/// Each obstacle's status in path order, ';'-separated, a double cylinder's two parts joined by
/// '+' ("wrapped;no_contact", "wrapped+no_contact"); "none" for a path without obstacles.
std::string obstacleStatusText(const PathState& state);

}  // namespace girdle::cli
