#include "optim/sharing_analysis.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "multibody/assembly.hpp"
#include "multibody/reactions.hpp"
#include "multibody/workspace.hpp"

namespace girdle {

SharingMode parseSharingMode(const std::string& s) {
  if (s == "global") return SharingMode::kGlobal;
  if (s == "per-frame") return SharingMode::kPerFrame;
  throw std::invalid_argument("unknown mode '" + s + "' (global, per-frame)");
}

Eigen::VectorXd SharingAnalysis::reactionMagnitude(int joint) const {
  Eigen::VectorXd n(frames());
  for (int t = 0; t < frames(); ++t) n[t] = reaction_force_N.block<3, 1>(3 * joint, t).norm();
  return n;
}

SharingAnalysis analyseSharing(const MusculoskeletalModel& model, const motion::Motion& mot, const AnalysisOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  // Checked before the (long) build so that a bad option fails at once.
  if (!(o.body_mass_kg > 0.0) || !std::isfinite(o.body_mass_kg))
    throw std::invalid_argument("--body-mass-kg must be positive");
  const Model& skel = model.skeleton();
  for (int k = 0; k < mot.frames(); ++k)
    if (!motion::isConsistent(mot.status[k]))
      throw std::runtime_error("motion frame " + std::to_string(k) + " (t = " + std::to_string(mot.time[k]) +
                               " s) could not be assembled; fix or trim the motion first");

  MotionFrames frames{mot.time, mot.q, mot.v, mot.vdot, {}};
  for (int k = 0; k < mot.frames(); ++k) frames.loads.push_back(mot.pointLoads(skel, k));
  ModelProblemOptions popt;
  popt.objective.kind = o.objective;
  popt.objective.exponent = o.objective_exponent;
  popt.glenohumeral_stability = o.stability && o.gh_stability;
  popt.scapulothoracic_compression = o.stability && o.st_compression;
  if (!o.coupling) popt.coupling.activation_dynamics = false;
  popt.reserves = o.reserves;
  popt.model_actuators = o.model_actuators;
  popt.reserve_weight = o.reserve_weight;
  popt.exclude_passive_force = !o.passive;
  popt.disabled_segments = o.disabled_segments;
  popt.reverse_stability = o.reverse_stability;
  popt.glenoid = o.glenoid;

  SharingAnalysis a;
  a.options = o;
  a.time = mot.time;
  ModelSharingProblem built = buildSharingProblem(model, frames, popt);
  a.problem = std::move(built.problem);
  a.glenoid = built.glenoid;
  SolverOptions sopt;
  sopt.mode = o.mode;
  sopt.progress = o.progress;
  sopt.ipopt.linear_solver = o.linear_solver;
  sopt.refine_reserves = o.refine_reserves;
  a.solution = solveSharing(a.problem, sopt);
  a.summary = summarise(a.problem, a.solution);
  a.forces = muscleForces(a.problem, a.solution);
  a.reserves = reserveForces(a.problem, a.solution);
  const int m = model.segmentCount(), n = mot.frames();
  a.musculotendon_length_m.resize(m, n);
  a.musculotendon_velocity_m_s.resize(m, n);
  for (int t = 0; t < n; ++t)
    for (int i = 0; i < m; ++i) {
      a.musculotendon_length_m(i, t) = built.states[t][i].musculotendon_length;
      a.musculotendon_velocity_m_s(i, t) = built.states[t][i].musculotendon_velocity;
    }
  for (int i = 0; i < m; ++i) {
    const Eigen::VectorXd force = a.forces.tendon.row(i).transpose(),
                          velocity = a.musculotendon_velocity_m_s.row(i).transpose();
    a.work.push_back(muscleWork({a.time.data(), static_cast<std::size_t>(n)},
                                {force.data(), static_cast<std::size_t>(n)},
                                {velocity.data(), static_cast<std::size_t>(n)}, model.segments()[i].name));
  }
  for (const auto& s : model.segments()) a.segment_names.push_back(s.name), a.segment_muscles.push_back(s.muscle);
  for (const auto& r : a.problem.reserves) a.reserve_names.push_back(r.name);
  for (int t = 0; t < a.problem.frameCount(); ++t) {
    const FrameResult& f = a.solution.frames[t];
    if (f.status == SolveStatus::kOptimal && f.within_tolerance) continue;
    if (f.status == SolveStatus::kAcceptable && f.within_tolerance)
      a.acceptable_frames.push_back(t);
    else
      a.failed_frames.push_back(t);
  }
  a.infeasibility = diagnoseInfeasibleFrames(a.problem, a.solution, sopt);

  // Joint reactions on each joint's body B, global frame.
  a.body_weight_N = o.body_mass_kg * skel.gravity_G().norm();
  const int nc = static_cast<int>(skel.constraints().size());
  for (int k = 0; k < nc; ++k) {
    a.joint_names.push_back(skel.constraint(k).name());
    a.joint_kinds.emplace_back(skel.constraint(k).kind());
  }
  a.reaction_force_N.resize(3 * nc, mot.frames());
  a.reaction_moment_Nm.resize(3 * nc, mot.frames());
  a.reaction_force_B_N.resize(3 * nc, mot.frames());
  a.reaction_moment_B_Nm.resize(3 * nc, mot.frames());
  Workspace ws(skel);
  for (int t = 0; t < mot.frames(); ++t) {
    setPositions(skel, ws, mot.q.col(t));
    constraintJacobian(skel, ws);
    for (int k = 0; k < nc; ++k) {
      const ReactionWrench w = reactionOnBody(skel, ws, k, skel.constraint(k).bodyB(), a.solution.multipliers.col(t));
      a.reaction_force_N.block<3, 1>(3 * k, t) = w.force_G;
      a.reaction_moment_Nm.block<3, 1>(3 * k, t) = w.moment_G;
      const int b = skel.constraint(k).bodyB();
      const Mat3 R = b >= 0 ? ws.frames[b].R_GB : Mat3::Identity();
      a.reaction_force_B_N.block<3, 1>(3 * k, t) = R.transpose() * w.force_G;
      a.reaction_moment_B_Nm.block<3, 1>(3 * k, t) = R.transpose() * w.moment_G;
    }
  }
  a.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return a;
}

nlohmann::json analysisSummary(const SharingAnalysis& a) {
  const SharingSolution& sol = a.solution;
  const SharingSummary& summary = a.summary;
  // JSON has no infinity: an absent GH or ST constraint is null.
  const auto finiteOrNull = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); };
  nlohmann::json j;
  j["status"] = toString(sol.status);
  j["success"] = sol.success();
  j["mode"] = toString(a.options.mode);
  j["objective_kind"] = objectiveName(a.options.objective);
  j["frames"] = a.problem.frameCount();
  j["failed_frames"] = a.failed_frames.size();          // not within tolerance, or no usable point
  j["acceptable_frames"] = a.acceptable_frames.size();  // within tolerance at Ipopt's acceptable level
  j["variables"] = sol.variables;
  j["equality_constraints"] = sol.equality_constraints;
  j["inequality_constraints"] = sol.inequality_constraints;
  j["objective"] = sol.objective;
  j["iterations"] = sol.iterations();
  // The linear solvers that produced the result (per-frame mode: every frame's), and why
  // SchurKktSolver was not used or was replaced where it was not.
  std::vector<std::string> solvers, notes;
  for (const SolveReport& r : sol.solves) {
    if (!r.linear_solver.empty() && std::find(solvers.begin(), solvers.end(), r.linear_solver) == solvers.end())
      solvers.push_back(r.linear_solver);
    if (!r.linear_solver_note.empty() && std::find(notes.begin(), notes.end(), r.linear_solver_note) == notes.end())
      notes.push_back(r.linear_solver_note);
  }
  j["linear_solver"] = solvers;
  j["linear_solver_notes"] = notes;
  j["max_equation_residual"] = summary.max_equation_residual;
  j["min_gh_stability_margin"] = finiteOrNull(summary.min_gh_stability_margin);
  j["max_gh_utilisation"] = summary.max_gh_utilisation;
  j["min_st_compression_N"] = finiteOrNull(summary.min_st_compression_N);
  j["solve_seconds"] = sol.seconds();
  j["total_seconds"] = a.seconds;
  j["body_weight_N"] = a.body_weight_N;
  j["reserves_max"] = summary.max_reserve;
  j["reserve_refinement"] = toString(sol.reserve_refinement);
  // Infeasible frames by cause: how many, the first and last time.
  j["infeasibility"] = nlohmann::json::array();
  for (const auto& [cause, frames] : framesByCause(a.infeasibility))
    j["infeasibility"].push_back({{"cause", toString(cause)},
                                  {"explanation", explanation(cause)},
                                  {"frames", frames.size()},
                                  {"first_time_s", a.time[frames.front()]},
                                  {"last_time_s", a.time[frames.back()]}});
  j["disabled_segments"] = a.options.disabled_segments;
  if (a.glenoid) {
    // The glenoid frame in the scapula body (optim/glenoid_frame.hpp), unit vectors and m.
    const ScapularGlenoidFrame& g = *a.glenoid;
    auto vec = [](const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); };
    j["glenoid_frame"] = {{"version_deg", g.version_deg},          {"inclination_deg", g.inclination_deg},
                          {"normal_scapula", vec(g.normal_B)},     {"superior_scapula", vec(g.superior_B)},
                          {"anterior_scapula", vec(g.anterior_B)}, {"centre_scapula_m", vec(g.centre_B)},
                          {"head_radius_m", g.head_radius_m}};
  }
  for (std::size_t i = 0; i < a.segment_names.size(); ++i)
    j["peak_muscle_force_N"][a.segment_names[i]] = summary.peak_tendon_force_N[static_cast<Eigen::Index>(i)];
  for (std::size_t i = 0; i < a.work.size(); ++i)
    j["muscle_work_J"][a.segment_names[i]] = {
        {"positive", a.work[i].positive}, {"negative", a.work[i].negative}, {"net", a.work[i].net}};
  for (std::size_t i = 0; i < a.segment_muscles.size(); ++i)
    j["segment_muscle"][a.segment_names[i]] = a.segment_muscles[i];
  j["body_mass_kg"] = a.options.body_mass_kg;
  for (std::size_t k = 0; k < a.joint_names.size(); ++k) {
    const double peak_N = a.reactionMagnitude(static_cast<int>(k)).maxCoeff();
    j["peak_reaction_N"][a.joint_names[k]] = peak_N;
    j["peak_reaction_BW"][a.joint_names[k]] = peak_N / a.body_weight_N * 100.0;
  }
  return j;
}

}  // namespace girdle
