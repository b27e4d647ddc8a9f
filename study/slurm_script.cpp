#include "study/slurm_script.hpp"

#include <sys/stat.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "study/study_plan.hpp"
#include "study/text_table.hpp"

namespace girdle::study {

namespace fs = std::filesystem;

namespace {

/// Single-quoted for sh: paths with spaces or $ survive.
std::string shellQuoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

SlurmScripts writeSlurmScripts(const std::string& run_dir, const SlurmOptions& o) {
  const nlohmann::json manifest = readManifest(run_dir);
  const int n = static_cast<int>(readSubjects(run_dir).size());
  if (o.subjects_per_task < 1) throw StudyError("--subjects-per-task must be at least 1");
  if (o.cpus_per_task < 1) throw StudyError("--cpus-per-task must be at least 1");
  if (o.max_array_size < 1) throw StudyError("--max-array-size must be at least 1");
  SlurmScripts s;
  s.subjects_per_task = std::max(o.subjects_per_task, (n + o.max_array_size - 1) / o.max_array_size);
  s.tasks = (n + s.subjects_per_task - 1) / s.subjects_per_task;
  const fs::path run = fs::absolute(run_dir).lexically_normal();
  const fs::path dir = run / "slurm";
  fs::create_directories(dir / "logs");
  std::string name = manifest.value("study", "");
  if (name.empty()) name = run.filename().string();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';

  std::string time_limit = o.time_limit;
  if (time_limit.empty()) {
    // Every subject of a task at its full timeout, shared among the task's workers, plus 5 min.
    const double per_worker = std::ceil(double(s.subjects_per_task) / o.cpus_per_task);
    time_limit =
        std::to_string(static_cast<long>(std::ceil(per_worker * manifest.value("timeout_s", 600.0) / 60.0)) + 5);
  }
  const auto header = [&](std::ostringstream& f, const std::string& job, const std::string& log) {
    f << "#!/bin/bash\n"
      << "# Written by `girdle study slurm` for the run folder " << run.string() << "\n"
      << "#SBATCH --job-name=" << job << "\n"
      << "#SBATCH --output=" << (dir / "logs" / log).string() << "\n";
    if (!o.partition.empty()) f << "#SBATCH --partition=" << o.partition << "\n";
    for (const auto& extra : o.sbatch_options) f << "#SBATCH " << extra << "\n";
  };
  std::ostringstream array, merge, submit;
  header(array, "girdle-" + name, "task-%a.out");
  array << "#SBATCH --array=0-" << s.tasks - 1 << "\n"
        << "#SBATCH --ntasks=1\n"
        << "#SBATCH --cpus-per-task=" << o.cpus_per_task << "\n"
        << "#SBATCH --time=" << time_limit << "\n"
        << "# " << n << " subjects, " << s.subjects_per_task << " per task (the last tasks may have one fewer)\n"
        << "set -u\n"
        << shellQuoted(o.girdle_exe) << " study run " << shellQuoted(run.string())
        << " --shard \"$SLURM_ARRAY_TASK_ID\" --shards " << s.tasks
        << " --workers \"${SLURM_CPUS_PER_TASK:-1}\" --progress none\n"
        << "rc=$?\n"
        << "# 4: the shard ran, some subjects failed or timed out (see status-shard-K.csv); the merge still runs.\n"
        << "if [ \"$rc\" -eq 4 ]; then exit 0; fi\n"
        << "exit \"$rc\"\n";
  header(merge, "girdle-" + name + "-merge", "merge.out");
  merge << "#SBATCH --ntasks=1\n"
        << "#SBATCH --cpus-per-task=1\n"
        << "#SBATCH --time=30\n"
        << "exec " << shellQuoted(o.girdle_exe) << " study merge " << shellQuoted(run.string()) << "\n";
  submit << "#!/bin/sh\n"
         << "# Submits the array and, after all its tasks succeed, the merge.\n"
         << "set -eu\n"
         << "dir=" << shellQuoted(dir.string()) << "\n"
         << "array=$(sbatch --parsable \"$dir/array.sbatch\")\n"
         << "array=${array%%;*}\n"
         << "merge=$(sbatch --parsable --dependency=afterok:\"$array\" \"$dir/merge.sbatch\")\n"
         << "merge=${merge%%;*}\n"
         << "echo \"array job $array (" << s.tasks << " tasks), merge job $merge\"\n";
  s.array_script = (dir / "array.sbatch").string();
  s.merge_script = (dir / "merge.sbatch").string();
  s.submit_script = (dir / "submit.sh").string();
  writeFileAtomically(s.array_script, array.str());
  writeFileAtomically(s.merge_script, merge.str());
  writeFileAtomically(s.submit_script, submit.str());
  for (const auto& p : {s.array_script, s.merge_script, s.submit_script}) chmod(p.c_str(), 0755);
  return s;
}

}  // namespace girdle::study
