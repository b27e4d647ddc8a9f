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
#include <numbers>
#include <optional>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/named_inputs.hpp"
#include "cli/new_folder_guard.hpp"
#include "cli/nearest_name.hpp"
#include "cli/option_checks.hpp"
#include "cli/path_motion.hpp"
#include "cli/progress_reporter.hpp"
#include "io/builtin_models.hpp"
#include "io/opensim_setup.hpp"
#include "io/osim_reader.hpp"
#include "io/output_file.hpp"
#include "io/storage.hpp"
#include "io/table_files.hpp"
#include "motion/abduction.hpp"
#include "motion/euler_angles.hpp"
#include "motion/isb_angles.hpp"
#include "motion/model_coordinates.hpp"
#include "motion/motion_file.hpp"
#include "motion/opensim_motion.hpp"
#include "muscles/moment_arms.hpp"
#include "optim/sharing_analysis.hpp"
#include "optim/sharing_results.hpp"
#include "report/html_report.hpp"
#include "report/view_geometry.hpp"
#include "variants/apply_variant.hpp"
#include "variants/impingement.hpp"
#include "variants/variant_compare.hpp"

namespace girdle::cli {

namespace {

struct SolveOptions {
  std::string model = "quental2012";
  std::string motion = "abduction";
  std::string rhythm = "ludewig2009";
  std::string out;  // default: results/<motion>-<model> (defaultOutputFolder)
  bool force = false;
  std::string mode = "global";
  std::string linear_solver = "auto";
  std::string objective = "energy";
  bool no_coupling = false;
  bool no_stability = false, no_gh_stability = false, no_st_compression = false;
  bool no_reserves = false;
  bool no_passive = false;
  double reserve_weight = AnalysisOptions{}.reserve_weight;
  double body_mass_kg = AnalysisOptions{}.body_mass_kg;
  double glenoid_version_deg = GlenoidFrameOptions{}.version_deg;
  double glenoid_inclination_deg = GlenoidFrameOptions{}.inclination_deg;
  std::vector<std::string> disable;
  std::string variant_file;
  std::vector<std::string> set;
  bool no_variant_paths = false;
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

/// "a, b" from a JSON array of strings.
std::string joined(const nlohmann::json& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n.get<std::string>();
  return out;
}

bool isOsimModel(const std::string& model) { return std::filesystem::path(model).extension() == ".osim"; }

/// The built-in motions a solve accepts: those whose accelerations are computed (the sweep
/// and the elbow range of `girdle paths` carry none).
const std::vector<std::string>& solvableBuiltinMotions() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const std::string& m : builtinMotionNames())
      if (m != "sweep" && m != "elbow") n.push_back(m);
    return n;
  }();
  return names;
}

/// An .osim model's motion: the OpenSim coordinates file prepared as OpenSim's tools do.
motion::Motion openSimMotion(const SolveOptions& o, const std::optional<OpenSimSetup>& setup) {
  if (o.motion == "abduction")
    throw std::invalid_argument("--motion: an OpenSim model needs an OpenSim coordinates file (.mot or .sto), e.g. "
                                "the inverse-kinematics result");
  motion::OpenSimMotionOptions mo;
  if (setup) {
    mo.lowpass_hz = setup->lowpass_hz;
    mo.initial_time = setup->initial_time;
    mo.final_time = setup->final_time;
  }
  if (o.lowpass_given) mo.lowpass_hz = o.lowpass_hz;
  if (!o.time_range.empty()) {
    mo.initial_time = o.time_range[0];
    mo.final_time = o.time_range[1];
  }
  return motion::openSimCoordinateMotion(readOsimFile(o.model), readStorage(o.motion), mo, o.motion);
}

struct DroppedFrame {
  int frame;  // in the motion as read
  double time;
  bool outside_time_range;
  std::string message;
};

