// `girdle solve`: the muscle-force-sharing analysis of a motion, end to end — model and
// motion in; activations, forces, joint reactions and a JSON summary out.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "io/builtin_models.hpp"
#include "io/storage.hpp"
#include "motion/abduction.hpp"
#include "motion/motion_file.hpp"
#include "multibody/assembly.hpp"
#include "multibody/reactions.hpp"
#include "optim/model_sharing_problem.hpp"
#include "optim/sharing_results.hpp"
#include "optim/sharing_solver.hpp"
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
  double reserve_weight = ModelProblemOptions{}.reserve_weight;
  bool json = false;
  bool quiet = false;
  bool no_report = false;
  // Quental et al. do not state the subject's mass; their Table 1 segment masses match
  // 75–80 kg with common segment-mass ratios (reference/validation-data.md).
  double body_mass_kg = 77.5;
};

void writeCsv(const std::string& path, const Table& t) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path);
  f << std::setprecision(10);
  for (int c = 0; c < t.columns(); ++c) f << (c ? "," : "") << t.labels[c];
  f << "\n";
  for (int r = 0; r < t.rows(); ++r) {
    for (int c = 0; c < t.columns(); ++c) f << (c ? "," : "") << t.data(r, c);
    f << "\n";
  }
}

/// Writes `name`.sto and `name`.csv in `dir`.
void writeTable(const std::filesystem::path& dir, const std::string& name, const Eigen::VectorXd& time,
                const std::vector<std::string>& labels, const Eigen::MatrixXd& columns_by_frame) {
  Table t;
  t.labels.push_back("time");
  t.labels.insert(t.labels.end(), labels.begin(), labels.end());
  t.data.resize(time.size(), static_cast<Eigen::Index>(labels.size()) + 1);
  t.data.col(0) = time;
  t.data.rightCols(static_cast<Eigen::Index>(labels.size())) = columns_by_frame.transpose();
  writeStorage((dir / (name + ".sto")).string(), t, name);
  writeCsv((dir / (name + ".csv")).string(), t);
}

ObjectiveKind objectiveFromName(const std::string& s) {
  if (s == "energy") return ObjectiveKind::Energy;
  if (s == "activation2") return ObjectiveKind::ActivationPower;
  if (s == "stress2") return ObjectiveKind::StressPower;
  if (s == "minmax") return ObjectiveKind::MinMaxActivation;
  throw std::invalid_argument("unknown objective '" + s + "' (energy, activation2, stress2, minmax)");
}

