// A motion of the multibody model: poses, velocities and accelerations per frame, with a
// status per frame and the external loads that belong to the motion.
//
// Each frame k holds q_k (7 per body), v_k and v̇_k (6 per body, girdle's velocity
// coordinates: ṙ global, ω' body frame; r̈ global, ω̇' body frame). A frame whose status is
// `ok` or `interpolated` satisfies Φ(q_k) = 0 (to the assembly tolerance), Φ_v v_k = 0 and
// Φ_v v̇_k = γ(q_k, v_k); `max_residual_m` records |Φ|∞ at q_k. Frames are never dropped:
// a frame that could not be assembled keeps its best attempt with status `unassembled`, and
// `issues` says why, naming the frame (0-based index and time) and, for input problems,
// the column.
//
// Loads. A hand-held mass is data of the motion, not of the model: a point mass m on a body
// at p_B. As a load on that body it is the force the mass exerts on the hand,
//     F = m (g − a_P),   a_P = r̈ + R (ω̇' × p_B + ω' × (ω' × p_B)),
// its weight minus the force that accelerates it (a point mass has no moment about P).
// pointLoads(model, k) turns it into the core's PointLoad for frame k.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "motion/shoulder_kinematics.hpp"
#include "multibody/dynamics.hpp"
#include "multibody/model.hpp"

namespace girdle::motion {

enum class FrameStatus : int {
  kOk = 0,            // from valid input, assembled
  kInterpolated = 1,  // some input of this frame was missing or invalid; filled from neighbours, assembled
  kExtrapolated = 2,  // input missing at the start or end; held at the nearest valid frame, assembled
  kUnassembled = 3,   // the pose could not be put on the constraints: q, v, v̇ are not consistent
  kBridged = 4,       // the input could not be fitted (markers); the pose kInterpolated between fitted
                      // neighbours and put on the constraints: consistent, but not a fit of this frame
};
const char* toString(FrameStatus s);
/// True for statuses whose q, v, v̇ satisfy the constraints.
inline bool isConsistent(FrameStatus s) { return s != FrameStatus::kUnassembled; }

/// A problem found in the input or while building a frame.
struct FrameIssue {
  int frame = -1;       // 0-based frame index of the motion (−1: not one frame)
  int input_row = -1;   // 1-based data row of the input file (−1: none)
  double time = 0.0;    // s
  std::string column;   // the input column or marker, if one
  std::string message;  // complete, human-readable
};

/// A point mass carried by a body (e.g. a 2 kg mass held in the hand).
struct PointMass {
  std::string name = "hand_mass";
  std::string body = "Radius";
  Vec3 p_B = Vec3::Zero();  // in the body frame (m)
  double mass_kg = 0.0;
};

struct Motion {
  std::string model_name;
  std::string description;  // how the motion was made (generator and its options, or the source file)
  Eigen::VectorXd time;     // s, strictly increasing
  Eigen::MatrixXd q;        // 7·bodies × frames (one column per frame)
  Eigen::MatrixXd v;        // 6·bodies × frames
  Eigen::MatrixXd vdot;     // 6·bodies × frames
  std::vector<FrameStatus> status;
  Eigen::VectorXd max_residual_m;  // |Φ(q_k)|∞ per frame
  /// Joint angles of the delivered poses (rad, AngleIndex order), if computed.
  Eigen::MatrixXd angles;  // kJointAngleCount × frames, or empty
  std::vector<PointMass> loads;
  std::vector<FrameIssue> issues;

  int frames() const { return static_cast<int>(time.size()); }
  /// Resizes every per-frame member for `n` frames of `model`.
  void resize(const Model& model, int n);
  /// The loads at frame k as the core's point loads (F = m (g − a_P)).
  std::vector<PointLoad> pointLoads(const Model& model, int k) const;
  /// Number of frames with each status.
  int count(FrameStatus s) const;
  /// The motion of the given frames (increasing indices): per-frame members copied, issues
  /// of other frames dropped and the rest renumbered.
  Motion selectFrames(const std::vector<int>& frames) const;
};

/// Per-frame marker residuals of a landmark-driven motion (mm).
struct MarkerResiduals {
  std::vector<std::string> markers;
  Eigen::MatrixXd error_mm;       // markers × frames, NaN where the marker was missing
  Eigen::VectorXd rms_mm;         // per frame, over the markers present with a positive weight
  Eigen::VectorXd worst_mm;       // per frame
  std::vector<int> worst_marker;  // per frame, index into markers (−1: none)
};

}  // namespace girdle::motion
