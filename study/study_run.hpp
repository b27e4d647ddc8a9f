// `girdle study run`: solves the subjects of a run folder with N worker processes, each a
// `girdle solve` of the subject's model, motion and settings into RUN/work/, reduced to
// RUN/results/ID.json (written as .partial, renamed when complete) and then deleted.
//
// Resuming: a subject whose result says ok or infeasible is done and skipped (both are
// deterministic answers); a missing, failed or timed-out subject is solved again. So a run
// that was killed midway finishes with exactly the results an uninterrupted run has.
//
// Sharding (Slurm array tasks): --shard K --shards N takes the K-th of N contiguous blocks of
// the subject table.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "study/study_plan.hpp"

namespace girdle::study {

struct RunOptions {
  int workers = 1;
  int shard = 0, shards = 1;
  std::string girdle_exe;         ///< the `girdle` binary the workers run
  double timeout_s = 0.0;         ///< per subject; 0: the manifest's
  std::string progress = "auto";  ///< auto (a line on a terminal, lines every few s otherwise), none
};

struct RunCounts {
  int subjects = 0;  ///< in this shard
  int skipped = 0;   ///< already done
  int ok = 0, acceptable = 0, infeasible = 0, failed = 0, timeout = 0;
};

/// Indices [first, last) of shard `k` of `shards` over n subjects (contiguous, sizes differ by at most 1).
std::pair<int, int> shardRange(int n, int k, int shards);

/// The settings as arguments of `girdle solve`: "--KEY" settings as options (a value "true"
/// makes a flag, "false" leaves it out), every other key as --set KEY=VALUE.
std::vector<std::string> solveArguments(const std::vector<Setting>& settings);

/// Solves the missing or failed subjects; writes status.csv (status-shard-K.csv in shard mode).
RunCounts runStudy(const std::string& run_dir, const RunOptions& options, std::ostream& log);

}  // namespace girdle::study
