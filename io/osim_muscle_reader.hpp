// Reads the muscles of an OpenSim model file (its ForceSet) into girdle muscle segments for
// the skeleton io/osim_reader made of the same file (docs/osim-import.md §Muscles).
//
// Read: Thelen2003Muscle (max_isometric_force, optimal_fiber_length, tendon_slack_length,
// pennation_angle_at_optimal, max_contraction_velocity, activation and deactivation time
// constants, min_control/max_control as the activation bounds, and the curve constants
// KshapeActive, KshapePassive, FmaxMuscleStrain, Af, Flen into girdle's thelen2003 curves),
// with a GeometryPath of PathPoints (shifted by −mass_center into girdle's body frames).
// Millard2012EquilibriumMuscle: the same shared properties (min_control defaulting to 0.01,
// as OpenSim's constructor sets it), fiber_damping, ignore_tendon_compliance,
// minimum_activation and the properties of its ActiveForceLengthCurve, ForceVelocityCurve and
// FiberForceLengthCurve objects over OpenSim's defaults; OpenSim's changes for the damped or
// classic model are applied (muscles/millard2012_muscle.hpp; one warning per change, naming
// the muscles) and the curves are OpenSim's quintic-Bézier curves
// (muscles/millard2012_curves.hpp).
// girdle's tendon is rigid, as OpenSim's static optimisation takes every tendon, so
// FmaxTendonStrain and the TendonForceLengthCurve are not used; PCSA and volume, which only
// girdle's energy cost needs, come from F0 at the default specific tension.
//
// Wrap objects: WrapCylinder, WrapSphere and WrapEllipsoid of the bodies' (and the 4.x
// Ground's) WrapObjectSets, referenced by a path's PathWrapSet (wrap_object, range, method),
// become the path's opensim_wraps, evaluated by OpenSim's rules
// (geometry/opensim_wrap_path.hpp; semantics and approximations in docs/osim-import.md).
// An inactive wrap object is skipped with a warning; an ellipsoid whose method is not
// "midpoint" is approximated by the midpoint rule, with a warning.
//
// MovingPathPoint (3.x MovingMusclePoint): a path point whose location in its body is a
// function (Constant, LinearFunction, SimmSpline, MultiplierFunction of these) of one joint
// coordinate, evaluated at each pose from that joint's bodies (geometry/moving_points.hpp,
// PathDefinition::moving_points). CoordinateActuator (coordinate, optimal_force, min_control,
// max_control with Inf): the model's actuators (muscles/coordinate_actuator.hpp), returned by
// readOsimForceSet.
//
// Not imported, and listed all at once with their lines in one ModelError after the whole
// ForceSet is read (osim::Source::unsupported): other force types, ConditionalPathPoint, a
// moving point's function of another kind or following two coordinates, an actuator or
// moving point on a coordinate whose OpenSim speed girdle does not map (BallJoint,
// FreeJoint, ...), other wrap types used by a path (WrapTorus, WrapDoubleCylinderObst, ...).
// Malformed input stops at once with a ModelError naming the element: Millard parameters
// OpenSim refuses, a PathWrap naming no
// wrap object, unknown bodies or coordinates, bad numbers, ranges, methods or quadrants. The option
// drop_wrap_objects imports the paths without their wraps, and says so in the warnings; it
// exists for inspection, not for comparisons with OpenSim.
#pragma once

#include <string>
#include <vector>

#include "io/osim_reader.hpp"
#include "muscles/musculoskeletal_model.hpp"

namespace girdle {

struct OsimMuscleOptions {
  bool drop_wrap_objects = false;
};

/// The ForceSet as girdle imports it.
struct OsimForceSet {
  std::vector<MuscleSegment> muscles;
  std::vector<CoordinateActuator> actuators;
};

/// The muscles and coordinate actuators of the ForceSet; disabled forces are skipped with a
/// warning.
OsimForceSet readOsimForceSet(const std::string& xml, const std::string& source_name, const OsimModel& osim,
                              const OsimMuscleOptions& options, std::vector<std::string>& warnings);
OsimForceSet readOsimForceSetFile(const std::string& path, const OsimModel& osim, const OsimMuscleOptions& options,
                                  std::vector<std::string>& warnings);

/// Muscle segments of the ForceSet (readOsimForceSet's muscles; a warning counts actuators
/// left out); disabled forces are skipped with a warning.
std::vector<MuscleSegment> readOsimMuscles(const std::string& xml, const std::string& source_name,
                                           const OsimModel& osim, const OsimMuscleOptions& options,
                                           std::vector<std::string>& warnings);
std::vector<MuscleSegment> readOsimMusclesFile(const std::string& path, const OsimModel& osim,
                                               const OsimMuscleOptions& options, std::vector<std::string>& warnings);

}  // namespace girdle
