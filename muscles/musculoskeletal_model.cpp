#include "muscles/musculoskeletal_model.hpp"

#include <cmath>
#include <map>

#include "geometry/path_evaluation.hpp"
#include "multibody/model_error.hpp"

namespace girdle {

namespace {

// Obstacle axes are built with obstacleFrameFromAxes (orthonormal to rounding), so a
// tight tolerance catches a frame that was not.
constexpr double kRotationTolerance = 1e-9;

}  // namespace

MusculoskeletalModel::MusculoskeletalModel(Model skeleton, std::vector<MuscleSegment> segments)
    : skeleton_(std::move(skeleton)), segments_(std::move(segments)) {
  std::map<std::string, int> seen;
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    const MuscleSegment& s = segments_[i];
    std::string element = "muscle ";
    if (s.name.empty())
      element.append("#").append(std::to_string(i + 1));
    else
      element.append(s.name);
    if (s.name.empty()) throw ModelError(element, "name", "a muscle segment needs a name");
    if (const auto it = seen.find(s.name); it != seen.end())
      throw ModelError(element, "name",
                       "duplicate segment name (already used by segment #" + std::to_string(it->second + 1) + ")");
    seen.emplace(s.name, static_cast<int>(i));
    if (s.muscle.empty()) throw ModelError(element, "muscle", "the muscle (group) name must not be empty");
    if (s.path.name != s.name)
      throw ModelError(element, "path", "the path is named '" + s.path.name + "', not like its segment");
    if (s.parameters.name != s.name)
      throw ModelError(element, "parameters",
                       "the parameters are named '" + s.parameters.name + "', not like their segment");
    try {
      validatePath(s.path, skeleton_.bodyCount(), kRotationTolerance);
    } catch (const ModelError& e) {
      // validatePath says "path DLTa, element 3 (stub)"; the model says "muscle DLTa, …".
      std::string where = e.element();
      if (where.rfind("path ", 0) == 0) where = "muscle " + where.substr(5);
      throw ModelError(where, e.field(), e.problem());
    }
    validate(s.parameters);

    int muscle = 0;
    for (; muscle < static_cast<int>(muscles_.size()); ++muscle)
      if (muscles_[static_cast<std::size_t>(muscle)] == s.muscle) break;
    if (muscle == static_cast<int>(muscles_.size())) {
      muscles_.push_back(s.muscle);
      muscle_segments_.emplace_back();
    }
    muscle_segments_[static_cast<std::size_t>(muscle)].push_back(static_cast<int>(i));
    segment_muscle_.push_back(muscle);
  }
}

MusculoskeletalModel::MusculoskeletalModel(Model skeleton, std::vector<MuscleSegment> segments,
                                           std::vector<CoordinateActuator> actuators)
    : MusculoskeletalModel(std::move(skeleton), std::move(segments)) {
  actuators_ = std::move(actuators);
  for (std::size_t i = 0; i < actuators_.size(); ++i) {
    const CoordinateActuator& a = actuators_[i];
    const std::string element = "CoordinateActuator " + (a.name.empty() ? "#" + std::to_string(i + 1) : a.name);
    if (a.name.empty()) throw ModelError(element, "name", "an actuator needs a name");
    if (findSegment(a.name)) throw ModelError(element, "name", "a muscle segment has the same name");
    for (std::size_t k = 0; k < i; ++k)
      if (actuators_[k].name == a.name) throw ModelError(element, "name", "duplicate actuator name");
    const TreeJoint& j = a.joint.joint;
    if (j.child < 0 || j.child >= skeleton_.bodyCount() || j.parent < kGround || j.parent >= skeleton_.bodyCount())
      throw ModelError(element, "coordinate", "its joint " + j.name + " names bodies the skeleton does not have");
    if (a.coordinate < 0 || a.coordinate >= a.joint.reference.size())
      throw ModelError(element, "coordinate", "is not a coordinate of the model");
    if (!(a.optimal_force > 0.0) || !std::isfinite(a.optimal_force))
      throw ModelError(element, "optimal_force", "must be a positive finite number");
    if (!(a.min_control <= a.max_control)) throw ModelError(element, "min_control", "must not exceed max_control");
  }
}

std::optional<int> MusculoskeletalModel::findSegment(const std::string& name) const {
  for (std::size_t i = 0; i < segments_.size(); ++i)
    if (segments_[i].name == name) return static_cast<int>(i);
  return std::nullopt;
}

std::optional<int> MusculoskeletalModel::findMuscle(const std::string& name) const {
  for (std::size_t i = 0; i < muscles_.size(); ++i)
    if (muscles_[i] == name) return static_cast<int>(i);
  return std::nullopt;
}

void evaluateMusclePaths(const MusculoskeletalModel& model, const std::vector<BodyFrame>& frames,
                         std::vector<PathState>& states) {
  states.resize(static_cast<std::size_t>(model.segmentCount()));
  for (int i = 0; i < model.segmentCount(); ++i)
    states[static_cast<std::size_t>(i)] = evaluatePath(model.segment(i).path, frames);
}

}  // namespace girdle
