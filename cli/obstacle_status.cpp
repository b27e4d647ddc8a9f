#include "cli/obstacle_status.hpp"

namespace girdle::cli {

std::string obstacleStatusText(const PathState& state) {
  if (state.obstacles.empty()) return "none";
  std::string out;
  for (const ObstacleState& o : state.obstacles) {
    if (!out.empty()) out.append(";");
    out.append(toString(o.part_status[0]));
    if (o.kind == ObstacleKind::kDoubleCylinder) out.append("+").append(toString(o.part_status[1]));
  }
  return out;
}

}  // namespace girdle::cli
