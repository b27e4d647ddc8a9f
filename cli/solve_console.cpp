#include "cli/solve_console.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>
#include <vector>

#include "motion/euler_angles.hpp"
#include "motion/shoulder_kinematics.hpp"

namespace girdle::cli {

namespace {

/// "a, b" from a JSON array of strings.
std::string joined(const nlohmann::json& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n.get<std::string>();
  return out;
}

/// Why the infeasible frames have no solution, a line per cause: how many, when, at which
/// humeral elevation (the built-in motions' angles).
void printInfeasibility(std::ostream& os, const SharingAnalysis& a, const motion::Motion& mot) {
  const bool elevation = mot.angles.rows() == motion::kJointAngleCount && mot.angles.cols() == mot.frames();
  for (const auto& [cause, frames] : framesByCause(a.infeasibility)) {
    os << "infeasible  " << frames.size() << " frames, t = " << std::setprecision(2) << mot.time[frames.front()]
       << " to " << mot.time[frames.back()] << " s";
    if (elevation) {
      double lo = 1e9, hi = -1e9;
      for (int t : frames) {
        const double e = motion::degrees(mot.angles(motion::kHumerusElevation, t));
        lo = std::min(lo, e), hi = std::max(hi, e);
      }
      os << std::setprecision(0) << " (humeral elevation " << lo << " to " << hi << " deg)";
    }
    os << ": " << explanation(cause) << "\n";
  }
}

/// A failed frame is named with the equation it could not meet; the others are kept.
void printFailedFrames(std::ostream& os, const SharingAnalysis& a, const motion::Motion& mot) {
  const std::vector<int>& failed = a.failed_frames;
  if (failed.empty()) return;
  os << "FAILED      " << failed.size() << " of " << a.problem.frameCount() << " frames, e.g.";
  for (std::size_t n = 0; n < std::min<std::size_t>(3, failed.size()); ++n) {
    const FrameResult& f = a.solution.frames[failed[n]];
    os << " t = " << std::setprecision(2) << mot.time[failed[n]] << " s (" << toString(f.status);
    if (!f.diagnostics.largest_residuals.empty())
      os << ", " << f.diagnostics.largest_residuals.front().label << " off by " << std::scientific
         << std::setprecision(2) << f.diagnostics.largest_residuals.front().residual << std::fixed;
    os << ")";
  }
  os << "; the other frames' results are kept\n";
  printInfeasibility(os, a, mot);
}

/// Reserves are not muscles: when and where the model needed them, plainly.
std::string reservesText(const SharingAnalysis& a, const MusculoskeletalModel& model, const motion::Motion& mot) {
  const Eigen::MatrixXd& u = a.reserves;
  Eigen::Index ju = 0, tu = 0;
  const double peak = u.size() ? u.cwiseAbs().maxCoeff(&ju, &tu) : 0.0;
  std::ostringstream reserves;
  // A girdle reserve is a moment; an OpenSim CoordinateActuator on a translation is a force.
  std::string unit = "N m";
  for (const CoordinateActuator& ca : model.actuators())
    if (u.size() && ca.name == a.problem.reserves[ju].name)
      for (const JointStep& step : ca.joint.joint.steps)
        if (step.coordinate == ca.coordinate && step.kind == JointStep::Kind::kTranslation) unit = "N";
  if (peak > 1e-6)
    reserves << std::fixed << std::setprecision(4) << peak << " " << unit << " at most (" << a.problem.reserves[ju].name
             << ", t = " << std::setprecision(2) << mot.time[tu] << " s); see reserves.csv";
  else
    reserves << (a.reserve_names.empty() ? "none in the problem" : "none used");
  return reserves.str();
}

/// A reverse prosthesis' impingement (summary.json's variant.impingement): how many frames
/// the implant touches the scapula (0 mm clearance) and when, or its smallest clearance.
void printImpingement(std::ostream& os, const nlohmann::json& summary) {
  if (!summary.contains("variant") || !summary["variant"].contains("impingement")) return;
  const nlohmann::json& imp = summary["variant"]["impingement"];
  const auto times = imp.value("impinged_times_s", std::vector<double>{});
  os << std::fixed << std::setprecision(2) << "impingement ";
  if (times.empty())
    os << "none: smallest implant-scapula clearance " << imp.value("min_distance_mm", 0.0)
       << " mm at t = " << imp.value("min_distance_time_s", 0.0) << " s";
  else
    os << times.size() << " of " << summary.value("frames", 0) << " frames at 0 mm clearance (humeral component on the "
       << "scapular neck or pillar), t = " << *std::min_element(times.begin(), times.end()) << " to "
       << *std::max_element(times.begin(), times.end()) << " s";
  os << "; see impingement.csv\n";
}

void printPeaks(std::ostream& os, const SharingAnalysis& a, int segments, bool body_mass_known) {
  std::vector<int> order(segments);
  for (int i = 0; i < segments; ++i) order[i] = i;
  const Eigen::VectorXd& peak = a.summary.peak_tendon_force_N;
  std::sort(order.begin(), order.end(), [&](int x, int y) { return peak[x] > peak[y]; });
  os << "largest muscle forces (peak, N):\n";
  for (int r = 0; r < std::min(5, segments); ++r)
    os << "  " << std::left << std::setw(8) << a.segment_names[order[r]] << std::right << std::setw(9) << peak[order[r]]
       << "\n";
  os << "peak joint reactions (" << (body_mass_known ? "% body weight" : "N; no body mass given") << "):\n";
  for (std::size_t k = 0; k < a.joint_names.size(); ++k)
    if (a.joint_kinds[k] != "weld")
      os << "  " << std::left << std::setw(8) << a.joint_names[k] << std::right << std::setw(9)
         << a.reactionMagnitude(static_cast<int>(k)).maxCoeff() / (body_mass_known ? a.body_weight_N / 100.0 : 1.0)
         << "\n";
}

/// What the lexicographic refinement of the reserves did (SolverOptions::refine_reserves).
void printReserveRefinement(std::ostream& os, const SharingAnalysis& a) {
  const SharingSolution& sol = a.solution;
  if (sol.reserve_refinement == ReserveRefinement::kNotNeeded) return;
  const double slack = SolverOptions{}.reserve_refinement_slack;  // analyseSharing keeps the default
  if (sol.reserve_refinement == ReserveRefinement::kAdopted) {
    os << "note        reserves in use: solved lexicographically, the reserves at their least, then the muscles' "
          "optimum with the reserves held within "
       << std::defaultfloat << slack << std::fixed << " N m of them\n";
  } else {
    os << "note        the lexicographic solve of the reserves did not reach optimal; the weighted solve is kept\n";
  }
}

}  // namespace

void printSolveResults(std::ostream& os, const pipeline::SolveRun& run, const pipeline::WrittenResults& written,
                       const std::string& dir) {
  const SharingAnalysis& a = run.analysis;
  const motion::Motion& mot = run.prepared.motion;
  const nlohmann::json& j = written.summary;
  const std::string status = j["status"].get<std::string>();
  os << std::fixed << std::setprecision(2) << "status      " << status
     << (status == "acceptable" ? " (every frame holds its equations and bounds to tolerance; Ipopt stopped "
                                  "at its acceptable level, optimality to its looser tolerance only)"
                                : "")
     << "\n"
     << "frames      " << a.problem.frameCount() << "\n"
     << "solve time  " << a.solution.seconds() << " s (" << a.solution.iterations()
     << " Ipopt iterations, linear solver " << joined(j["linear_solver"]) << ")\n"
     << "residual    " << std::scientific << a.summary.max_equation_residual << std::fixed << " N or N m\n";
  for (const auto& note : j["linear_solver_notes"]) os << "note        " << note.get<std::string>() << "\n";
  printReserveRefinement(os, a);
  printFailedFrames(os, a, mot);
  const std::string reserves = reservesText(a, run.prepared.variant.model, mot);
  // A frame at Ipopt's acceptable level is a result, not a failure: its reserves belong
  // beside it, since a reserve is what would make a within-tolerance frame suspect.
  if (!a.acceptable_frames.empty())
    os << "acceptable  " << a.acceptable_frames.size() << " of " << a.problem.frameCount()
       << " frames within tolerance at Ipopt's acceptable level (equations and bounds hold; optimality not "
          "proven to tol); reserves "
       << reserves << "\n";
  os << "reserves    " << reserves << "\n";
  printImpingement(os, j);
  printPeaks(os, a, run.prepared.variant.model.segmentCount(), run.prepared.body_mass_known);
  os << "written to  " << dir << "\n";
  if (!written.report_path.empty()) os << "report      " << written.report_path << "\n";
}

}  // namespace girdle::cli