/// Keeps the frames inside --time-range that can be solved: a frame whose pose could not be
/// assembled (status unassembled) is left out, named with its cause, and the rest is solved.
/// MotionError if nothing is left.
std::vector<DroppedFrame> keepSolvableFrames(motion::Motion& mot, const std::vector<double>& time_range,
                                             const std::string& source) {
  std::vector<DroppedFrame> dropped;
  std::vector<int> keep;
  for (int k = 0; k < mot.frames(); ++k) {
    const double t = mot.time[k];
    if (!time_range.empty() && (t < time_range[0] || t > time_range[1])) {
      dropped.push_back({k, t, true, ""});
      continue;
    }
    if (!motion::isConsistent(mot.status[static_cast<std::size_t>(k)])) {
      std::string cause = "its pose could not be assembled";
      for (const motion::FrameIssue& i : mot.issues)
        if (i.frame == k) cause = i.message;
      std::ostringstream m;
      m << source << " frame " << k << " (t = " << t << " s) left out: " << cause;
      dropped.push_back({k, t, false, m.str()});
      continue;
    }
    keep.push_back(k);
  }
  if (keep.empty())
    throw motion::MotionError(source + ": no frame to solve (" + std::to_string(dropped.size()) + " frames " +
                              (time_range.empty() ? "unassembled" : "outside --time-range or unassembled") + ")");
  if (!dropped.empty()) mot = mot.selectFrames(keep);
  return dropped;
}

/// Writes `name`.sto and `name`.csv in `dir` (io/table_files.hpp).
void writeTable(const std::filesystem::path& dir, const std::string& name, const Eigen::VectorXd& time,
                const std::vector<std::string>& labels, const Eigen::MatrixXd& columns_by_frame) {
  writeTableFiles(dir / name, tableOfFrames(time, labels, columns_by_frame), name);
}

/// What a result folder was a solve of: recorded in summary.json as "run", compared before a
/// later solve writes into the same folder.
nlohmann::json runRecord(const SolveOptions& o, const variants::VariantSpec& spec) {
  return {{"model", o.model}, {"motion", o.motion}, {"variant", spec.describe()}};
}

/// "model M, motion X (variant V)" for messages.
std::string describeRun(const nlohmann::json& run) {
  std::string d = "model " + run.value("model", std::string("?")) + ", motion " + run.value("motion", std::string("?"));
  const std::string v = run.value("variant", std::string());
  return v.empty() ? d : d + ", variant " + v;
}

/// Refuses to write into a folder whose summary.json records another run (without --force):
/// a default --out is shared by every solve of the same motion and model, and a forgotten
/// --out must not silently replace a different analysis. A folder without that record (an
/// older girdle) cannot be told apart and is written.
void requireSameRunOrForce(const std::filesystem::path& dir, const nlohmann::json& run, bool force) {
  const std::filesystem::path summary = dir / "summary.json";
  if (force || !std::filesystem::exists(summary)) return;
  nlohmann::json old;
  try {
    std::ifstream f(summary);
    old = nlohmann::json::parse(f);
  } catch (const std::exception&) {
    return;  // unreadable: not a record of anything
  }
  if (!old.contains("run") || !old["run"].is_object() || old["run"] == run) return;
  throw std::invalid_argument("--out " + dir.string() + " holds another solve (" + describeRun(old["run"]) +
                              "); give another --out, or --force to overwrite it");
}

/// A reverse prosthesis' impingement (summary.json's variant.impingement): how many frames
/// the implant touches the scapula (0 mm clearance) and when, or its smallest clearance.
void printImpingement(const nlohmann::json& summary, std::ostream& os) {
  if (!summary.contains("variant") || !summary["variant"].contains("impingement")) return;
  const nlohmann::json& imp = summary["variant"]["impingement"];
  const auto times = imp.value("impinged_times_s", std::vector<double>{});
  os << std::fixed << std::setprecision(2) << "impingement ";
  if (times.empty())
    os << "none: smallest implant-scapula clearance " << imp.value("min_distance_mm", 0.0) << " mm at t = "
       << imp.value("min_distance_time_s", 0.0) << " s";
  else
    os << times.size() << " of " << summary.value("frames", 0) << " frames at 0 mm clearance (humeral component on the "
       << "scapular neck or pillar), t = " << *std::min_element(times.begin(), times.end()) << " to "
       << *std::max_element(times.begin(), times.end()) << " s";
  os << "; see impingement.csv\n";
}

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

