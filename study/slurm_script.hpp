// `girdle study slurm`: the same run folder as a Slurm job array. Writes RUN/slurm/
//   array.sbatch  one array task per shard of subjects (`girdle study run --shard K`)
//   merge.sbatch  `girdle study merge`, submitted with --dependency=afterok on the array
//   submit.sh     submits both (sbatch --parsable) and prints the job ids
// Slurm's default MaxArraySize is 1001 (task ids 0..1000): the shard size grows until the
// array fits. An array task whose subjects failed still exits 0 (the failures are in the
// status table and the merge reports them); only a failure of the run itself fails the task.
#pragma once

#include <string>
#include <vector>

namespace girdle::study {

struct SlurmOptions {
  std::string girdle_exe;  ///< absolute path of the girdle binary on the cluster
  int subjects_per_task = 10;
  int cpus_per_task = 1;                    ///< the workers of each task
  int max_array_size = 1001;                ///< the cluster's MaxArraySize
  std::string partition;                    ///< empty: the cluster's default
  std::string time_limit;                   ///< per task, Slurm syntax; empty: from the subject timeout
  std::vector<std::string> sbatch_options;  ///< more #SBATCH lines, e.g. "--account=abc"
};

struct SlurmScripts {
  int tasks = 0, subjects_per_task = 0;
  std::string array_script, merge_script, submit_script;
};

SlurmScripts writeSlurmScripts(const std::string& run_dir, const SlurmOptions& options);

}  // namespace girdle::study
