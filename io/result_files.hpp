// The files of a solve's result folder, named once: the writer (pipeline/result_folder.cpp)
// and every reader of a result folder (report/, study/, emg/, the `view` and `emg` commands)
// take the names from here. A table is written twice, as NAME.sto (OpenSim) and NAME.csv.
// tests/test_result_folder.cpp checks that a solve writes only files listed in resultFiles()
// (docs/contributing.md, "Add an output file").
#pragma once

#include <string>
#include <vector>

namespace girdle::result_files {

// Tables, one per quantity, a row per frame (.sto and .csv).
inline constexpr const char* kActivations = "activations";
inline constexpr const char* kForces = "forces";
inline constexpr const char* kForcesActive = "forces_active";
inline constexpr const char* kForcesPassive = "forces_passive";
inline constexpr const char* kFrames = "frames";
inline constexpr const char* kMuscleLengths = "muscle_lengths";
inline constexpr const char* kMuscleVelocities = "muscle_velocities";
inline constexpr const char* kMomentArms = "moment_arms";
inline constexpr const char* kIsbAngles = "isb_angles";
inline constexpr const char* kReserves = "reserves";
inline constexpr const char* kReserveControls = "reserve_controls";
inline constexpr const char* kReactionsN = "reactions_N";
inline constexpr const char* kReactionsBW = "reactions_BW";
inline constexpr const char* kReactionsBodyFrame = "reactions_body_frame";
inline constexpr const char* kGhStability = "gh_stability";

// Single files.
inline constexpr const char* kMuscleWork = "muscle_work.csv";
inline constexpr const char* kVariantPaths = "variant_paths.csv";
inline constexpr const char* kImpingement = "impingement.csv";
inline constexpr const char* kSummary = "summary.json";
inline constexpr const char* kView = "view.json";
inline constexpr const char* kReport = "report.html";
inline constexpr const char* kEmgCompare = "emg_compare.json";  ///< written by `girdle emg compare`

/// The tables, in the order a solve writes them.
inline const std::vector<const char*>& tables() {
  static const std::vector<const char*> t = {
      kActivations,     kForces,           kForcesActive, kForcesPassive,      kFrames,
      kMuscleLengths,   kMuscleVelocities, kMomentArms,   kIsbAngles,          kReserves,
      kReserveControls, kReactionsN,       kReactionsBW,  kReactionsBodyFrame, kGhStability};
  return t;
}

/// `name`.csv of a table.
inline std::string csv(const char* table) { return std::string(table) + ".csv"; }

struct ResultFile {
  std::string name;  ///< a file name; a table gives two, NAME.sto and NAME.csv
  bool table;
};
/// Every file a result folder can hold.
inline const std::vector<ResultFile>& resultFiles() {
  static const std::vector<ResultFile> files = [] {
    std::vector<ResultFile> f;
    for (const char* t : tables()) f.push_back({t, true});
    for (const char* n : {kMuscleWork, kVariantPaths, kImpingement, kSummary, kView, kReport, kEmgCompare})
      f.push_back({n, false});
    return f;
  }();
  return files;
}

}  // namespace girdle::result_files
