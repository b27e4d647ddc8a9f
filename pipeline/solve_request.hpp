// A whole solve as one request: which model, which motion, which variant, which options.
// `girdle solve` fills it from its flags and the Python module from its keyword arguments;
// both then call the same three steps, so that the policy below exists once:
//
//   SolveRequest r = resolveRequest(given);   // setup file, defaults, option checks (cheap)
//   PreparedSolve p = prepareSolve(r);        // variant model, motion, frames kept, options
//   SolveRun run = solvePrepared(std::move(p)); // the NLP and its post-processing
//
// and pipeline/result_folder.hpp writes a result folder of the run. The policy:
// - an OpenSim AnalyzeTool/InverseDynamicsTool setup file gives the model, the coordinates
//   file, the time range, the low-pass cut-off and (static optimisation) the activation
//   exponent; explicit options win;
// - an .osim model is solved as OpenSim's static optimisation: frames independent, no
//   stability rows, no girdle reserves (its CoordinateActuators take part), no passive force;
// - a variant's keys edit the model file; rhythm_scale and hand_load_kg go into the built-in
//   abduction, hand_load_kg onto a motion read from a file;
// - frames whose pose is not assembled, and frames outside --time-range, are left out and
//   named; the rest is solved.
#pragma once

#include <array>
#include <chrono>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "io/opensim_setup.hpp"
#include "motion/abduction.hpp"
#include "motion/motion.hpp"
#include "optim/sharing_analysis.hpp"
#include "variants/apply_variant.hpp"
#include "variants/variant_spec.hpp"

namespace girdle::pipeline {

struct SolveRequest {
  /// A built-in model name or a model file (.yaml, or .osim for an OpenSim model); empty: the
  /// setup file's model, else quental2012.
  std::string model;
  /// The model itself (Python's Model object), used instead of loading `model`; no variant then.
  std::shared_ptr<const MusculoskeletalModel> loaded_model;
  /// A built-in motion (abduction, shrug), a motion file, or (.osim models) an OpenSim
  /// coordinates file; empty: the setup file's coordinates, else abduction.
  std::string motion;
  /// The motion itself (Python's Motion object), used instead of making `motion`.
  std::optional<motion::Motion> loaded_motion;
  /// Rhythm of the built-in abduction (ludewig2009, degroot2001); empty: the default.
  std::string rhythm;
  /// A YAML variant file, then KEY=VALUE assignments in order (a later key overrides).
  std::string variant_file;
  std::vector<std::string> variant_assignments;
  /// An OpenSim AnalyzeTool or InverseDynamicsTool setup XML (needs an .osim model).
  std::string opensim_setup;
  std::optional<double> lowpass_hz;                 ///< .osim models only
  std::optional<std::array<double, 2>> time_range;  ///< first and last time solved (s)
  /// Everything else `girdle solve` takes (mode, objective, stability, reserves, ...).
  AnalysisOptions analysis;
  bool objective_given = false;  ///< `analysis.objective` was chosen (a setup file's does not override it)
  bool body_mass_given = false;  ///< `analysis.body_mass_kg` was given (an .osim model has none of its own)
};

struct DroppedFrame {
  int frame;  ///< in the motion as made or read
  double time;
  bool outside_time_range;
  std::string message;  ///< why it was left out (empty for frames outside the time range)
};

struct PreparedSolve {
  SolveRequest request;  ///< resolved: model and motion named, setup file applied
  std::optional<OpenSimSetup> setup;
  bool osim = false;  ///< an OpenSim model, solved as OpenSim's static optimisation
  variants::VariantSpec spec;
  variants::VariantModel variant;  ///< `variant.model` is the model solved
  motion::AbductionOptions abduction{};
  motion::Motion motion{};  ///< the frames to solve
  std::vector<DroppedFrame> dropped{};
  AnalysisOptions options{};  ///< as solved
  /// % body weight has a meaning: a girdle model, a variant's mass or a given mass (an OpenSim
  /// arm model names none, and a default mass would be an invented number).
  bool body_mass_known = true;
  std::vector<std::string> notes{};  ///< remarks for the user, in order
  std::chrono::steady_clock::time_point started;
};

struct SolveRun {
  PreparedSolve prepared;
  SharingAnalysis analysis;
};

/// The request with the setup file's model and motion filled in, the defaults applied, and
/// every option checked that can be checked without loading anything (std::invalid_argument,
/// ModelError or MotionError naming the option or input).
SolveRequest resolveRequest(const SolveRequest& given);

/// The variant spec of a resolved request (its file's keys, then the assignments).
variants::VariantSpec variantSpec(const SolveRequest& request);

/// What a result folder was a solve of (summary.json's "run").
nlohmann::json runRecord(const SolveRequest& resolved, const variants::VariantSpec& spec);

/// The model, motion and options of a resolved request, with the frames that cannot be solved
/// left out (MotionError if none is left).
PreparedSolve prepareSolve(const SolveRequest& resolved);

/// The requested motion on `skeleton` (the variant's, or the base model's for the comparison
/// of variant_paths.csv), before frames are left out.
motion::Motion requestedMotion(const PreparedSolve& prepared, const Model& skeleton);

/// Solves the prepared problem (prepared.options.progress reports progress).
SolveRun solvePrepared(PreparedSolve prepared);

/// The three steps at once.
SolveRun solve(const SolveRequest& request);

/// summary.json of a run: analysisSummary with the run record, the variant, the frames left
/// out, the time range and the total time since the request was prepared.
nlohmann::json runSummary(const SolveRun& run);

}  // namespace girdle::pipeline
