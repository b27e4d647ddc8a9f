// A solve's result folder (io/result_files.hpp names its files): the per-frame tables, the
// muscle work, a variant's path comparison and impingement, summary.json, the 3-D view's
// geometry and report.html. `girdle solve` and Python's solve(out=...) write it with this.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pipeline/solve_request.hpp"

namespace girdle::pipeline {

struct ResultFolderOptions {
  bool report = true;         ///< view.json and report.html
  bool variant_paths = true;  ///< with a variant, variant_paths.csv (the base model along the same motion)
  /// Only these tables (result_files::tables()) and muscle_work.csv if named "muscle_work",
  /// besides summary.json; no report then (it shows every table). Empty: every file.
  std::vector<std::string> tables;

  bool writes(const std::string& table) const;
};

/// Throws std::invalid_argument for a name that is neither a table nor "muscle_work",
/// naming it and the nearest.
void checkTableNames(const std::vector<std::string>& names);

struct WrittenResults {
  nlohmann::json summary;   ///< as written to summary.json
  std::string report_path;  ///< empty if no report was written
  /// Remarks for the user (a table written as CSV only, a report that could not be written).
  std::vector<std::string> notes;
};

/// Refuses to write into a folder whose summary.json records another run (unless `force`): a
/// default output folder is shared by every solve of the same motion and model, and a
/// forgotten --out must not silently replace a different analysis. A folder without that
/// record (an older girdle, or unreadable) cannot be told apart and is written.
void requireSameRunOrForce(const std::filesystem::path& dir, const nlohmann::json& run, bool force);

/// Writes the result folder `dir` (which must exist). Failing to write the report does not
/// undo the solve: it is a note, and the other files stand.
WrittenResults writeResultFolder(const std::filesystem::path& dir, const SolveRun& run,
                                 const ResultFolderOptions& options = {});

}  // namespace girdle::pipeline
