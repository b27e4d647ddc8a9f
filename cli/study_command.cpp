// `girdle study plan | run | merge | slurm | sensitivity`: virtual populations and what-if
// studies (docs/studies.md). The work is in study/; this file maps options onto it.
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "study/sensitivity.hpp"
#include "study/slurm_script.hpp"
#include "study/study_merge.hpp"
#include "study/study_plan.hpp"
#include "study/study_run.hpp"

namespace girdle::cli {

namespace {

/// This binary, for the worker processes and the Slurm scripts.
std::string selfExecutable() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the girdle executable (/proc/self/exe): " + ec.message());
  return p.string();
}

struct PlanOptions {
  std::string study, out;
};
struct RunOptionsCli {
  std::string run;
  int workers = 1, shard = 0, shards = 1;
  double timeout_s = 0.0;
  std::string progress = "auto";
};
struct SlurmOptionsCli {
  std::string run;
  study::SlurmOptions o;
};
struct SensitivityOptions {
  std::string run, output = "reactions_N.GH_f";
  std::vector<std::string> inputs;
};

}  // namespace

void addStudyCommands(CLI::App& app) {
  CLI::App* study = app.add_subcommand("study", "virtual populations and what-if studies (docs/studies.md)");
  study->require_subcommand(1);

  auto plan = std::make_shared<PlanOptions>();
  CLI::App* p = study->add_subcommand("plan", "turn a study file into a run folder: subject table and manifest");
  p->add_option("STUDY", plan->study, "study file (YAML)")->required();
  p->add_option("-o,--out", plan->out, "run folder to create")->required();
  registerAction(p, [plan] {
    const study::StudySpec spec = study::readStudyFile(plan->study);
    study::writePlan(spec, plan->out, GIRDLE_VERSION);
    const auto subjects = study::readSubjects(plan->out);
    std::cout << "planned " << subjects.size() << " subjects in " << plan->out << " (subjects.csv, manifest.json)\n";
    return 0;
  });

  auto run = std::make_shared<RunOptionsCli>();
  CLI::App* r = study->add_subcommand("run", "solve the missing or failed subjects of a run folder");
  r->add_option("RUN", run->run, "run folder from `girdle study plan`")->required();
  r->add_option("--workers", run->workers, "worker processes (default 1)");
  r->add_option("--timeout-s", run->timeout_s, "per-subject timeout (default: the study file's timeout_s)");
  r->add_option("--shard", run->shard, "this shard, 0..shards-1 (a Slurm array task)");
  r->add_option("--shards", run->shards, "number of shards (default 1: all subjects)");
  r->add_option("--progress", run->progress, "auto (default) or none");
  registerAction(r, [run] {
    study::RunOptions o;
    o.workers = run->workers;
    o.shard = run->shard;
    o.shards = run->shards;
    o.timeout_s = run->timeout_s;
    o.progress = run->progress;
    o.girdle_exe = selfExecutable();
    const study::RunCounts c = study::runStudy(run->run, o, std::cerr);
    // 4: the run went through, but some subjects failed or timed out (status.csv says which).
    return c.failed + c.timeout > 0 ? 4 : 0;
  });

  auto merge = std::make_shared<std::string>();
  CLI::App* m = study->add_subcommand("merge", "one table of per-subject outputs and one of all curves (RUN/merged/)");
  m->add_option("RUN", *merge, "run folder")->required();
  registerAction(m, [merge] {
    const study::MergeCounts c = study::mergeStudy(*merge);
    std::cout << "merged " << c.subjects << " subjects: ok " << c.ok << ", acceptable " << c.acceptable
              << ", infeasible " << c.infeasible << ", failed " << c.failed << ", timeout " << c.timeout << ", missing "
              << c.missing << " -> " << (std::filesystem::path(*merge) / "merged").string() << "\n";
    return 0;
  });

  auto slurm = std::make_shared<SlurmOptionsCli>();
  CLI::App* s =
      study->add_subcommand("slurm", "write the sbatch scripts of a job array and its merge job (RUN/slurm/)");
  s->add_option("RUN", slurm->run, "run folder")->required();
  s->add_option("--subjects-per-task", slurm->o.subjects_per_task, "subjects per array task (default 10)");
  s->add_option("--cpus-per-task", slurm->o.cpus_per_task, "workers per array task (default 1)");
  s->add_option("--max-array-size", slurm->o.max_array_size, "the cluster's MaxArraySize (default 1001)");
  s->add_option("--partition", slurm->o.partition, "Slurm partition (default: the cluster's)");
  s->add_option("--time", slurm->o.time_limit, "time limit per array task (default: from the subject timeout)");
  s->add_option("--sbatch", slurm->o.sbatch_options, "more #SBATCH lines, e.g. --sbatch=--account=abc");
  s->add_option("--girdle", slurm->o.girdle_exe, "girdle binary on the cluster (default: this one)");
  registerAction(s, [slurm] {
    if (slurm->o.girdle_exe.empty()) slurm->o.girdle_exe = selfExecutable();
    const study::SlurmScripts w = study::writeSlurmScripts(slurm->run, slurm->o);
    std::cout << "array of " << w.tasks << " tasks (" << w.subjects_per_task << " subjects each) and a merge job:\n  "
              << w.array_script << "\n  " << w.merge_script << "\nsubmit with\n  " << w.submit_script << "\n";
    return 0;
  });

  auto sens = std::make_shared<SensitivityOptions>();
  CLI::App* se =
      study->add_subcommand("sensitivity", "regress an output on the sampled inputs (standardised coefficients, R²)");
  se->add_option("RUN", sens->run, "merged run folder")->required();
  se->add_option("--output", sens->output,
                 "a column of merged/subjects.csv, or a curve asked at elevations (default reactions_N.GH_f)");
  se->add_option("--inputs", sens->inputs, "inputs to regress on (default: the sampled ones)")->delimiter(',');
  registerAction(se, [sens] {
    const study::Sensitivity res = study::studySensitivity(sens->run, sens->output, sens->inputs);
    std::cout << "sensitivity of " << sens->output << " (standardised coefficients; R²):\n";
    std::printf("  %-24s", "column");
    for (const auto& k : res.inputs) std::printf(" %14s", k.c_str());
    std::printf(" %7s %5s\n", "R2", "n");
    for (const auto& row : res.rows) {
      std::printf("  %-24s", row.output.c_str());
      for (double b : row.regression.standardised) std::printf(" %14.3f", b);
      std::printf(" %7.3f %5d\n", row.regression.r2, row.regression.n);
    }
    for (const auto& f : res.files) std::cout << "written " << f << "\n";
    return 0;
  });
}

}  // namespace girdle::cli
