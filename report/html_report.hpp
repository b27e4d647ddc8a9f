// The report of a solve: one self-contained HTML page (inline SVG and CSS, no network)
// assembled from the files `girdle solve` wrote in a folder. Its only script is the 3-D view
// (report/view_page.hpp), drawn from view.json when the folder has it.
//
// Needs summary.json, activations.csv, forces.csv, reactions_N.csv, reactions_BW.csv; uses
// reserves.csv, gh_stability.csv and emg_compare.json (from `girdle emg compare`) when present.
#pragma once

#include <filesystem>
#include <string>

namespace girdle::report {

/// The page's HTML. Throws ReportError (result_tables.hpp) naming the folder or file when the
/// folder or a needed file is missing or unreadable.
std::string buildReport(const std::filesystem::path& dir);

/// Writes dir/report.html through a temporary file in the same folder and a rename, so a
/// half-written report never sits under the final name. Returns the path written.
std::filesystem::path writeReport(const std::filesystem::path& dir);

}  // namespace girdle::report
