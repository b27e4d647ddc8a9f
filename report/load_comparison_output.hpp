// The files of a load comparison (report/load_comparison.hpp), as `girdle compare loads`
// writes them:
//
//   load_comparison.json  inputs, time offset (and how it was found), frame counts, metrics of
//                         the resultant, components and elevation bands; non-finite numbers
//                         are null.
//   load_comparison.csv   one row per predicted frame: time, measured_time, elevation, measured
//                         and predicted resultant and components (N; nan where there is none),
//                         status (compared, not_solved, non_finite, outside_measured,
//                         measured_gap).
//   load_comparison.html  a self-contained page (inline SVG, no scripts): the figures, and the
//                         measured and predicted resultant against time and against humeral
//                         elevation.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "report/load_comparison.hpp"

namespace girdle::report {

/// What was compared, for the record.
struct LoadComparisonInputs {
  std::string joint;
  std::string result_dir;
  std::string measured_file;
  std::string measured_format;  ///< "orthoload" or "csv"
  bool measured_resultant_computed = false;
  std::vector<int> measured_skipped_lines;  ///< gap rows the reader skipped
  std::string components_source;            ///< empty: the prediction has no components
  std::string offset_method;                ///< "default" (0), "given" or "auto"
  std::optional<TimeOffsetSearch> search;   ///< with "auto"
  double min_overlap_fraction = 0.5;
};

nlohmann::json loadComparisonJson(const LoadComparison& c, const LoadComparisonInputs& in, const PredictedLoad& p,
                                  const LoadSeries& measured);
std::string loadComparisonCsv(const LoadComparison& c, const PredictedLoad& p);
std::string loadComparisonHtml(const LoadComparison& c, const LoadComparisonInputs& in, const PredictedLoad& p,
                               const LoadSeries& measured);

}  // namespace girdle::report
