// `girdle subject fit TRIAL [--static STATIC] --body-mass-kg M [--marker-map A=B,...] [--model BASE]
//  [--cutoff-hz 6] [--gh-max-shift-mm 20] [--elbow-deg E --forearm-deg F] --out subject.yaml [--json]`: a personalised
//  model file from ISB landmarks (subject/subject_fit.hpp).
#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/option_checks.hpp"
#include "motion/measured_input.hpp"
#include "subject/subject_fit.hpp"

namespace girdle::cli {

namespace {

struct SubjectCli {
  std::string trial, static_trial, marker_map, out;
  subject::SubjectFitOptions o;
  double gh_max_shift_mm = 20.0;
  double elbow_deg = std::numeric_limits<double>::quiet_NaN(), forearm_deg = std::numeric_limits<double>::quiet_NaN();
  bool json = false;
};

nlohmann::json vec(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json toJson(const subject::SubjectFit& f, const std::string& out) {
  nlohmann::json j;
  j["model_file"] = out;
  j["mass_factor"] = f.mass_factor;
  j["frames_used"] = f.frames_used;
  for (const auto& s : f.scales)
    j["scale_factors"][s.segment] = {
        {"factor", s.factor}, {"bodies", s.bodies}, {"measured", s.measured}, {"from", s.from}};
  j["gh_centre"] = {{"source", f.gh_source}, {"shift_mm", f.gh_shift_mm}};
  j["sc_joint_shift_mm"] = f.sc_shift_mm;
  j["scapula_reshape_mm"] = f.scapula_reshape_mm;
  j["ellipsoid"] = {{"centre_m", vec(f.ellipsoid.centre)},
                    {"semi_axes_m", vec(f.ellipsoid.semi_axes)},
                    {"scaled_centre_m", vec(f.ellipsoid_centre0)},
                    {"scaled_semi_axes_m", vec(f.ellipsoid_semi_axes0)},
                    {"points", f.ellipsoid.points},
                    {"rms_distance_mm", 1e3 * f.ellipsoid.rms_m},
                    {"max_distance_mm", 1e3 * f.ellipsoid.max_m},
                    {"converged", f.ellipsoid.converged}};
  j["registered_landmarks"] = nlohmann::json::array();
  for (const auto& r : f.registered)
    j["registered_landmarks"].push_back({{"body", r.body},
                                         {"name", r.name},
                                         {"p_B_m", vec(r.p_B)},
                                         {"frames", r.frames},
                                         {"replaced", r.replaced_estimate}});
  j["muscles_adjusted"] = f.muscles_adjusted;
  j["marker_rms_mm"] = {{"base_model", f.rms_before_mm}, {"subject_model", f.rms_after_mm}};
  j["notes"] = f.notes;
  j["marker_weights"] = f.marker_weights;
  return j;
}

void print(const subject::SubjectFit& f, const std::string& out, std::ostream& os) {
  os << "subject model " << out << " (mass factor " << f.mass_factor << ")\n  scale factors:\n";
  for (const auto& s : f.scales) os << "    " << s.segment << "  " << s.factor << "  (" << s.from << ")\n";
  os << "  SC joint moved " << f.sc_shift_mm << " mm to the measured SC; scapula TS/AI moved up to "
     << f.scapula_reshape_mm << " mm to the subject's triangle\n";
  os << "  GH centre: " << f.gh_source;
  if (f.gh_shift_mm > 0.0) os << ", moved " << f.gh_shift_mm << " mm from the scaled model's";
  os << "\n";
  if (f.ellipsoid.points > 0)
    os << "  rib-cage ellipsoid: centre (" << f.ellipsoid.centre.transpose() << ") m, semi-axes ("
       << f.ellipsoid.semi_axes.transpose() << ") m; contact points " << f.ellipsoid.points << ", RMS distance "
       << 1e3 * f.ellipsoid.rms_m << " mm, largest " << 1e3 * f.ellipsoid.max_m << " mm\n";
  for (const auto& r : f.registered)
    os << "  landmark " << r.body << "/" << r.name << (r.replaced_estimate ? " replaced" : " added") << " (" << r.frames
       << " frames)\n";
  for (const auto& m : f.muscles_adjusted) os << "  muscle " << m << "\n";
  for (const auto& n : f.notes) os << "  note: " << n << "\n";
  os << "  marker RMS (median per frame): base model " << f.rms_before_mm << " mm -> subject model " << f.rms_after_mm
     << " mm\n";
}

}  // namespace

void addSubjectCommands(CLI::App& app) {
  CLI::App* subject = app.add_subcommand("subject", "personalised models from measured landmarks");
  subject->require_subcommand(1);
  auto c = std::make_shared<SubjectCli>();
  CLI::App* fit = subject->add_subcommand("fit", "scale a model to a subject's ISB landmarks and write it");
  fit->add_option("TRIAL", c->trial, "landmark trajectories (.trc, .csv, OpenSim marker-locations .sto)")
      ->required()
      ->check(CLI::ExistingFile);
  fit->add_option("--static", c->static_trial, "static trial for the dimensions (default: the trial)")
      ->check(CLI::ExistingFile);
  fit->add_option("--body-mass-kg", c->o.body_mass_kg, "the subject's body mass (kg)")->required();
  fit->add_option("--marker-map", c->marker_map, "rename markers OLD=NEW,... (e.g. US2=US,RS2=RS)");
  fit->add_option("--model", c->o.base_model, "base model (default quental2012)");
  fit->add_option("--cutoff-hz", c->o.ik.cutoff_hz,
                  "low-pass cut-off of the landmarks for the inverse-kinematics passes (Hz, default 6; 0 = none)");
  fit->add_option("--gh-max-shift-mm", c->gh_max_shift_mm,
                  "largest distance of a GH marker from the scaled model's GH (scapula frame) for it to be taken as "
                  "the centre (mm, default 20)")
      ->check(positiveNumber());
  addForearmHoldOptions(fit, c->elbow_deg, c->forearm_deg);
  fit->add_option("--out", c->out, "the subject model file to write (.yaml)")->required()->check(writableFile());
  fit->add_flag("--json", c->json, "print one JSON object instead of the summary");
  registerAction(fit, [c] {
    const auto map = motion::parseMarkerMap(c->marker_map);
    motion::MarkerTable trial = motion::readMarkerFile(c->trial);
    motion::renameMarkers(trial, map);
    std::unique_ptr<motion::MarkerTable> st;
    if (!c->static_trial.empty()) {
      st = std::make_unique<motion::MarkerTable>(motion::readMarkerFile(c->static_trial));
      motion::renameMarkers(*st, map);
    }
    c->o.gh_max_shift_m = 1e-3 * c->gh_max_shift_mm;
    c->o.ik.elbow_hold = c->elbow_deg * M_PI / 180.0;
    c->o.ik.forearm_hold = c->forearm_deg * M_PI / 180.0;
    const subject::SubjectFit f = subject::fitSubject(trial, st.get(), c->o);
    std::ofstream out(c->out);
    out << subject::subjectModelText(f, c->trial);
    if (!out) throw std::runtime_error("cannot write " + c->out);
    if (c->json)
      std::cout << toJson(f, c->out).dump(2) << "\n";
    else
      print(f, c->out, std::cout);
    return 0;
  });
}

}  // namespace girdle::cli
