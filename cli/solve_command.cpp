// `girdle solve`: the muscle-force-sharing analysis of a motion, end to end — model and
// motion in; activations, forces, joint reactions and a JSON summary out.
#include <array>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/new_folder_guard.hpp"
#include "cli/option_checks.hpp"
#include "cli/progress_reporter.hpp"
#include "cli/solve_console.hpp"
#include "io/output_file.hpp"
#include "pipeline/builtin_motions.hpp"
#include "pipeline/nearest_name.hpp"
#include "pipeline/result_folder.hpp"
#include "pipeline/solve_request.hpp"
#include "variants/variant_spec.hpp"

namespace girdle::cli {

namespace {

struct SolveOptions {
  std::string model = "quental2012";
  std::string motion = "abduction";
  std::string rhythm = "ludewig2009";
  std::string out;  // default: results/<motion>-<model> (runSolve)
  bool force = false;
  std::string mode = "global";
  std::string linear_solver = "auto";
  std::string objective = "energy";
  bool no_coupling = false;
  bool no_stability = false, no_gh_stability = false, no_st_compression = false;
  bool no_reserves = false;
  bool weighted_reserves = false;
  bool no_passive = false;
  double reserve_weight = AnalysisOptions{}.reserve_weight;
  double body_mass_kg = AnalysisOptions{}.body_mass_kg;
  double glenoid_version_deg = GlenoidFrameOptions{}.version_deg;
  double glenoid_inclination_deg = GlenoidFrameOptions{}.inclination_deg;
  std::vector<std::string> disable;
  std::string variant_file;
  std::vector<std::string> set;
  bool no_variant_paths = false;
  std::vector<std::string> tables;
  bool json = false;
  bool quiet = false;
  bool no_report = false;
  std::string progress = "auto";
  std::string opensim_setup;
  double lowpass_hz = -1.0;
  std::vector<double> time_range;
  bool model_given = false, motion_given = false, objective_given = false, lowpass_given = false, rhythm_given = false,
       body_mass_given = false;
};

/// The folder's name part of a model or motion: a built-in name, or a file's name without
/// its extension.
std::string runName(const std::string& spec) { return std::filesystem::path(spec).stem().string(); }

/// A --help text's list, one "name  what it is" line each, indented under CLI11's option column.
std::string choiceLines(const std::vector<std::pair<std::string, std::string>>& choices) {
  std::size_t width = 0;
  for (const auto& [name, text] : choices) width = std::max(width, name.size());
  std::string out;
  for (const auto& [name, text] : choices) out += "\n  " + name + std::string(width - name.size() + 2, ' ') + text;
  return out;
}

pipeline::SolveRequest requestOf(const SolveOptions& o) {
  pipeline::SolveRequest r;
  if (o.model_given) r.model = o.model;
  if (o.motion_given) r.motion = o.motion;
  if (o.rhythm_given) r.rhythm = o.rhythm;
  r.variant_file = o.variant_file;
  r.variant_assignments = o.set;
  r.opensim_setup = o.opensim_setup;
  if (o.lowpass_given) r.lowpass_hz = o.lowpass_hz;
  if (!o.time_range.empty()) r.time_range = std::array<double, 2>{o.time_range[0], o.time_range[1]};
  AnalysisOptions& a = r.analysis;
  a.mode = parseSharingMode(o.mode);
  a.linear_solver = o.linear_solver;
  a.objective = parseObjectiveKind(o.objective);
  a.coupling = !o.no_coupling;
  a.stability = !o.no_stability;
  a.gh_stability = !o.no_gh_stability;
  a.st_compression = !o.no_st_compression;
  a.reserves = !o.no_reserves;
  a.reserve_weight = o.reserve_weight;
  a.refine_reserves = !o.weighted_reserves;
  a.passive = !o.no_passive;
  a.body_mass_kg = o.body_mass_kg;
  a.glenoid.version_deg = o.glenoid_version_deg;
  a.glenoid.inclination_deg = o.glenoid_inclination_deg;
  a.disabled_segments = o.disable;
  r.objective_given = o.objective_given;
  r.body_mass_given = o.body_mass_given;
  return r;
}

int runSolve(const SolveOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  pipeline::checkTableNames(o.tables);
  const pipeline::SolveRequest request = pipeline::resolveRequest(requestOf(o));
  const variants::VariantSpec spec = pipeline::variantSpec(request);
  const std::filesystem::path dir(o.out.empty() ? "results/" + runName(request.motion) + "-" + runName(request.model)
                                                : o.out);
  NewFolderGuard new_folder(dir);  // the default folder (runSelected guards a given --out): gone if the solve fails
  requireWritableFolder(dir);
  pipeline::requireSameRunOrForce(dir, pipeline::runRecord(request, spec), o.force);
  ProgressReporter reporter(o.quiet && o.progress == "auto" ? "none" : o.progress);
  const bool quiet_text = o.quiet || o.json;  // plain-text remarks on stderr are off
  pipeline::PreparedSolve prepared = pipeline::prepareSolve(request);
  for (const std::string& note : prepared.notes) reporter.note(note, quiet_text);
  if (reporter.jsonl())
    reporter.start(prepared.motion.frames(), o.mode);
  else if (!quiet_text)
    std::cerr << "solving " << prepared.motion.frames() << " frames (" << o.mode << ") ...\n";
  prepared.options.progress = reporter.callback();
  const pipeline::SolveRun run = pipeline::solvePrepared(std::move(prepared));
  reporter.endLine();  // before the results are printed
  new_folder.keep();
  const pipeline::WrittenResults written =
      pipeline::writeResultFolder(dir, run, {!o.no_report, !o.no_variant_paths, o.tables});
  for (const std::string& note : written.notes) reporter.note(note, false);
  if (o.json)
    std::cout << written.summary.dump(2) << "\n";
  else if (!o.quiet)
    printSolveResults(std::cout, run, written, dir.string());
  // 0: a result on every frame (optimal, or within tolerance at Ipopt's acceptable level;
  // summary.json's status says which); 3: some frame failed.
  const SharingAnalysis& a = run.analysis;
  const int exit_code = a.failed_frames.empty() ? 0 : 3;
  reporter.finish(written.summary["status"].get<std::string>(), a.frames(), static_cast<int>(a.failed_frames.size()),
                  static_cast<int>(a.acceptable_frames.size()),
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), exit_code);
  return exit_code;
}

}  // namespace

