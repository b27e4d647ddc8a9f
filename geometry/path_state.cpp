#include "geometry/path_state.hpp"

namespace girdle {

int severity(ObstacleStatus s) {
  switch (s) {
    case ObstacleStatus::kNoContact: return 0;
    case ObstacleStatus::kWrapped: return 1;
    case ObstacleStatus::kEndPointInside: return 2;
    case ObstacleStatus::kWrongSide: return 3;
    case ObstacleStatus::kNoSolution: return 4;
  }
  return 4;
}

bool PathState::regular() const {
  for (const ObstacleState& o : obstacles)
    if (severity(o.status) > 1) return false;
  return true;
}

ObstacleStatus PathState::worstStatus() const {
  ObstacleStatus worst = ObstacleStatus::kNoContact;
  for (const ObstacleState& o : obstacles)
    if (severity(o.status) > severity(worst)) worst = o.status;
  return worst;
}

}  // namespace girdle
