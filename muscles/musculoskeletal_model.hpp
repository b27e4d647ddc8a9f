// A musculoskeletal model: the multibody skeleton (multibody/model.hpp) and its muscle
// segments, each an obstacle-set path (geometry/path_definition.hpp) with the Hill-type
// muscle-tendon parameters of that segment (muscles/muscle_parameters.hpp).
//
// Vocabulary. A *segment* is one actuator line of action, with its own path and parameters
// (Quental et al. 2012, Table 5: 37 segments, e.g. "DLTa", the acromial deltoid). A *muscle*
// is the anatomical muscle the segment belongs to ("deltoid"); several segments share one
// muscle name. The muscle name only groups segments (reports, EMG comparison): no algorithm
// adds anything up per muscle.
//
// An OpenSim model also brings its CoordinateActuators (muscles/coordinate_actuator.hpp):
// generalised forces along joint coordinates, which the static optimisation solves for beside
// the muscles (optim/model_sharing_problem.hpp).
//
// Frames and units: as in the skeleton. Path points and obstacle centres are in the frame of
// the body they are fixed to (m); parameters in SI (N, m, rad, s), vmax in L0/s.
//
// The model is immutable. Construction validates everything (unique non-empty names, every
// path against the skeleton with validatePath, every parameter set with validate(), the
// parameter set named like its segment) and throws ModelError naming the segment, so that a
// MusculoskeletalModel that exists is usable. Evaluating the paths (evaluateMusclePaths
// below) reads the model and body frames and writes only into the caller's buffers, so
// frames can be evaluated in parallel with one buffer per thread.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "geometry/path_definition.hpp"
#include "geometry/path_state.hpp"
#include "multibody/model.hpp"
#include "muscles/coordinate_actuator.hpp"
#include "muscles/muscle_parameters.hpp"

namespace girdle {

struct MuscleSegment {
  std::string name;             ///< segment name, unique in the model ("DLTa")
  std::string muscle;           ///< the muscle it belongs to ("deltoid")
  PathDefinition path;          ///< path.name == name
  MuscleParameters parameters;  ///< parameters.name == name
};

class MusculoskeletalModel {
 public:
  /// Takes the skeleton and the segments; throws ModelError (element "muscle <name>") on
  /// the first problem: empty or duplicate segment name, empty muscle name, a path that
  /// fails validatePath (bodies of `skeleton`, rotation tolerance 1e-9), invalid parameters,
  /// or path/parameter names that differ from the segment's.
  MusculoskeletalModel(Model skeleton, std::vector<MuscleSegment> segments);
  /// With the model's coordinate actuators (an OpenSim model's CoordinateActuators); throws
  /// ModelError (element "CoordinateActuator <name>") for an empty or repeated name (segments
  /// included), a joint or coordinate the skeleton lacks, optimal_force not positive and finite,
  /// or min_control > max_control.
  MusculoskeletalModel(Model skeleton, std::vector<MuscleSegment> segments, std::vector<CoordinateActuator> actuators);

  const Model& skeleton() const { return skeleton_; }
  const std::string& name() const { return skeleton_.name(); }

  int segmentCount() const { return static_cast<int>(segments_.size()); }
  const std::vector<MuscleSegment>& segments() const { return segments_; }
  const MuscleSegment& segment(int i) const { return segments_.at(static_cast<std::size_t>(i)); }
  std::optional<int> findSegment(const std::string& name) const;

  int actuatorCount() const { return static_cast<int>(actuators_.size()); }
  const std::vector<CoordinateActuator>& actuators() const { return actuators_; }

  /// Muscle names in order of first appearance among the segments.
  const std::vector<std::string>& muscles() const { return muscles_; }
  int muscleCount() const { return static_cast<int>(muscles_.size()); }
  std::optional<int> findMuscle(const std::string& name) const;
  /// Indices of the segments of muscle `muscle` (index into muscles()), in model order.
  const std::vector<int>& segmentsOfMuscle(int muscle) const {
    return muscle_segments_.at(static_cast<std::size_t>(muscle));
  }
  /// Index into muscles() of the muscle of segment i.
  int muscleOfSegment(int i) const { return segment_muscle_.at(static_cast<std::size_t>(i)); }

 private:
  Model skeleton_;
  std::vector<MuscleSegment> segments_;
  std::vector<CoordinateActuator> actuators_;
  std::vector<std::string> muscles_;
  std::vector<std::vector<int>> muscle_segments_;
  std::vector<int> segment_muscle_;
};

/// Every segment's path at the pose given by `frames` (one per skeleton body, e.g.
/// Workspace::frames after setPositions). `states` is resized to segmentCount().
void evaluateMusclePaths(const MusculoskeletalModel& model, const std::vector<BodyFrame>& frames,
                         std::vector<PathState>& states);

}  // namespace girdle
