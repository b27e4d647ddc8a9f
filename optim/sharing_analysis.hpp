// The muscle-force-sharing analysis of a motion, end to end: model and motion in; the
// solution, muscle forces, joint reactions (N and % body weight), reserves and the summary
// out. `girdle solve` and the Python module both call this, so they cannot drift apart.
//
// Units: N, N·m, s; reactions are the wrench of each constraint on its body B (the child in
// the Quental model), global components, moment about the joint point (conventions.md §4).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "motion/motion.hpp"
#include "muscles/muscle_work.hpp"
#include "muscles/musculoskeletal_model.hpp"
#include "optim/infeasibility.hpp"
#include "optim/model_sharing_problem.hpp"
#include "optim/sharing_results.hpp"
#include "optim/sharing_solver.hpp"

namespace girdle {

/// The options of `girdle solve` (its flags name them).
struct AnalysisOptions {
  SharingMode mode = SharingMode::kGlobal;
  ObjectiveKind objective = ObjectiveKind::kEnergy;
  /// p of ActivationPower (Σ a^p) and StressPower; 2 for "activation2" and "stress2", and
  /// OpenSim's activation_exponent with --opensim-setup.
  double objective_exponent = 2.0;
  bool coupling = true;        ///< activation dynamics between frames
  bool stability = true;       ///< GH stability polygon and ST compression (false: neither)
  bool gh_stability = true;    ///< with `stability`: the GH stability rows
  bool st_compression = true;  ///< with `stability`: the ST compression rows
  bool reserves = true;
  double reserve_weight = ModelProblemOptions{}.reserve_weight;
  /// Solve lexicographically where the weighted problem stops at Ipopt's acceptable level
  /// with reserves in use (SolverOptions::refine_reserves).
  bool refine_reserves = SolverOptions{}.refine_reserves;
  /// The model's coordinate actuators (ModelProblemOptions::model_actuators).
  bool model_actuators = true;
  bool passive = true;  ///< the passive muscle force
  /// Quental et al. do not state the subject's mass; their Table 1 segment masses match
  /// 75–80 kg with common segment-mass ratios (reference/validation-data.md).
  double body_mass_kg = 77.5;
  /// Segments that carry no force (ModelProblemOptions::disabled_segments).
  std::vector<std::string> disabled_segments;
  /// A reverse prosthesis' GH stability cone instead of the anatomical polygon
  /// (ModelProblemOptions::reverse_stability; variants/apply_variant.hpp sets it).
  std::optional<ReverseGlenohumeralStability> reverse_stability;
  /// The glenoid frame in the scapula: version, inclination (ModelProblemOptions::glenoid).
  GlenoidFrameOptions glenoid;
  /// Progress reports of the solve (SolverOptions::progress); empty: none.
  std::function<void(const SolveProgress&)> progress;
  /// IpoptSettings::linear_solver: "auto" (SchurKktSolver where it applies, else MUMPS),
  /// "schur" or "mumps".
  std::string linear_solver = "auto";
};

/// "global", "per-frame"; throws std::invalid_argument.
SharingMode parseSharingMode(const std::string& name);

struct SharingAnalysis {
  AnalysisOptions options;
  Eigen::VectorXd time;                      ///< s, one per frame
  std::vector<std::string> segment_names;    ///< m
  std::vector<std::string> segment_muscles;  ///< m: the muscle each segment belongs to (the report groups by it)
  std::vector<std::string> reserve_names;    ///< r (empty without reserves)
  std::vector<std::string> joint_names;      ///< one per constraint of the model
  std::vector<std::string> joint_kinds;      ///< Constraint::kind() ("spherical", "weld", ...)
  SharingProblem problem;
  /// The glenoid frame in the scapula (with the stability constraints on).
  std::optional<ScapularGlenoidFrame> glenoid;
  SharingSolution solution;
  SharingSummary summary;
  MuscleForceSeries forces;                    ///< m × frames
  Eigen::MatrixXd musculotendon_length_m;      ///< l_MT, m × frames
  Eigen::MatrixXd musculotendon_velocity_m_s;  ///< v_MT (lengthening positive), m × frames
  /// Work of each segment's tendon force on the skeleton over the motion (muscle_work.hpp:
  /// P = −F_T v_MT, positive when shortening under load), J.
  std::vector<WorkSummary> work;
  Eigen::MatrixXd reserves;            ///< r × frames (N·m)
  Eigen::MatrixXd reaction_force_N;    ///< 3 per joint × frames
  Eigen::MatrixXd reaction_moment_Nm;  ///< 3 per joint × frames
  /// The same wrenches in the axes of each joint's body B (the joint's own frame in the
  /// Quental model, whose joints are defined on the body axes); global axes if B is ground.
  Eigen::MatrixXd reaction_force_B_N;    ///< 3 per joint × frames
  Eigen::MatrixXd reaction_moment_B_Nm;  ///< 3 per joint × frames
  double body_weight_N = 0.0;
  std::vector<int> failed_frames;  ///< not within tolerance, or Ipopt found no usable point
  /// Within tolerance (equations, bounds, inequalities, coupling) at an Ipopt point of the
  /// acceptable level only: usable results whose optimality is proven to Ipopt's acceptable
  /// tolerances, not to its tol. In a global solve every frame shares the NLP's status.
  std::vector<int> acceptable_frames;
  /// Why each frame Ipopt found infeasible has no solution (optim/infeasibility.hpp).
  std::vector<FrameInfeasibility> infeasibility;
  double seconds = 0.0;  ///< wall time of the analysis (build, solve, post-processing)

  int frames() const { return static_cast<int>(time.size()); }
  /// |reaction force| of joint k per frame (N).
  Eigen::VectorXd reactionMagnitude(int joint) const;
};

/// Builds the problem, solves it and post-processes it. Throws std::invalid_argument for a
/// bad option (naming it), std::runtime_error for a motion frame that is not assembled, and
/// SharingProblemError for problem data the builder rejects. A failed solve is not an
/// exception: see solution.status and failed_frames.
SharingAnalysis analyseSharing(const MusculoskeletalModel& model, const motion::Motion& motion,
                               const AnalysisOptions& options = {});

/// The summary as `girdle solve` writes it to summary.json (total_seconds = analysis.seconds).
nlohmann::json analysisSummary(const SharingAnalysis& analysis);

}  // namespace girdle
