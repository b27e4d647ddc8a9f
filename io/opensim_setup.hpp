// Reads the parts of an OpenSim tool setup file (XML) that decide a girdle job: an
// AnalyzeTool with a StaticOptimization or an InverseDynamics analysis, or an
// InverseDynamicsTool. The tool is the child of <OpenSimDocument> or, as in files older
// OpenSim versions wrote (arm26_Setup_InverseDynamics.xml of opensim-core's Analyze tests),
// the document's root itself; OpenSim reads both.
//
// Read: model_file and coordinates_file (resolved against the setup file's folder, as
// OpenSim does); the time range (AnalyzeTool initial_time/final_time, InverseDynamicsTool
// time_range); lowpass_cutoff_frequency_for_coordinates (≤ 0: no filtering, OpenSim's
// default −1); and for StaticOptimization, activation_exponent and use_muscle_physiology.
// Anything girdle would not honour is an error naming the element: external loads, a
// states file, speeds files, force-set (reserve) files, an AnalyzeTool without an active
// analysis the job runs (OpenSimJob), use_muscle_physiology false, an InverseDynamics
// analysis with use_model_force_set true (it would solve for the model's actuators).
// For inverse dynamics: results_directory and output_gen_force_file (InverseDynamicsTool) and
// whether forces_to_exclude names the muscles (girdle's inverse dynamics always leaves
// muscle forces out; the caller refuses a setup that keeps them).
#pragma once

#include <optional>
#include <string>

namespace girdle {

/// The job a setup is read for: an AnalyzeTool must have that analysis active.
enum class OpenSimJob { kStaticOptimization, kInverseDynamics };

struct OpenSimSetup {
  std::string tool;                                ///< "AnalyzeTool" or "InverseDynamicsTool"
  std::string name;                                ///< the tool's name attribute
  std::string model_file;                          ///< resolved path, or empty
  std::string coordinates_file;                    ///< resolved path, or empty
  std::optional<double> initial_time, final_time;  ///< s
  double lowpass_hz = -1.0;
  bool static_optimization = false;  ///< an active StaticOptimization analysis
  double activation_exponent = 2.0;  ///< StaticOptimization's p in Σ a^p
  bool inverse_dynamics = false;     ///< an InverseDynamicsTool, or an active InverseDynamics analysis
  bool excludes_muscles = false;     ///< muscle forces left out of the inverse dynamics
  std::string results_directory;     ///< resolved path, or empty
  std::string output_file;           ///< InverseDynamicsTool output_gen_force_file (a name), or empty
};

/// Throws std::runtime_error naming the file, element and what to do.
OpenSimSetup readOpenSimSetup(const std::string& path, OpenSimJob job = OpenSimJob::kStaticOptimization);

}  // namespace girdle