int runSolve(const SolveOptions& given) {
  const auto start = std::chrono::steady_clock::now();
  SolveOptions o = given;
  std::optional<OpenSimSetup> setup;
  if (!o.opensim_setup.empty()) {
    setup = readOpenSimSetup(o.opensim_setup);
    if (!o.model_given && !setup->model_file.empty()) o.model = setup->model_file;
    if (!o.motion_given && !setup->coordinates_file.empty()) o.motion = setup->coordinates_file;
    if (!isOsimModel(o.model))
      throw std::invalid_argument("--opensim-setup needs an OpenSim model (.osim); the model is " + o.model);
  }
  if (!isOsimModel(o.model) && o.lowpass_given)
    throw std::invalid_argument("--lowpass-hz applies to an OpenSim model's coordinates file only");
  if (!o.time_range.empty() && !(o.time_range[0] <= o.time_range[1]))
    throw std::invalid_argument("--time-range: the first time must not exceed the second");
  const bool osim = isOsimModel(o.model);
  // Everything that can be checked is checked before the motion is made and the NLP solved.
  requireKnownModel(o.model);
  const auto& solvable = solvableBuiltinMotions();
  if (!osim && isBuiltinMotion(o.motion) && std::find(solvable.begin(), solvable.end(), o.motion) == solvable.end())
    throw std::invalid_argument("--motion: '" + o.motion + "' is a motion of `girdle paths` only (it has no accelerations); "
                                "solve's built-in motions: " + joinNames(solvable));
  if (!osim) requireKnownMotion(o.motion, solvable);
  // The variant: the file's keys first, then --set in order (a later key overrides).
  variants::VariantSpec spec;
  if (!o.variant_file.empty()) variants::readVariantFile(spec, o.variant_file);
  for (const std::string& kv : o.set) variants::setVariantAssignment(spec, kv);
  if (o.out.empty()) o.out = "results/" + runName(o.motion) + "-" + runName(o.model);
  const std::filesystem::path dir(o.out);
  NewFolderGuard new_folder(dir);  // the default folder (runSelected guards a given --out): gone if the solve fails
  requireWritableFolder(dir);
  const nlohmann::json run = runRecord(o, spec);
  requireSameRunOrForce(dir, run, o.force);
  auto reporter = std::make_unique<ProgressReporter>(o.quiet && o.progress == "auto" ? "none" : o.progress);
  const bool quiet_text = o.quiet || o.json;  // plain-text remarks on stderr are off
  if (osim && !spec.empty())
    throw std::invalid_argument("--set and --variant edit girdle models; " + o.model + " is an OpenSim model");
  const variants::VariantModel variant = variants::applyVariant(o.model, spec, o.body_mass_kg);
  const MusculoskeletalModel& model = variant.model;
  for (const std::string& name : o.disable)
    if (!model.findSegment(name))
      throw std::invalid_argument("--disable: model " + model.name() + ": no muscle segment named '" + name + "' to disable");
  const Model& skel = model.skeleton();
  motion::AbductionOptions abduction;
  abduction.rhythm = motion::parseShoulderRhythm(o.rhythm);
  if (o.rhythm_given && (osim || o.motion != "abduction"))
    throw std::invalid_argument("--rhythm: applies to the built-in abduction only (--motion abduction), not to " + o.motion);
  variants::applyToAbduction(spec, abduction);
  // A girdle model's motion on a skeleton (the variant's, and the base model's for
  // variant_paths.csv): the built-in abduction with this solve's options, another built-in
  // motion (cli/path_motion.hpp), or a motion file.
  const auto makeMotion = [&](const Model& s) {
    if (o.motion == "abduction") return motion::generateAbduction(s, abduction);
    if (isBuiltinMotion(o.motion)) return pathMotion(s, o.motion);
    return motion::readMotion(o.motion, s);
  };
  motion::Motion mot = osim ? openSimMotion(o, setup) : makeMotion(skel);
  if (!osim && o.motion != "abduction") variants::applyToMotion(variant, mot);
  const std::vector<DroppedFrame> dropped = keepSolvableFrames(mot, osim ? std::vector<double>{} : o.time_range, o.motion);
  for (const DroppedFrame& d : dropped)
    if (!d.outside_time_range) reporter->note(d.message, quiet_text);
  AnalysisOptions aopt;
  aopt.mode = parseSharingMode(o.mode);
  aopt.linear_solver = o.linear_solver;
  aopt.objective = parseObjectiveKind(o.objective);
  if (setup && setup->static_optimization && !o.objective_given) {
    aopt.objective = ObjectiveKind::ActivationPower;
    aopt.objective_exponent = setup->activation_exponent;
  }
  aopt.coupling = !o.no_coupling;
  aopt.stability = !o.no_stability;
  aopt.gh_stability = !o.no_gh_stability;
  aopt.st_compression = !o.no_st_compression;
  aopt.reserves = !o.no_reserves;
  aopt.reserve_weight = o.reserve_weight;
  aopt.passive = !o.no_passive;
  if (osim) {
    // OpenSim's static optimisation: frames independent, no stability rows (there is no GH
    // joint), no girdle reserves (the model's force set only: its CoordinateActuators take
    // part as OpenSim's do), the passive fibre force left out.
    aopt.coupling = aopt.stability = aopt.reserves = aopt.passive = false;
    const std::string actuators =
        model.actuatorCount() == 0 ? "" : "; its " + std::to_string(model.actuatorCount()) +
                                              " CoordinateActuators are solved for as OpenSim's are, in reserves";
    reporter->note("OpenSim model: static optimisation as OpenSim's (no coupling, stability rows, girdle reserves or "
                   "passive force" + actuators + ")",
                   quiet_text);
  }
  aopt.body_mass_kg = o.body_mass_kg;
  aopt.glenoid.version_deg = o.glenoid_version_deg;
  aopt.glenoid.inclination_deg = o.glenoid_inclination_deg;
  aopt.disabled_segments = o.disable;
  variants::applyToAnalysis(variant, aopt);
  if (reporter->jsonl()) reporter->start(mot.frames(), o.mode);
  else if (!quiet_text) std::cerr << "solving " << mot.frames() << " frames (" << o.mode << ") ...\n";
  aopt.progress = reporter->callback();
  const SharingAnalysis a = analyseSharing(model, mot, aopt);
  reporter->endLine();  // before the results are printed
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

  new_folder.keep();
  writeTable(dir, "activations", mot.time, names, sol.activations);
  writeTable(dir, "forces", mot.time, names, a.forces.tendon);
  writeTable(dir, "forces_active", mot.time, names, a.forces.active_tendon);
  writeTable(dir, "forces_passive", mot.time, names, a.forces.passive_tendon);
  {
    // Per-frame solver state (and the humeral elevation, for the report's plots over it).
    std::vector<std::string> labels = {"ok", "within_tolerance", "iterations", "max_equation_residual", "max_reserve"};
    const bool elevation = mot.angles.rows() == motion::kJointAngleCount && mot.angles.cols() == mot.frames();
    if (elevation) labels.push_back("humerus_elevation_deg");
    Eigen::MatrixXd f(static_cast<Eigen::Index>(labels.size()), mot.frames());
    for (int t = 0; t < mot.frames(); ++t) {
      const FrameResult& r = sol.frames[t];
      f(0, t) = r.status == SolveStatus::Optimal && r.within_tolerance ? 1.0 : 0.0;
      f(1, t) = r.within_tolerance ? 1.0 : 0.0;
      f(2, t) = r.iterations;
      f(3, t) = r.max_equation_residual;
      f(4, t) = r.max_reserve;
      if (elevation) f(5, t) = motion::degrees(mot.angles(motion::kHumerusElevation, t));
    }
    writeTable(dir, "frames", mot.time, labels, f);
  }
  writeTable(dir, "muscle_lengths", mot.time, names, a.musculotendon_length_m);
  writeTable(dir, "muscle_velocities", mot.time, names, a.musculotendon_velocity_m_s);
  // Moment arms r = -dL/dx (m) about the model's coordinates (motion/model_coordinates.hpp:
  // an .osim model's own, the arm's GH, elbow and forearm angles of a shoulder model).
  if (const auto coordinates = motion::modelCoordinates(o.model, skel)) {
    const MomentArmTable arms = momentArmTable(model, *coordinates, momentArmsAlong(model, *coordinates, mot.q));
    writeTable(dir, "moment_arms", mot.time, arms.labels, arms.values);
  }
  // ISB joint angles (deg, unwrapped along the frames) of a shoulder model's poses.
  if (Eigen::MatrixXd isb = motion::isbAngleMatrixIfShoulder(skel, mot.q); isb.rows() == motion::kIsbAngleCount) {
    motion::unwrapAlongFrames(isb);
    std::vector<std::string> labels;
    for (const std::string& n : motion::isbAngleNames()) labels.push_back(n + "_deg");
    writeTable(dir, "isb_angles", mot.time, labels, isb * (180.0 / std::numbers::pi));
  }
  {
    std::ostringstream f;
    f << std::setprecision(10) << "segment,muscle,positive_J,negative_J,net_J\n";
    for (std::size_t i = 0; i < a.work.size(); ++i)
      f << names[i] << ',' << a.segment_muscles[i] << ',' << a.work[i].positive << ',' << a.work[i].negative << ','
        << a.work[i].net << "\n";
    writeFileAtomically(dir / "muscle_work.csv", f.str());
  }
  if (!a.reserve_names.empty()) {
    // S·u (N·m or N; an OpenSim model's CoordinateActuator forces, as OpenSim's _force.sto) and
    // u itself (their controls, as OpenSim's _activation.sto).
    writeTable(dir, "reserves", mot.time, a.reserve_names, a.reserves);
    writeTable(dir, "reserve_controls", mot.time, a.reserve_names, sol.reserves);
  }
  writeTable(dir, "reactions_N", mot.time, reaction_labels, reactions);
  // % body weight needs a body mass: the Quental model's subject (77.5 kg), a variant's or
  // --body-mass-kg. An OpenSim arm model names none, and 77.5 kg would be an invented number.
  const bool body_mass_known = !osim || o.body_mass_given;
  if (body_mass_known) writeTable(dir, "reactions_BW", mot.time, reaction_labels, reactions / bw * 100.0);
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
    Eigen::MatrixXd g(12, mot.frames());
    for (int t = 0; t < mot.frames(); ++t) {
      const GlenohumeralState& s = gh[t].front();
      // Without compression the ratio is undefined (glenohumeralState reports it as 0): NaN,
      // so no reader mistakes it for a centred load.
      const double nan = std::numeric_limits<double>::quiet_NaN();
      const bool c = s.compression_N > 0.0;
      // The head's load on the glenoid in the scapula's glenoid frame, X anterior, Y superior,
      // Z lateral (as the OrthoLoad implants report it), and its angle from the inward normal.
      const Vec3& F = s.load_on_glenoid_N;
      g.col(t) << s.compression_N, s.shear_N, c ? s.ratio(0) : nan, c ? s.ratio(1) : nan, s.direction_deg,
          s.limit_ratio, s.margin, s.utilisation, F.x(), F.y(), F.z(), s.load_angle_from_normal_deg;
    }
    const std::vector<std::string> gh_labels = {"compression_N",         "shear_N",
                                                "ratio_e0",              "ratio_e90",
                                                "direction_deg",         "limit",
                                                "margin",                "utilisation",
                                                "glenoid_Fx_anterior_N", "glenoid_Fy_superior_N",
                                                "glenoid_Fz_lateral_N",  "glenoid_force_angle_deg"};
    if (g.allFinite()) {
      writeTable(dir, "gh_stability", mot.time, gh_labels, g);
    } else {
      // .sto files hold finite numbers only; the CSV keeps nan/inf for the frames without compression.
      Table t;
      t.labels = {"time"};
      t.labels.insert(t.labels.end(), gh_labels.begin(), gh_labels.end());
      t.data.resize(mot.frames(), 1 + g.rows());
      t.data.col(0) = mot.time;
      t.data.rightCols(g.rows()) = g.transpose();
      writeFileAtomically(dir / "gh_stability.csv", csvText(t));
      reporter->note("note: some frames have no GH compression; gh_stability.csv has nan/inf there and "
                     "gh_stability.sto is not written",
                     false);
    }
  }

  nlohmann::json j = analysisSummary(a);
  if (!body_mass_known) {
    j["body_mass_kg"] = j["body_weight_N"] = nullptr;
    j.erase("peak_reaction_BW");
  }
  if (!spec.empty()) {
    j["variant"] = variants::variantSummary(variant);
    // How each segment's length and moment arms changed against the base model on the same
    // prescribed motion (variant_paths.csv), and the implant's impingement (impingement.csv).
    if (!o.no_variant_paths) {
      const MusculoskeletalModel base = loadMusculoskeletalModel(o.model);
      const variants::PathComparison cmp = variants::comparePaths(base, model, makeMotion(base.skeleton()), mot);
      variants::writePathComparison(cmp, dir / "variant_paths.csv");
      j["variant"]["paths"] = variants::pathComparisonSummary(cmp);
    }
    if (variant.reverse) {
      const variants::ImpingementSeries imp = variants::reverseImpingement(model, *variant.reverse, mot);
      variants::writeImpingement(imp, dir / "impingement.csv");
      j["variant"]["impingement"] = variants::impingementSummary(imp);
    }
  }
  // The CLI's total includes loading the model and making the motion.
  // Only when they apply (the Python module's summary has the keys of analysisSummary).
  for (const DroppedFrame& d : dropped)
    if (!d.outside_time_range) j["frames_left_out"].push_back({{"frame", d.frame}, {"time", d.time}, {"reason", d.message}});
  if (!o.time_range.empty() && !osim) j["time_range"] = o.time_range;
  j["run"] = run;
  j["total_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  writeFileAtomically(dir / "summary.json", j.dump(2) + "\n");
  // The report is a view of the files just written; failing to write it does not undo the
  // solve, so it is a warning on stderr and the solve's exit code stands.
  std::string report_path;
  if (!o.no_report) {
    try {
      // The 3-D view's geometry, beside the tables, so that `girdle report` can redraw it.
      const auto values = report::solvedViewValues(model, a, "model " + model.name() + ", motion " + o.motion);
      writeFileAtomically(dir / "view.json", report::viewGeometry(model, mot, values).dump() + "\n");
      report_path = report::writeReport(dir).string();
    } catch (const std::exception& e) {
      reporter->note(std::string("warning: report.html not written: ") + e.what(), false);
    }
  }

  if (o.json) {
    std::cout << j.dump(2) << "\n";
  } else if (!o.quiet) {
    const std::string status = j["status"].get<std::string>();
    std::cout << std::fixed << std::setprecision(2) << "status      " << status
              << (status == "acceptable" ? " (every frame holds its equations and bounds to tolerance; Ipopt stopped "
                                           "at its acceptable level, optimality to its looser tolerance only)"
                                         : "")
              << "\n"
              << "frames      " << problem.frameCount() << "\n"
              << "solve time  " << sol.seconds() << " s (" << sol.iterations() << " Ipopt iterations, linear solver "
              << joined(j["linear_solver"]) << ")\n"
              << "residual    " << std::scientific << summary.max_equation_residual << std::fixed << " N or N m\n";
    for (const auto& note : j["linear_solver_notes"]) std::cout << "note        " << note.get<std::string>() << "\n";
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
    Eigen::Index ju = 0, tu = 0;
    const double peak = u.size() ? u.cwiseAbs().maxCoeff(&ju, &tu) : 0.0;
    std::ostringstream reserves;
    // A girdle reserve is a moment; an OpenSim CoordinateActuator on a translation is a force.
    std::string unit = "N m";
    for (const CoordinateActuator& ca : model.actuators())
      if (u.size() && ca.name == problem.reserves[ju].name)
        for (const JointStep& step : ca.joint.joint.steps)
          if (step.coordinate == ca.coordinate && step.kind == JointStep::Kind::kTranslation) unit = "N";
    if (peak > 1e-6)
      reserves << std::fixed << std::setprecision(4) << peak << " " << unit << " at most (" << problem.reserves[ju].name
               << ", t = " << std::setprecision(2) << mot.time[tu] << " s); see reserves.csv";
    else
      reserves << (a.reserve_names.empty() ? "none in the problem" : "none used");
    // A frame at Ipopt's acceptable level is a result, not a failure: its reserves belong
    // beside it, since a reserve is what would make a within-tolerance frame suspect.
    if (!a.acceptable_frames.empty())
      std::cout << "acceptable  " << a.acceptable_frames.size() << " of " << problem.frameCount()
                << " frames within tolerance at Ipopt's acceptable level (equations and bounds hold; optimality not "
                   "proven to tol); reserves "
                << reserves.str() << "\n";
    std::cout << "reserves    " << reserves.str() << "\n";
    printImpingement(j, std::cout);
    std::vector<int> order(model.segmentCount());
    for (int i = 0; i < model.segmentCount(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return summary.peak_tendon_force_N[a] > summary.peak_tendon_force_N[b]; });
    std::cout << "largest muscle forces (peak, N):\n";
    for (int r = 0; r < std::min(5, model.segmentCount()); ++r)
      std::cout << "  " << std::left << std::setw(8) << names[order[r]] << std::right << std::setw(9)
                << summary.peak_tendon_force_N[order[r]] << "\n";
    std::cout << "peak joint reactions (" << (body_mass_known ? "% body weight" : "N; no body mass given") << "):\n";
    for (int k = 0; k < nc; ++k)
      if (a.joint_kinds[k] != "weld")
        std::cout << "  " << std::left << std::setw(8) << a.joint_names[k] << std::right << std::setw(9)
                  << reactions.row(4 * k + 3).maxCoeff() / (body_mass_known ? bw / 100.0 : 1.0) << "\n";
    std::cout << "written to  " << dir.string() << "\n";
    if (!report_path.empty()) std::cout << "report      " << report_path << "\n";
  }
  // 0: a result on every frame (optimal, or within tolerance at Ipopt's acceptable level;
  // summary.json's status says which); 3: some frame failed.
  const int exit_code = a.failed_frames.empty() ? 0 : 3;
  reporter->finish(j["status"].get<std::string>(), problem.frameCount(), static_cast<int>(a.failed_frames.size()),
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
  solve->add_option("--motion", o->motion,
                    "a built-in motion (" + joinNames(solvableBuiltinMotions()) + ", default abduction) or a motion file from "
                    "`girdle motion`; with an .osim model, an OpenSim coordinates file (.mot/.sto)")
      ->each([o](const std::string&) { o->motion_given = true; });
  solve->add_option("--rhythm", o->rhythm,
                    "shoulder rhythm of the built-in abduction: ludewig2009 (default, bone pins) or degroot2001")
      ->each([o](const std::string&) { o->rhythm_given = true; });
  solve->add_option("--out", o->out,
                    "output folder (default results/MOTION-MODEL, e.g. results/abduction-quental2012; a folder "
                    "holding another model's or motion's solve is refused without --force)");
  solve->add_flag("--force,--overwrite", o->force, "write into --out even if it holds another run's solve");
  solve->add_option("--mode", o->mode, "global (one NLP, default) or per-frame")
      ->check(CLI::IsMember({"global", "per-frame"}));
  solve->add_option("--linear-solver", o->linear_solver,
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
  solve->add_option("--lowpass-hz", o->lowpass_hz,
                    ".osim models: OpenSim's low-pass of the coordinates (Hz; <= 0 none, the default)")
      ->each([o](const std::string&) { o->lowpass_given = true; });
  solve->add_option("--time-range", o->time_range,
                    "first and last time (s) of the frames to solve (.osim models: OpenSim's frame rule)")
      ->expected(2);
  solve->add_flag("--no-coupling", o->no_coupling, "no activation-dynamics bounds between frames");
  solve->add_flag("--no-stability", o->no_stability, "drop the GH stability and ST compression constraints");
  solve->add_flag("--no-gh-stability", o->no_gh_stability, "drop the GH stability constraints only");
  solve->add_flag("--no-st-compression", o->no_st_compression, "drop the ST compression constraints only");
  solve->add_flag("--no-reserves", o->no_reserves, "no reserve moments (an unbalanced frame then fails)");
  solve->add_option("--reserve-weight", o->reserve_weight, "cost of a reserve, J per (N m)^2 (default 1e8)")
      ->check(positiveNumber());
  solve->add_flag("--no-passive", o->no_passive, "leave out the passive muscle force (as OpenSim's static optimisation)");
  solve->add_option("--body-mass-kg", o->body_mass_kg,
                    "subject mass for % body weight (default 77.5, the Quental 2012 subject; an .osim model has no "
                    "default, and without this option its reactions are in N only)")
      ->check(positiveNumber())
      ->each([o](const std::string&) { o->body_mass_given = true; });
  solve->add_option("--glenoid-version-deg", o->glenoid_version_deg,
                    "glenoid version in the scapula, deg, > 0 retroversion (default 1.23, Churchill et al. 2001; "
                    "docs/sharing-problem.md section 4)")
      ->check(CLI::Range(-89.0, 89.0));
  solve->add_option("--glenoid-inclination-deg", o->glenoid_inclination_deg,
                    "glenoid inclination in the scapula, deg, > 0 superior tilt (default 4.2, Churchill et al. 2001)")
      ->check(CLI::Range(-89.0, 89.0));
  solve->add_option("--disable", o->disable, "muscle segments that carry no force, e.g. SUPR,INFR (as if removed)")
      ->delimiter(',');
  solve->add_option("--variant", o->variant_file, "YAML variant file (KEY: VALUE, comments allowed; docs/variants.md)");
  solve->add_option("--set", o->set,
                    "a variant key, KEY=VALUE (repeatable, after --variant's keys; docs/variants.md), e.g. "
                    "rsa=grammont; keys:" + choiceLines(variants::variantKeyHelp()));
  solve->add_flag("--no-variant-paths", o->no_variant_paths,
                  "with a variant, skip variant_paths.csv (the base model's path lengths along the same motion)");
  solve->add_flag("--json", o->json, "print the summary as JSON");
  solve->add_flag("--quiet", o->quiet, "print nothing but errors");
  solve->add_flag("--no-report", o->no_report, "do not write report.html (`girdle report DIR` writes it later)");
  solve->add_option("--progress", o->progress, "auto (a line on a terminal, default), jsonl (JSON lines on stderr) or none")
      ->check(CLI::IsMember({"auto", "jsonl", "none"}));
  registerAction(solve, [o] { return runSolve(*o); });
}

}  // namespace girdle::cli
