// From a musculoskeletal model and a motion to the numbers of the sharing problem.
//
// For every frame (q, v, v̇ and the external point loads): the constraint Jacobian Φ_v,
// M v̇ and g (gravity, gyroscopic terms, loads); each segment's path (length, lengthening
// velocity, generalised force of a unit tension Q_i) and Hill state (C_i, P_i, K_i); the
// glenohumeral stability rows and the scapulothoracic compression bounds; reserve
// actuators on the rotational coordinates of the moving bodies, and the model's coordinate
// actuators (as reserves whose direction is the coordinate's, per frame).
//
// The glenoid frame (docs/sharing-problem.md §4, optim/glenoid_frame.hpp): built once per
// model from the scapula's AC, TS, AI and GH landmarks — the scapular plane, the transverse
// axis TS → GH in it, then the glenoid's inclination and version (Churchill et al. 2001 means
// by default; ModelProblemOptions::glenoid) — and constant in the scapula body. n points from
// the glenoid towards the humeral head, 0° is superior and 90° anterior. Quental et al. (2012)
// do not give theirs.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "geometry/path_state.hpp"
#include "multibody/dynamics.hpp"
#include "muscles/muscle_state.hpp"
#include "muscles/musculoskeletal_model.hpp"
#include "optim/glenoid_frame.hpp"
#include "optim/sharing_problem.hpp"

namespace girdle {

/// The kinematics of a motion as the builder needs them (one column per frame).
struct MotionFrames {
  Eigen::VectorXd time;                       // s
  Eigen::MatrixXd q;                          // 7 per body
  Eigen::MatrixXd v;                          // 6 per body
  Eigen::MatrixXd vdot;                       // 6 per body
  std::vector<std::vector<PointLoad>> loads;  // per frame (may be empty)
};

struct ModelProblemOptions {
  std::string glenohumeral_joint = "GH";
  std::string scapula_body = "Scapula";
  std::vector<std::string> scapulothoracic_contacts = {"TS_proj", "AI_proj"};
  bool glenohumeral_stability = true;
  /// The glenoid frame in the scapula (version, inclination, side, landmark names): the frame
  /// of the anatomical stability polygon and of the reported GH force components.
  GlenoidFrameOptions glenoid;
  /// A reverse prosthesis: the GH stability rows are the cone about the humeral cup axis
  /// (joint_stability.hpp) instead of the anatomical polygon in the glenoid frame. The
  /// reported GH frame is then the cup frame: n = −cup axis, 0° = the humerus's +x (anterior).
  std::optional<ReverseGlenohumeralStability> reverse_stability;
  bool scapulothoracic_compression = true;
  double min_scapulothoracic_compression_N = 0.0;
  /// Reserve moments on the three rotational coordinates of every body with mass.
  bool reserves = true;
  double reserve_strength_Nm = 1.0;
  /// The model's coordinate actuators (an OpenSim model's CoordinateActuators,
  /// muscles/coordinate_actuator.hpp) as reserves after girdle's own: named as in the model,
  /// strength optimal_force, bounds min_control and max_control, weight 1 and the muscles' own
  /// objective term (ReserveActuator::activation_like), direction Sᵀ per frame from the pose.
  /// This is how OpenSim's static optimisation treats them.
  bool model_actuators = true;
  /// J per (N·m)²: far dearer than any muscle. The energy cost rises with a slope at a = 0
  /// while a reserve's cost is quadratic, so a reserve always takes a share of order
  /// (muscle slope)/(2 weight): 1e-4 N·m on the default abduction at 1e6, 1e-6 N·m at 1e8.
  double reserve_weight = 1e8;
  /// Drop the passive muscle force (as OpenSim's static optimisation does).
  bool exclude_passive_force = false;
  /// Segments that carry no force, as if removed (a torn or paralysed muscle): activation
  /// fixed at 0 and no passive force. They keep their place in every result (zeros), so
  /// intact and disabled runs line up. An unknown name throws SharingProblemError.
  std::vector<std::string> disabled_segments;
  SharingObjective objective;
  CouplingOptions coupling;
};

struct ModelSharingProblem {
  SharingProblem problem;
  std::vector<std::vector<PathState>> paths;     // [frame][segment]
  std::vector<std::vector<MuscleState>> states;  // [frame][segment]
  /// The glenoid frame in the scapula (with GH stability on; also under a reverse prosthesis,
  /// where it is the frame of the reported force components only).
  std::optional<ScapularGlenoidFrame> glenoid;
};

/// Throws SharingProblemError naming the frame for a NaN pose, a missing joint or contact,
/// or a segment whose path cannot be evaluated.
ModelSharingProblem buildSharingProblem(const MusculoskeletalModel& model, const MotionFrames& motion,
                                        const ModelProblemOptions& options = {});

}  // namespace girdle
