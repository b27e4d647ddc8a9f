// `girdle solve`: the muscle-force-sharing analysis of a motion, end to end — model and
// motion in; activations, forces, joint reactions and a JSON summary out.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/option_checks.hpp"
#include "cli/progress_reporter.hpp"
#include "io/builtin_models.hpp"
#include "io/output_file.hpp"
#include "io/storage.hpp"
#include "motion/abduction.hpp"
#include "motion/motion_file.hpp"
#include "optim/sharing_analysis.hpp"
#include "optim/sharing_results.hpp"
#include "report/html_report.hpp"

namespace girdle::cli {

namespace {

struct SolveOptions {
  std::string model = "quental2012";
  std::string motion = "abduction";
  std::string out = "results/abduction";
  std::string mode = "global";
  std::string objective = "energy";
  bool no_coupling = false;
  bool no_stability = false;
  bool no_reserves = false;
  bool no_passive = false;
  double reserve_weight = AnalysisOptions{}.reserve_weight;
  double body_mass_kg = AnalysisOptions{}.body_mass_kg;
  std::vector<std::string> disable;
  bool json = false;
  bool quiet = false;
  bool no_report = false;
  std::string progress = "auto";
};

std::string csvText(const Table& t) {
  std::ostringstream f;
  f << std::setprecision(10);
  for (int c = 0; c < t.columns(); ++c) f << (c ? "," : "") << t.labels[c];
  f << "\n";
  for (int r = 0; r < t.rows(); ++r) {
    for (int c = 0; c < t.columns(); ++c) f << (c ? "," : "") << t.data(r, c);
    f << "\n";
  }
  return f.str();
}

/// Writes `name`.sto and `name`.csv in `dir` (each under *.partial first, io/output_file.hpp).
void writeTable(const std::filesystem::path& dir, const std::string& name, const Eigen::VectorXd& time,
                const std::vector<std::string>& labels, const Eigen::MatrixXd& columns_by_frame) {
  Table t;
  t.labels.push_back("time");
  t.labels.insert(t.labels.end(), labels.begin(), labels.end());
  t.data.resize(time.size(), static_cast<Eigen::Index>(labels.size()) + 1);
  t.data.col(0) = time;
  t.data.rightCols(static_cast<Eigen::Index>(labels.size())) = columns_by_frame.transpose();
  writeStorage((dir / (name + ".sto")).string(), t, name);
  writeFileAtomically(dir / (name + ".csv"), csvText(t));
}

int runSolve(const SolveOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  // Everything that can be checked is checked before the motion is made and the NLP solved.
  const std::filesystem::path dir(o.out);
  requireWritableFolder(dir);
  const MusculoskeletalModel model = loadMusculoskeletalModel(o.model);
  for (const std::string& name : o.disable)
    if (!model.findSegment(name))
      throw std::invalid_argument("--disable: model " + model.name() + ": no muscle segment named '" + name + "' to disable");
  const Model& skel = model.skeleton();
  const motion::Motion mot = o.motion == "abduction" ? motion::generateAbduction(skel, motion::AbductionOptions{})
                                                   : motion::readMotion(o.motion, skel);
  AnalysisOptions aopt;
  aopt.mode = parseSharingMode(o.mode);
  aopt.objective = parseObjectiveKind(o.objective);
  aopt.coupling = !o.no_coupling;
  aopt.stability = !o.no_stability;
  aopt.reserves = !o.no_reserves;
  aopt.reserve_weight = o.reserve_weight;
  aopt.passive = !o.no_passive;
  aopt.body_mass_kg = o.body_mass_kg;
  aopt.disabled_segments = o.disable;
  if (!o.quiet && !o.json) std::cerr << "solving " << mot.frames() << " frames (" << o.mode << ") ...\n";
  auto reporter = std::make_unique<ProgressReporter>(o.quiet && o.progress == "auto" ? "none" : o.progress);
  aopt.progress = reporter->callback();
  const SharingAnalysis a = analyseSharing(model, mot, aopt);
  reporter.reset();  // ends the progress line before the results are printed
  const SharingProblem& problem = a.problem;
  const SharingSolution& sol = a.solution;
  const SharingSummary& summary = a.summary;
  const std::vector<std::string>& names = a.segment_names;
  const double bw = a.body_weight_N;
  const int nc = static_cast<int>(a.joint_names.size());

  // The CLI's reaction tables: fx, fy, fz and |f| of each joint.
  std::vector<std::string> reaction_labels;
  Eigen::MatrixXd reactions(4 * nc, a.frames());
  for (int k = 0; k < nc; ++k) {
    for (const char* c : {"fx", "fy", "fz", "f"}) reaction_labels.push_back(a.joint_names[k] + "_" + c);
    reactions.middleRows(4 * k, 3) = a.reaction_force_N.middleRows(3 * k, 3);
    reactions.row(4 * k + 3) = a.reactionMagnitude(k).transpose();
  }

  writeTable(dir, "activations", mot.time, names, sol.activations);
  writeTable(dir, "forces", mot.time, names, a.forces.tendon);
  writeTable(dir, "forces_active", mot.time, names, a.forces.active_tendon);
  writeTable(dir, "forces_passive", mot.time, names, a.forces.passive_tendon);
  writeTable(dir, "muscle_lengths", mot.time, names, a.musculotendon_length_m);
  writeTable(dir, "muscle_velocities", mot.time, names, a.musculotendon_velocity_m_s);
  {
    std::ostringstream f;
    f << std::setprecision(10) << "segment,muscle,positive_J,negative_J,net_J\n";
    for (std::size_t i = 0; i < a.work.size(); ++i)
      f << names[i] << ',' << a.segment_muscles[i] << ',' << a.work[i].positive << ',' << a.work[i].negative << ','
        << a.work[i].net << "\n";
    writeFileAtomically(dir / "muscle_work.csv", f.str());
  }
  if (!a.reserve_names.empty()) writeTable(dir, "reserves", mot.time, a.reserve_names, a.reserves);
  writeTable(dir, "reactions_N", mot.time, reaction_labels, reactions);
  writeTable(dir, "reactions_BW", mot.time, reaction_labels, reactions / bw * 100.0);
  // Force and moment of each joint in the axes of its body B (the child: Clavicle for SC, ...).
  std::vector<std::string> local_labels;
  Eigen::MatrixXd local(6 * nc, a.frames());
  for (int k = 0; k < nc; ++k) {
    for (const char* c : {"fx", "fy", "fz", "mx", "my", "mz"}) local_labels.push_back(a.joint_names[k] + "_" + c);
    local.middleRows(6 * k, 3) = a.reaction_force_B_N.middleRows(3 * k, 3);
    local.middleRows(6 * k + 3, 3) = a.reaction_moment_B_Nm.middleRows(3 * k, 3);
  }
  writeTable(dir, "reactions_body_frame", mot.time, local_labels, local);
  // The GH reaction in the glenoid frame, per frame, for the report's stability plot
  // (only when the problem has the GH stability spec, i.e. without --no-stability).
  const auto gh = glenohumeralStates(problem, sol);
  if (!gh.empty() && std::all_of(gh.begin(), gh.end(), [](const auto& f) { return !f.empty(); })) {
    Eigen::MatrixXd g(8, mot.frames());
    for (int t = 0; t < mot.frames(); ++t) {
      const GlenohumeralState& s = gh[t].front();
      // Without compression the ratio is undefined (glenohumeralState reports it as 0): NaN,
      // so no reader mistakes it for a centred load.
      const double nan = std::numeric_limits<double>::quiet_NaN();
      const bool c = s.compression_N > 0.0;
      g.col(t) << s.compression_N, s.shear_N, c ? s.ratio(0) : nan, c ? s.ratio(1) : nan, s.direction_deg,
          s.limit_ratio, s.margin, s.utilisation;
    }
    const std::vector<std::string> gh_labels = {"compression_N", "shear_N", "ratio_e0",    "ratio_e90",
                                                "direction_deg", "limit",   "margin",      "utilisation"};
    if (g.allFinite()) {
      writeTable(dir, "gh_stability", mot.time, gh_labels, g);
    } else {
      // .sto files hold finite numbers only; the CSV keeps nan/inf for the frames without compression.
      Table t;
      t.labels = {"time"};
      t.labels.insert(t.labels.end(), gh_labels.begin(), gh_labels.end());
      t.data.resize(mot.frames(), 9);
      t.data.col(0) = mot.time;
      t.data.rightCols(8) = g.transpose();
      writeFileAtomically(dir / "gh_stability.csv", csvText(t));
      std::cerr << "girdle solve: note: some frames have no GH compression; gh_stability.csv has nan/inf there "
                   "and gh_stability.sto is not written\n";
    }
  }

  nlohmann::json j = analysisSummary(a);
  // The CLI's total includes loading the model and making the motion.
  j["total_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  writeFileAtomically(dir / "summary.json", j.dump(2) + "\n");
  // The report is a view of the files just written; failing to write it does not undo the
  // solve, so it is a warning on stderr and the solve's exit code stands.
  std::string report_path;
  if (!o.no_report) {
    try {
      report_path = report::writeReport(dir).string();
    } catch (const std::exception& e) {
      std::cerr << "girdle solve: warning: report.html not written: " << e.what() << "\n";
    }
  }

  if (o.json) {
    std::cout << j.dump(2) << "\n";
  } else if (!o.quiet) {
    std::cout << std::fixed << std::setprecision(2) << "status      " << j["status"].get<std::string>() << "\n"
              << "frames      " << problem.frameCount() << "\n"
              << "solve time  " << sol.seconds() << " s (" << sol.iterations() << " Ipopt iterations)\n"
              << "residual    " << std::scientific << summary.max_equation_residual << std::fixed << " N or N m\n";
    // A failed frame is named with the equation it could not meet; the others are kept.
    const std::vector<int>& failed = a.failed_frames;
    if (!failed.empty()) {
      std::cout << "FAILED      " << failed.size() << " of " << problem.frameCount() << " frames, e.g.";
      for (std::size_t n = 0; n < std::min<std::size_t>(3, failed.size()); ++n) {
        const FrameResult& f = sol.frames[failed[n]];
        std::cout << " t = " << std::setprecision(2) << mot.time[failed[n]] << " s (" << toString(f.status);
        if (!f.diagnostics.largest_residuals.empty())
          std::cout << ", " << f.diagnostics.largest_residuals.front().label << " off by " << std::scientific
                    << std::setprecision(2) << f.diagnostics.largest_residuals.front().residual << std::fixed;
        std::cout << ")";
      }
      std::cout << "; the other frames' results are kept\n";
    }
    // Reserves are not muscles: say plainly when and where the model needed them.
    const Eigen::MatrixXd& u = a.reserves;
    Eigen::Index j = 0, t = 0;
    const double peak = u.size() ? u.cwiseAbs().maxCoeff(&j, &t) : 0.0;
    if (peak > 1e-6)
      std::cout << "reserves    " << std::setprecision(4) << peak << " N m at most (" << problem.reserves[j].name
                << ", t = " << std::setprecision(2) << mot.time[t] << " s); see reserves.csv\n";
    else
      std::cout << "reserves    none used\n";
    std::vector<int> order(model.segmentCount());
    for (int i = 0; i < model.segmentCount(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return summary.peak_tendon_force_N[a] > summary.peak_tendon_force_N[b]; });
    std::cout << "largest muscle forces (peak, N):\n";
    for (int r = 0; r < std::min(5, model.segmentCount()); ++r)
      std::cout << "  " << std::left << std::setw(8) << names[order[r]] << std::right << std::setw(9)
                << summary.peak_tendon_force_N[order[r]] << "\n";
    std::cout << "peak joint reactions (% body weight):\n";
    for (int k = 0; k < nc; ++k)
      if (a.joint_kinds[k] != "weld")
        std::cout << "  " << std::left << std::setw(8) << a.joint_names[k] << std::right << std::setw(9)
                  << reactions.row(4 * k + 3).maxCoeff() / bw * 100.0 << "\n";
    std::cout << "written to  " << dir.string() << "\n";
    if (!report_path.empty()) std::cout << "report      " << report_path << "\n";
  }
  return sol.success() ? 0 : 3;
}

}  // namespace

void addSolveCommands(CLI::App& app) {
  auto o = std::make_shared<SolveOptions>();
  CLI::App* solve = app.add_subcommand("solve", "muscle forces, activations and joint reactions along a motion");
  solve->add_option("--model", o->model, "model file or built-in model (default quental2012)");
  solve->add_option("--motion", o->motion, "'abduction' (built-in) or a motion file from `girdle motion`");
  solve->add_option("--out", o->out, "output folder (default results/abduction)");
  solve->add_option("--mode", o->mode, "global (one NLP, default) or per-frame")
      ->check(CLI::IsMember({"global", "per-frame"}));
  solve->add_option("--objective", o->objective, "energy (default), activation2, stress2, minmax")
      ->check(CLI::IsMember({"energy", "activation2", "stress2", "minmax"}));
  solve->add_flag("--no-coupling", o->no_coupling, "no activation-dynamics bounds between frames");
  solve->add_flag("--no-stability", o->no_stability, "drop the GH stability and ST compression constraints");
  solve->add_flag("--no-reserves", o->no_reserves, "no reserve moments (an unbalanced frame then fails)");
  solve->add_option("--reserve-weight", o->reserve_weight, "cost of a reserve, J per (N m)^2 (default 1e6)")
      ->check(positiveNumber());
  solve->add_flag("--no-passive", o->no_passive, "leave out the passive muscle force (as OpenSim's static optimisation)");
  solve->add_option("--body-mass-kg", o->body_mass_kg, "subject mass for % body weight (default 77.5)")
      ->check(positiveNumber());
  solve->add_option("--disable", o->disable, "muscle segments that carry no force, e.g. SUPR,INFR (as if removed)")
      ->delimiter(',');
  solve->add_flag("--json", o->json, "print the summary as JSON");
  solve->add_flag("--quiet", o->quiet, "print nothing but errors");
  solve->add_flag("--no-report", o->no_report, "do not write report.html (`girdle report DIR` writes it later)");
  solve->add_option("--progress", o->progress, "auto (a line on a terminal, default), jsonl (JSON lines on stderr) or none")
      ->check(CLI::IsMember({"auto", "jsonl", "none"}));
  registerAction(solve, [o] { return runSolve(*o); });
}

}  // namespace girdle::cli
