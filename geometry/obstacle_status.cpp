#include "geometry/obstacle_status.hpp"

namespace girdle {

std::string_view toString(ObstacleStatus status) {
  switch (status) {
    case ObstacleStatus::kNoContact: return "no_contact";
    case ObstacleStatus::kWrapped: return "wrapped";
    case ObstacleStatus::kEndPointInside: return "end_point_inside";
    case ObstacleStatus::kWrongSide: return "wrong_side";
    case ObstacleStatus::kNoSolution: return "no_solution";
  }
  return "unknown";
}

std::string_view toString(StubContact contact) {
  switch (contact) {
    case StubContact::kNone: return "none";
    case StubContact::kCylinder: return "cylinder";
    case StubContact::kCap: return "cap";
    case StubContact::kCylinderAndCap: return "cylinder_and_cap";
  }
  return "unknown";
}

}  // namespace girdle
