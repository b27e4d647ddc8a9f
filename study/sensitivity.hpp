// `girdle study sensitivity`: an output of a merged study regressed on the sampled inputs
// (seed 002's analysis). The output is a scalar column of merged/subjects.csv, e.g.
// peak_reaction_N.GH, or a curve asked for at elevations, e.g. reactions_N.GH_f, which gives
// one regression per elevation (reactions_N.GH_f@30deg, @50deg, ...) — seed 002's Fig. 5.
// Only subjects with status ok enter. Writes RUN/sensitivity/OUTPUT.json, .csv, for an
// output at several elevations .svg (standardised coefficient against elevation, one line
// per input, with the 95 % interval as dashed lines), and OUTPUT.html: the report, one
// self-contained page with that plot and the table of R² and standardised coefficients.
#pragma once

#include <string>
#include <vector>

#include "study/regression.hpp"

namespace girdle::study {

struct SensitivityRow {
  std::string output;          ///< the column regressed
  double elevation_deg = 0.0;  ///< NaN for a scalar output
  Regression regression;
};

struct Sensitivity {
  std::vector<std::string> inputs;
  std::vector<SensitivityRow> rows;
  std::vector<std::string> files;  ///< written
};

/// inputs empty: the manifest's sampled inputs. Throws StudyError for an unknown output or
/// input, or too few ok subjects.
Sensitivity studySensitivity(const std::string& run_dir, const std::string& output, std::vector<std::string> inputs);

}  // namespace girdle::study