void addSolveCommands(CLI::App& app) {
  auto o = std::make_shared<SolveOptions>();
  CLI::App* solve = app.add_subcommand("solve", "muscle forces, activations and joint reactions along a motion");
  solve->add_option("--model", o->model, "model file or built-in model (default quental2012)")
      ->each([o](const std::string&) { o->model_given = true; });
  solve
      ->add_option("--motion", o->motion,
                   "a built-in motion (" + pipeline::joinNames(pipeline::solvableBuiltinMotions()) +
                       ", default abduction) or a motion file from "
                       "`girdle motion`; with an .osim model, an OpenSim coordinates file (.mot/.sto)")
      ->each([o](const std::string&) { o->motion_given = true; });
  solve
      ->add_option("--rhythm", o->rhythm,
                   "shoulder rhythm of the built-in abduction: ludewig2009 (default, bone pins) or degroot2001")
      ->each([o](const std::string&) { o->rhythm_given = true; });
  solve->add_option("--out", o->out,
                    "output folder (default results/MOTION-MODEL, e.g. results/abduction-quental2012; a folder "
                    "holding another model's or motion's solve is refused without --force)");
  solve->add_flag("--force,--overwrite", o->force, "write into --out even if it holds another run's solve");
  solve->add_option("--mode", o->mode, "global (one NLP, default) or per-frame")
      ->check(CLI::IsMember({"global", "per-frame"}));
  solve
      ->add_option("--linear-solver", o->linear_solver,
                   "Ipopt's KKT solver: auto (the structured band solver where it applies, else MUMPS; default), "
                   "schur or mumps")
      ->check(CLI::IsMember({"auto", "schur", "mumps"}));
  std::vector<std::pair<std::string, std::string>> objectives;
  for (const ObjectiveChoice& c : objectiveChoices()) objectives.emplace_back(c.name, c.summary);
  std::vector<std::string> objective_names;
  for (const auto& [name, text] : objectives) objective_names.push_back(name);
  solve->add_option("--objective", o->objective, "what the solve minimises, one of:" + choiceLines(objectives))
      ->check(CLI::IsMember(objective_names))
      ->each([o](const std::string&) { o->objective_given = true; });
  solve->add_option("--opensim-setup", o->opensim_setup,
                    "an OpenSim AnalyzeTool (StaticOptimization) or InverseDynamicsTool setup XML: model, coordinates, "
                    "time range, low-pass cut-off and activation exponent (explicit options win)");
  solve
      ->add_option("--lowpass-hz", o->lowpass_hz,
                   ".osim models: OpenSim's low-pass of the coordinates (Hz; <= 0 none, the default)")
      ->each([o](const std::string&) { o->lowpass_given = true; });
  solve
      ->add_option("--time-range", o->time_range,
                   "first and last time (s) of the frames to solve (.osim models: OpenSim's frame rule)")
      ->expected(2);
  solve->add_flag("--no-coupling", o->no_coupling, "no activation-dynamics bounds between frames");
  solve->add_flag("--no-stability", o->no_stability, "drop the GH stability and ST compression constraints");
  solve->add_flag("--no-gh-stability", o->no_gh_stability, "drop the GH stability constraints only");
  solve->add_flag("--no-st-compression", o->no_st_compression, "drop the ST compression constraints only");
  solve->add_flag("--no-reserves", o->no_reserves, "no reserve moments (an unbalanced frame then fails)");
  solve->add_option("--reserve-weight", o->reserve_weight, "cost of a reserve, J per (N m)^2 (default 1e8)")
      ->check(positiveNumber());
  solve->add_flag("--weighted-reserves", o->weighted_reserves,
                  "keep the weighted solve where it stops at Ipopt's acceptable level with reserves in use "
                  "(default: solved again lexicographically, reserves least first; docs/sharing-problem.md)");
  solve->add_flag("--no-passive", o->no_passive,
                  "leave out the passive muscle force (as OpenSim's static optimisation)");
  solve
      ->add_option("--body-mass-kg", o->body_mass_kg,
                   "subject mass for % body weight (default 77.5, the Quental 2012 subject; an .osim model has no "
                   "default, and without this option its reactions are in N only)")
      ->check(positiveNumber())
      ->each([o](const std::string&) { o->body_mass_given = true; });
  solve
      ->add_option("--glenoid-version-deg", o->glenoid_version_deg,
                   "glenoid version in the scapula, deg, > 0 retroversion (default 1.23, Churchill et al. 2001; "
                   "docs/sharing-problem.md section 4)")
      ->check(CLI::Range(-89.0, 89.0));
  solve
      ->add_option("--glenoid-inclination-deg", o->glenoid_inclination_deg,
                   "glenoid inclination in the scapula, deg, > 0 superior tilt (default 4.2, Churchill et al. 2001)")
      ->check(CLI::Range(-89.0, 89.0));
  solve->add_option("--disable", o->disable, "muscle segments that carry no force, e.g. SUPR,INFR (as if removed)")
      ->delimiter(',');
  solve->add_option("--variant", o->variant_file, "YAML variant file (KEY: VALUE, comments allowed; docs/variants.md)");
  solve->add_option("--set", o->set,
                    "a variant key, KEY=VALUE (repeatable, after --variant's keys; docs/variants.md), e.g. "
                    "rsa=grammont; keys:" +
                        choiceLines(variants::variantKeyHelp()));
  solve->add_flag("--no-variant-paths", o->no_variant_paths,
                  "with a variant, skip variant_paths.csv (the base model's path lengths along the same motion)");
  solve
      ->add_option("--tables", o->tables,
                   "write only these result tables besides summary.json, e.g. forces,reactions_N (and muscle_work "
                   "for muscle_work.csv; no report then); default: every file")
      ->delimiter(',');
  solve->add_flag("--json", o->json, "print the summary as JSON");
  solve->add_flag("--quiet", o->quiet, "print nothing but errors");
  solve->add_flag("--no-report", o->no_report, "do not write report.html (`girdle report DIR` writes it later)");
  solve
      ->add_option("--progress", o->progress,
                   "auto (a line on a terminal, default), jsonl (JSON lines on stderr) or none")
      ->check(CLI::IsMember({"auto", "jsonl", "none"}));
  registerAction(solve, [o] { return runSolve(*o); });
}

}  // namespace girdle::cli