int runSolve(const SolveOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const MusculoskeletalModel model = loadMusculoskeletalModel(o.model);
  const Model& skel = model.skeleton();
  const motion::Motion mot = o.motion == "abduction" ? motion::generateAbduction(skel, motion::AbductionOptions{})
                                                   : motion::readMotion(o.motion, skel);
  for (int k = 0; k < mot.frames(); ++k)
    if (!motion::isConsistent(mot.status[k]))
      throw std::runtime_error("motion frame " + std::to_string(k) + " (t = " + std::to_string(mot.time[k]) +
                               " s) could not be assembled; fix or trim the motion first");

  MotionFrames frames{mot.time, mot.q, mot.v, mot.vdot, {}};
  for (int k = 0; k < mot.frames(); ++k) frames.loads.push_back(mot.pointLoads(skel, k));
  ModelProblemOptions popt;
  popt.objective.kind = objectiveFromName(o.objective);
  popt.glenohumeral_stability = popt.scapulothoracic_compression = !o.no_stability;
  if (o.no_coupling) popt.coupling.activation_dynamics = false;
  popt.reserves = !o.no_reserves;
  popt.reserve_weight = o.reserve_weight;
  popt.exclude_passive_force = o.no_passive;
  const ModelSharingProblem built = buildSharingProblem(model, frames, popt);
  const SharingProblem& problem = built.problem;

  SolverOptions sopt;
  if (o.mode == "per-frame") sopt.mode = SharingMode::PerFrame;
  else if (o.mode != "global") throw std::invalid_argument("unknown mode '" + o.mode + "' (global, per-frame)");
  if (!o.quiet && !o.json) std::cerr << "solving " << problem.frameCount() << " frames (" << o.mode << ") ...\n";
  const SharingSolution sol = solveSharing(problem, sopt);
  const SharingSummary summary = summarise(problem, sol);
  const MuscleForceSeries forces = muscleForces(problem, sol);

  // Joint reactions on each joint's child body, global frame, N and % body weight.
  if (!(o.body_mass_kg > 0.0)) throw std::invalid_argument("--body-mass-kg must be positive");
  const double bw = o.body_mass_kg * skel.gravity_G().norm();
  std::vector<std::string> reaction_labels;
  const int nc = static_cast<int>(skel.constraints().size());
  for (int k = 0; k < nc; ++k)
    for (const char* c : {"fx", "fy", "fz", "f"}) reaction_labels.push_back(skel.constraint(k).name() + "_" + c);
  Eigen::MatrixXd reactions(4 * nc, mot.frames());
  Workspace ws(skel);
  for (int t = 0; t < mot.frames(); ++t) {
    setPositions(skel, ws, mot.q.col(t));
    constraintJacobian(skel, ws);
    for (int k = 0; k < nc; ++k) {
      const ReactionWrench w = reactionOnBody(skel, ws, k, skel.constraint(k).bodyB(), sol.multipliers.col(t));
      reactions.block<3, 1>(4 * k, t) = w.force_G;
      reactions(4 * k + 3, t) = w.force_G.norm();
    }
  }

  const std::filesystem::path dir(o.out);
  std::filesystem::create_directories(dir);
  std::vector<std::string> names;
  for (const auto& s : model.segments()) names.push_back(s.name);
  writeTable(dir, "activations", mot.time, names, sol.activations);
  writeTable(dir, "forces", mot.time, names, forces.tendon);
  writeTable(dir, "forces_active", mot.time, names, forces.active_tendon);
  writeTable(dir, "forces_passive", mot.time, names, forces.passive_tendon);
  std::vector<std::string> reserve_names;
  for (const auto& r : problem.reserves) reserve_names.push_back(r.name);
  if (!reserve_names.empty()) writeTable(dir, "reserves", mot.time, reserve_names, reserveForces(problem, sol));
  writeTable(dir, "reactions_N", mot.time, reaction_labels, reactions);
  writeTable(dir, "reactions_BW", mot.time, reaction_labels, reactions / bw * 100.0);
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
      writeCsv((dir / "gh_stability.csv").string(), t);
      std::cerr << "girdle solve: note: some frames have no GH compression; gh_stability.csv has nan/inf there "
                   "and gh_stability.sto is not written\n";
    }
  }

  nlohmann::json j;
  j["status"] = toString(sol.status);
  j["success"] = sol.success();
  j["mode"] = o.mode;
  j["objective_kind"] = o.objective;
  j["frames"] = problem.frameCount();
  j["variables"] = sol.variables;
  j["equality_constraints"] = sol.equality_constraints;
  j["inequality_constraints"] = sol.inequality_constraints;
  j["objective"] = sol.objective;
  j["iterations"] = sol.iterations();
  j["max_equation_residual"] = summary.max_equation_residual;
  j["min_gh_stability_margin"] = std::isfinite(summary.min_gh_stability_margin) ? nlohmann::json(summary.min_gh_stability_margin) : nlohmann::json(nullptr);
  j["max_gh_utilisation"] = summary.max_gh_utilisation;
  j["min_st_compression_N"] = std::isfinite(summary.min_st_compression_N) ? nlohmann::json(summary.min_st_compression_N) : nlohmann::json(nullptr);
  j["solve_seconds"] = sol.seconds();
  j["total_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  j["body_weight_N"] = bw;
  j["reserves_max"] = summary.max_reserve;
  for (int i = 0; i < model.segmentCount(); ++i) j["peak_muscle_force_N"][names[i]] = summary.peak_tendon_force_N[i];
  // Which muscle each segment belongs to: the report groups its plots by muscle.
  for (const auto& seg : model.segments()) j["segment_muscle"][seg.name] = seg.muscle;
  for (int k = 0; k < nc; ++k)
    j["peak_reaction_BW"][skel.constraint(k).name()] = reactions.row(4 * k + 3).maxCoeff() / bw * 100.0;
  std::ofstream(dir / "summary.json") << j.dump(2) << "\n";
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
    std::vector<int> failed;
    for (int k = 0; k < problem.frameCount(); ++k)
      if (sol.frames[k].status != SolveStatus::Optimal || !sol.frames[k].within_tolerance) failed.push_back(k);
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
    const Eigen::MatrixXd u = reserveForces(problem, sol);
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
      if (skel.constraint(k).kind() != "weld")
        std::cout << "  " << std::left << std::setw(8) << skel.constraint(k).name() << std::right << std::setw(9)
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
  solve->add_option("--mode", o->mode, "global (one NLP, default) or per-frame");
  solve->add_option("--objective", o->objective, "energy (default), activation2, stress2, minmax");
  solve->add_flag("--no-coupling", o->no_coupling, "no activation-dynamics bounds between frames");
  solve->add_flag("--no-stability", o->no_stability, "drop the GH stability and ST compression constraints");
  solve->add_flag("--no-reserves", o->no_reserves, "no reserve moments (an unbalanced frame then fails)");
  solve->add_option("--reserve-weight", o->reserve_weight, "cost of a reserve, J per (N m)^2 (default 1e6)");
  solve->add_flag("--no-passive", o->no_passive, "leave out the passive muscle force (as OpenSim's static optimisation)");
  solve->add_option("--body-mass-kg", o->body_mass_kg, "subject mass for % body weight (default 77.5)");
  solve->add_flag("--json", o->json, "print the summary as JSON");
  solve->add_flag("--quiet", o->quiet, "print nothing but errors");
  solve->add_flag("--no-report", o->no_report, "do not write report.html (`girdle report DIR` writes it later)");
  registerAction(solve, [o] { return runSolve(*o); });
}

}  // namespace girdle::cli
