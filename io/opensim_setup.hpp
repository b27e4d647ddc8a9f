// Reads the parts of an OpenSim tool setup file (XML) that decide a girdle solve: an
// AnalyzeTool with a StaticOptimization analysis, or an InverseDynamicsTool.
//
// Read: model_file and coordinates_file (resolved against the setup file's folder, as
// OpenSim does); the time range (AnalyzeTool initial_time/final_time, InverseDynamicsTool
// time_range); lowpass_cutoff_frequency_for_coordinates (≤ 0: no filtering, OpenSim's
// default −1); and for StaticOptimization, activation_exponent and use_muscle_physiology.
// Anything girdle would not honour is an error naming the element: external loads, a
// states file, speeds files, force-set (reserve) files, an AnalyzeTool without an active
// StaticOptimization, use_muscle_physiology false.
#pragma once

#include <optional>
#include <string>

namespace girdle {

struct OpenSimSetup {
  std::string tool;              ///< "AnalyzeTool" or "InverseDynamicsTool"
  std::string name;              ///< the tool's name attribute
  std::string model_file;        ///< resolved path, or empty
  std::string coordinates_file;  ///< resolved path, or empty
  std::optional<double> initial_time, final_time;  ///< s
  double lowpass_hz = -1.0;
  bool static_optimization = false;                ///< an active StaticOptimization analysis
  double activation_exponent = 2.0;                ///< StaticOptimization's p in Σ a^p
};

/// Throws std::runtime_error naming the file, element and what to do.
OpenSimSetup readOpenSimSetup(const std::string& path);

}  // namespace girdle
