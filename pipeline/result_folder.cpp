#include "pipeline/result_folder.hpp"

#include <algorithm>
#include <fstream>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "io/builtin_models.hpp"
#include "io/csv.hpp"
#include "io/output_file.hpp"
#include "io/result_files.hpp"
#include "io/table_files.hpp"
#include "motion/euler_angles.hpp"
#include "motion/isb_angles.hpp"
#include "motion/model_coordinates.hpp"
#include "muscles/moment_arms.hpp"
#include "optim/sharing_results.hpp"
#include "pipeline/nearest_name.hpp"
#include "report/html_report.hpp"
#include "report/view_geometry.hpp"
#include "variants/impingement.hpp"
#include "variants/variant_compare.hpp"

namespace girdle::pipeline {

namespace rf = result_files;

namespace {

/// "model M, motion X (variant V)" for messages.
std::string describeRun(const nlohmann::json& run) {
  std::string d = "model " + run.value("model", std::string("?")) + ", motion " + run.value("motion", std::string("?"));
  const std::string v = run.value("variant", std::string());
  return v.empty() ? d : d + ", variant " + v;
}

/// The tables of one solve, each written as NAME.sto and NAME.csv (io/table_files.hpp), if
/// the options ask for it.
class TableWriter {
 public:
  TableWriter(const std::filesystem::path& dir, const Eigen::VectorXd& time, const ResultFolderOptions& options)
      : dir_(dir), time_(time), options_(options) {}
  void operator()(const char* name, const std::vector<std::string>& labels, const Eigen::MatrixXd& by_frame) const {
    if (wants(name)) writeTableFiles(dir_ / name, tableOfFrames(time_, labels, by_frame), name);
  }
  bool wants(const char* name) const { return options_.writes(name); }
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
  const Eigen::VectorXd& time_;
  const ResultFolderOptions& options_;
};

/// Per-frame solver state (and the humeral elevation, for the report's plots over it).
void writeFrames(const TableWriter& write, const SharingAnalysis& a, const motion::Motion& mot) {
  std::vector<std::string> labels = {"ok", "within_tolerance", "iterations", "max_equation_residual", "max_reserve"};
  const bool elevation = mot.angles.rows() == motion::kJointAngleCount && mot.angles.cols() == mot.frames();
  if (elevation) labels.push_back("humerus_elevation_deg");
  Eigen::MatrixXd f(static_cast<Eigen::Index>(labels.size()), mot.frames());
  for (int t = 0; t < mot.frames(); ++t) {
    const FrameResult& r = a.solution.frames[t];
    f(0, t) = r.status == SolveStatus::kOptimal && r.within_tolerance ? 1.0 : 0.0;
    f(1, t) = r.within_tolerance ? 1.0 : 0.0;
    f(2, t) = r.iterations;
    f(3, t) = r.max_equation_residual;
    f(4, t) = r.max_reserve;
    if (elevation) f(5, t) = motion::degrees(mot.angles(motion::kHumerusElevation, t));
  }
  write(rf::kFrames, labels, f);
}

/// Moment arms r = -dL/dx (m) about the model's coordinates (motion/model_coordinates.hpp:
/// an .osim model's own, the arm's GH, elbow and forearm angles of a shoulder model), and the
/// ISB joint angles (deg, unwrapped along the frames) of a shoulder model's poses.
void writeKinematics(const TableWriter& write, const PreparedSolve& p) {
  const MusculoskeletalModel& model = p.variant.model;
  const motion::Motion& mot = p.motion;
  if (const auto coordinates = motion::modelCoordinates(p.request.model, model.skeleton());
      coordinates && write.wants(rf::kMomentArms)) {
    const MomentArmTable arms = momentArmTable(model, *coordinates, momentArmsAlong(model, *coordinates, mot.q));
    write(rf::kMomentArms, arms.labels, arms.values);
  }
  if (!write.wants(rf::kIsbAngles)) return;
  if (Eigen::MatrixXd isb = motion::isbAngleMatrixIfShoulder(model.skeleton(), mot.q);
      isb.rows() == motion::kIsbAngleCount) {
    motion::unwrapAlongFrames(isb);
    std::vector<std::string> labels;
    for (const std::string& n : motion::isbAngleNames()) labels.push_back(n + "_deg");
    write(rf::kIsbAngles, labels, isb * (180.0 / std::numbers::pi));
  }
}

void writeMuscleWork(const std::filesystem::path& dir, const SharingAnalysis& a) {
  CsvWriter f(significantDigits(10));
  f.record({"segment", "muscle", "positive_J", "negative_J", "net_J"});
  for (std::size_t i = 0; i < a.work.size(); ++i)
    f.field(a.segment_names[i])
        .field(a.segment_muscles[i])
        .field(a.work[i].positive)
        .field(a.work[i].negative)
        .field(a.work[i].net)
        .endRecord();
  writeFileAtomically(dir / rf::kMuscleWork, f.text());
}

/// Reactions: fx, fy, fz and |f| of each joint in N (and % body weight when the body mass is
/// known), and force and moment of each joint in the axes of its body B (the child: Clavicle
/// for SC, ...).
void writeReactions(const TableWriter& write, const SharingAnalysis& a, bool body_mass_known) {
  const int nc = static_cast<int>(a.joint_names.size());
  std::vector<std::string> labels;
  Eigen::MatrixXd reactions(4 * nc, a.frames());
  for (int k = 0; k < nc; ++k) {
    for (const char* c : {"fx", "fy", "fz", "f"}) labels.push_back(a.joint_names[k] + "_" + c);
    reactions.middleRows(4 * k, 3) = a.reaction_force_N.middleRows(3 * k, 3);
    reactions.row(4 * k + 3) = a.reactionMagnitude(k).transpose();
  }
  write(rf::kReactionsN, labels, reactions);
  if (body_mass_known) write(rf::kReactionsBW, labels, reactions / a.body_weight_N * 100.0);
  std::vector<std::string> local_labels;
  Eigen::MatrixXd local(6 * nc, a.frames());
  for (int k = 0; k < nc; ++k) {
    for (const char* c : {"fx", "fy", "fz", "mx", "my", "mz"}) local_labels.push_back(a.joint_names[k] + "_" + c);
    local.middleRows(6 * k, 3) = a.reaction_force_B_N.middleRows(3 * k, 3);
    local.middleRows(6 * k + 3, 3) = a.reaction_moment_B_Nm.middleRows(3 * k, 3);
  }
  write(rf::kReactionsBodyFrame, local_labels, local);
}

/// The GH reaction in the glenoid frame, per frame, for the report's stability plot (only when
/// the problem has the GH stability spec, i.e. without --no-stability).
void writeGlenohumeralStability(const TableWriter& write, const SharingAnalysis& a, std::vector<std::string>& notes) {
  if (!write.wants(rf::kGhStability)) return;
  const auto gh = glenohumeralStates(a.problem, a.solution);
  if (gh.empty() || !std::all_of(gh.begin(), gh.end(), [](const auto& f) { return !f.empty(); })) return;
  Eigen::MatrixXd g(12, a.frames());
  for (int t = 0; t < a.frames(); ++t) {
    const GlenohumeralState& s = gh[t].front();
    // Without compression the ratio is undefined (glenohumeralState reports it as 0): NaN,
    // so no reader mistakes it for a centred load.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const bool c = s.compression_N > 0.0;
    // The head's load on the glenoid in the scapula's glenoid frame, X anterior, Y superior,
    // Z lateral (as the OrthoLoad implants report it), and its angle from the inward normal.
    const Vec3& F = s.load_on_glenoid_N;
    g.col(t) << s.compression_N, s.shear_N, c ? s.ratio(0) : nan, c ? s.ratio(1) : nan, s.direction_deg, s.limit_ratio,
        s.margin, s.utilisation, F.x(), F.y(), F.z(), s.load_angle_from_normal_deg;
  }
  const std::vector<std::string> labels = {"compression_N",
                                           "shear_N",
                                           "ratio_e0",
                                           "ratio_e90",
                                           "direction_deg",
                                           "limit",
                                           "margin",
                                           "utilisation",
                                           "glenoid_Fx_anterior_N",
                                           "glenoid_Fy_superior_N",
                                           "glenoid_Fz_lateral_N",
                                           "glenoid_force_angle_deg"};
  if (g.allFinite()) {
    write(rf::kGhStability, labels, g);
    return;
  }
  // .sto files hold finite numbers only; the CSV keeps nan/inf for the frames without compression.
  writeTableFiles(write.dir() / rf::kGhStability, tableOfFrames(a.time, labels, g), rf::kGhStability, false, true);
  notes.push_back(
      "note: some frames have no GH compression; gh_stability.csv has nan/inf there and "
      "gh_stability.sto is not written");
}

/// How each segment's length and moment arms changed against the base model on the same
/// prescribed motion (variant_paths.csv), and the implant's impingement (impingement.csv).
void writeVariantFiles(const std::filesystem::path& dir, const PreparedSolve& p, const ResultFolderOptions& o,
                       nlohmann::json& summary) {
  if (p.spec.empty()) return;
  if (o.variant_paths) {
    const MusculoskeletalModel base = loadMusculoskeletalModel(p.request.model);
    const variants::PathComparison cmp =
        variants::comparePaths(base, p.variant.model, requestedMotion(p, base.skeleton()), p.motion);
    variants::writePathComparison(cmp, dir / rf::kVariantPaths);
    summary["variant"]["paths"] = variants::pathComparisonSummary(cmp);
  }
  if (p.variant.reverse) {
    const variants::ImpingementSeries imp = variants::reverseImpingement(p.variant.model, *p.variant.reverse, p.motion);
    variants::writeImpingement(imp, dir / rf::kImpingement);
    summary["variant"]["impingement"] = variants::impingementSummary(imp);
  }
}

/// The 3-D view's geometry beside the tables (so that `girdle report` can redraw it), then the
/// report, a view of the files just written.
std::string writeViewAndReport(const std::filesystem::path& dir, const SolveRun& run) {
  const MusculoskeletalModel& model = run.prepared.variant.model;
  const auto values = report::solvedViewValues(model, run.analysis,
                                               "model " + model.name() + ", motion " + run.prepared.request.motion);
  writeFileAtomically(dir / rf::kView, report::viewGeometry(model, run.prepared.motion, values).dump() + "\n");
  return report::writeReport(dir).string();
}

}  // namespace

bool ResultFolderOptions::writes(const std::string& table) const {
  return tables.empty() || std::find(tables.begin(), tables.end(), table) != tables.end();
}

void checkTableNames(const std::vector<std::string>& names) {
  std::vector<std::string> known(rf::tables().begin(), rf::tables().end());
  known.push_back("muscle_work");
  for (const std::string& n : names)
    if (std::find(known.begin(), known.end(), n) == known.end())
      throw std::invalid_argument("--tables: no table '" + n + "'" + didYouMean(n, known) + "; the tables are " +
                                  joinNames(known));
}

void requireSameRunOrForce(const std::filesystem::path& dir, const nlohmann::json& run, bool force) {
  const std::filesystem::path summary = dir / rf::kSummary;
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

WrittenResults writeResultFolder(const std::filesystem::path& dir, const SolveRun& run, const ResultFolderOptions& o) {
  const PreparedSolve& p = run.prepared;
  const SharingAnalysis& a = run.analysis;
  const TableWriter write(dir, p.motion.time, o);
  WrittenResults out;
  write(rf::kActivations, a.segment_names, a.solution.activations);
  write(rf::kForces, a.segment_names, a.forces.tendon);
  write(rf::kForcesActive, a.segment_names, a.forces.active_tendon);
  write(rf::kForcesPassive, a.segment_names, a.forces.passive_tendon);
  writeFrames(write, a, p.motion);
  write(rf::kMuscleLengths, a.segment_names, a.musculotendon_length_m);
  write(rf::kMuscleVelocities, a.segment_names, a.musculotendon_velocity_m_s);
  writeKinematics(write, p);
  if (o.writes("muscle_work")) writeMuscleWork(dir, a);
  if (!a.reserve_names.empty()) {
    // S·u (N·m or N; an OpenSim model's CoordinateActuator forces, as OpenSim's _force.sto) and
    // u itself (their controls, as OpenSim's _activation.sto).
    write(rf::kReserves, a.reserve_names, a.reserves);
    write(rf::kReserveControls, a.reserve_names, a.solution.reserves);
  }
  writeReactions(write, a, p.body_mass_known);
  writeGlenohumeralStability(write, a, out.notes);
  out.summary = runSummary(run);
  writeVariantFiles(dir, p, o, out.summary);
  writeFileAtomically(dir / rf::kSummary, out.summary.dump(2) + "\n");
  if (o.report && o.tables.empty()) {
    try {
      out.report_path = writeViewAndReport(dir, run);
    } catch (const std::exception& e) {
      out.notes.push_back(std::string("warning: report.html not written: ") + e.what());
    }
  }
  return out;
}

}  // namespace girdle::pipeline
