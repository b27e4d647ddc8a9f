// `girdle study merge`: the results of a run folder as two tables in RUN/merged/ —
//   subjects.csv  one row per subject: its settings, status, message and scalar outputs
//                 (subject_result.hpp lists them; empty where a subject has none)
//   curves.csv    one row per subject and frame: time, humeral elevation, the study's curves
//   status.csv    status, seconds and exit code of each subject (missing if never solved)
// subjects.csv and curves.csv hold no timings, so a resumed run merges to the same bytes as an
// uninterrupted one.
#pragma once

#include <string>

namespace girdle::study {

struct MergeCounts {
  int subjects = 0, ok = 0, acceptable = 0, infeasible = 0, failed = 0, timeout = 0, missing = 0;
};

MergeCounts mergeStudy(const std::string& run_dir);

}  // namespace girdle::study
