// `girdle motion ...`: the built-in motions and measured kinematics, written as motion files.
//   girdle motion abduction [--start-deg 13 --end-deg 109 --duration 7 --rate 20
//                            --plane coronal|scapular|flexion --plane-deg D --elbow-deg --forearm-deg
//                            --hand-mass-kg M --derivatives fitted|projected] [--out FILE]
//   girdle motion shrug     [--elevation-deg 20 --duration 4 --rate 20 --arm-deg --hand-mass-kg] [--out FILE]
//   girdle motion angles    FILE (.mot/.sto/.csv) [--cutoff-hz 6 --csv-radians] [--out FILE]
//   girdle motion markers   FILE (.trc/.csv/.sto) [--cutoff-hz 6 --csv-units mm --weight NAME=W ... --marker-map
//   A=B,...
//                           --no-thorax --clavicle-rotation ludewig2009|hold --elbow-deg E --forearm-deg F]
//                           [--out FILE --residuals FILE.csv]
//   girdle motion check     FILE [--model M --marker-locations OUT.sto]: reads a motion file back
//                           and reports it (for an .osim model, an OpenSim coordinates file).
// Each prints a summary: frames, statuses, the largest |Φ|, |Φ_v v| and |Φ_v v̇ − γ|, the ranges
// of the main DSEM angles and of the 15 ISB angles (deg), and the issues (input problems with
// their frame and column).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <numbers>
#include <optional>

#include "cli/commands.hpp"
#include "cli/option_checks.hpp"
#include "io/builtin_models.hpp"
#include "io/csv.hpp"
#include "motion/abduction.hpp"
#include "motion/consistent_kinematics.hpp"
#include "motion/euler_angles.hpp"
#include "motion/isb_angles.hpp"
#include "motion/marker_locations.hpp"
#include "motion/measured_motion.hpp"
#include "motion/motion_file.hpp"
#include "motion/opensim_motion.hpp"
#include "pipeline/named_inputs.hpp"

namespace girdle::cli {

namespace {

using namespace girdle::motion;

struct Common {
  std::string model = "quental2012";
  std::string out;
  int max_issues = 20;
};

void addCommon(CLI::App* app, Common& c) {
  app->add_option("--model", c.model, "model file or built-in model name (default quental2012)");
  app->add_option("--out", c.out, "write the motion to this .sto file")->check(writableFile());
  app->add_option("--max-issues", c.max_issues, "print at most this many issues (default 20)");
}

int report(const Model& model, const Motion& m, const Common& c, std::ostream& os) {
  Workspace ws(model);
  ConsistencyCheck worst;
  for (int k = 0; k < m.frames(); ++k) {
    if (!isConsistent(m.status[static_cast<std::size_t>(k)])) continue;
    const ConsistencyCheck f = checkFrame(model, ws, m, k);
    worst.position_m = std::max(worst.position_m, f.position_m);
    worst.velocity = std::max(worst.velocity, f.velocity);
    worst.acceleration = std::max(worst.acceleration, f.acceleration);
  }
  os << "motion: " << m.description << "\n"
     << "  frames                 " << m.frames();
  if (m.frames() > 0) os << "  (t = " << m.time[0] << " to " << m.time[m.frames() - 1] << " s)";
  os << "\n  status                 ";
  for (FrameStatus s : {FrameStatus::kOk, FrameStatus::kInterpolated, FrameStatus::kExtrapolated, FrameStatus::kBridged,
                        FrameStatus::kUnassembled})
    os << toString(s) << " " << m.count(s) << "  ";
  os << "\n"
     << std::scientific << std::setprecision(2) << "  max |Phi|              " << worst.position_m
     << " m   (consistent frames)\n"
     << "  max |Phi_v v|          " << worst.velocity << "\n"
     << "  max |Phi_v vdot - gam| " << worst.acceleration << "\n"
     << std::defaultfloat << std::setprecision(6);
  if (m.angles.rows() == kJointAngleCount && m.frames() > 0) {
    const auto range = [&](const char* name, int i) {
      os << "  " << name << degrees(m.angles.row(i).minCoeff()) << " to " << degrees(m.angles.row(i).maxCoeff())
         << " deg (first frame " << degrees(m.angles(i, 0)) << ", last " << degrees(m.angles(i, m.frames() - 1))
         << ")\n";
    };
    range("humeral elevation      ", kHumerusElevation);
    range("scapular lat. rotation ", kScapulaLateralRotation);
    range("clavicle elevation     ", kClavicleElevation);
  }
  // ISB angles of the poses (motion/isb_angles.hpp), for shoulder models. Each is unwrapped
  // along the frames (±360° steps removed) so that its range is that of the continuous path.
  Eigen::MatrixXd isb = isbAngleMatrixIfShoulder(model, m.q);
  if (isb.rows() == kIsbAngleCount && m.frames() > 0) {
    unwrapAlongFrames(isb);
    os << "  ISB angles (Wu 2005; SC, AC, ST Y-X-Z, HT, GH Y-X-Y; scapula frame AC, Ludewig 2009; unwrapped), deg:\n";
    for (int i = 0; i < kIsbAngleCount; ++i)
      os << "    " << std::left << std::setw(20) << isbAngleNames()[static_cast<std::size_t>(i)] << std::right
         << degrees(isb.row(i).minCoeff()) << " to " << degrees(isb.row(i).maxCoeff()) << " (first frame "
         << degrees(isb(i, 0)) << ", last " << degrees(isb(i, m.frames() - 1)) << ")\n";
  }
  for (const PointMass& l : m.loads)
    os << "  load                   " << l.name << ": " << l.mass_kg << " kg on " << l.body << " at ("
       << l.p_B.transpose() << ") m\n";
  if (!m.issues.empty()) {
    os << "  issues                 " << m.issues.size() << "\n";
    int shown = 0;
    for (const FrameIssue& i : m.issues) {
      if (shown++ == c.max_issues) {
        os << "    ... " << m.issues.size() - static_cast<std::size_t>(c.max_issues) << " more\n";
        break;
      }
      os << "    " << i.message << "\n";
    }
  }
  if (!c.out.empty()) {
    writeMotion(c.out, model, m);
    os << "  written                " << c.out << "\n";
  }
  return 0;
}

DerivativeMethod parseDerivatives(const std::string& s) {
  if (s == "fitted") return DerivativeMethod::kFittedPath;
  if (s == "projected") return DerivativeMethod::kProjectedPrescribed;
  throw MotionError("--derivatives must be 'fitted' or 'projected', got '" + s + "'");
}

struct AbductionCli {
  Common c;
  AbductionOptions o;
  std::string plane = "coronal", derivatives = "fitted", rhythm = "ludewig2009", humerus_axial = "reference";
  std::optional<double> plane_deg, elbow_deg, forearm_deg;
  double hand_mass_kg = 0.0;
};

struct ShrugCli {
  Common c;
  ShrugOptions o;
  std::optional<double> arm_deg, elbow_deg, forearm_deg;
  double hand_mass_kg = 0.0;
};

struct AnglesCli {
  Common c;
  std::string file;
  AngleMotionOptions o;
  bool csv_radians = false;
};

struct MarkersCli {
  Common c;
  std::string file, residuals;
  MarkerMotionOptions o;
  std::string csv_units = "m";
  std::vector<std::string> weights;
  std::string marker_map;
  bool no_thorax = false;
  std::string clavicle_rotation = "ludewig2009";
  double elbow_deg = std::numeric_limits<double>::quiet_NaN(), forearm_deg = std::numeric_limits<double>::quiet_NaN();
};

void writeResiduals(const std::string& path, const Motion& m, const MarkerResiduals& r) {
  CsvWriter out(significantDigits(10));
  out.field("time").field("status").field("rms_mm").field("worst_mm").field("worst_marker");
  for (const auto& n : r.markers) out.field(n + "_mm");
  out.endRecord();
  for (int k = 0; k < m.frames(); ++k) {
    const int w = r.worst_marker[static_cast<std::size_t>(k)];
    out.field(m.time[k]).field(toString(m.status[static_cast<std::size_t>(k)])).field(r.rms_mm[k]).field(r.worst_mm[k]);
    out.field(w >= 0 ? r.markers[static_cast<std::size_t>(w)] : std::string());
    for (Eigen::Index i = 0; i < r.error_mm.rows(); ++i) out.field(r.error_mm(i, k));
    out.endRecord();
  }
  writeFileAtomically(path, out.text());
}

}  // namespace

void addMotionCommands(CLI::App& app) {
  CLI::App* motion = app.add_subcommand("motion", "built-in motions and measured kinematics, as motion files");
  motion->require_subcommand(1);

  // abduction
  auto ab = std::make_shared<AbductionCli>();
  CLI::App* abd = motion->add_subcommand("abduction",
                                         "arm elevation (abduction, scapular plane or flexion) with a shoulder rhythm");
  addCommon(abd, ab->c);
  abd->add_option("--start-deg", ab->o.start_deg, "humeral elevation at the start (default 13)");
  abd->add_option("--end-deg", ab->o.end_deg, "humeral elevation at the end (default 109)");
  abd->add_option("--duration", ab->o.duration_s, "duration in s (default 7)");
  abd->add_option("--rate", ab->o.rate_hz, "frames per second (default 20)");
  abd->add_option("--plane", ab->plane, "coronal (default), scapular (35 deg) or flexion (90 deg)");
  abd->add_option("--rhythm", ab->rhythm,
                  "clavicle and scapula: ludewig2009 (default: bone-pin means of Ludewig et al. 2009) or degroot2001 "
                  "(the de Groot & Brand 2001 regression, as changes from the reference pose)");
  abd->add_option("--plane-deg", ab->plane_deg, "plane of elevation in deg (overrides --plane)");
  abd->add_option("--humerus-axial", ab->humerus_axial,
                  "the humerus's axial rotation: reference (default: the reference pose's) or bonepin (Ludewig et al. "
                  "2009's, from their scapulothoracic and glenohumeral means)")
      ->check(CLI::IsMember({"reference", "bonepin"}));
  abd->add_option("--elbow-deg", ab->elbow_deg, "elbow flexion in deg (default: the reference pose's, 85.2)");
  abd->add_option("--forearm-deg", ab->forearm_deg, "forearm rotation in deg (default: the reference pose's)");
  abd->add_option("--hand-mass-kg", ab->hand_mass_kg, "mass held in the hand (kg, default 0)");
  abd->add_option("--derivatives", ab->derivatives,
                  "fitted (default: derivatives of the delivered poses) or projected");
  registerAction(abd, [ab] {
    pipeline::requireKnownModel(ab->c.model);
    const Model model = loadModel(ab->c.model);
    AbductionOptions o = ab->o;
    o.plane = parseElevationPlane(ab->plane);
    o.rhythm = parseShoulderRhythm(ab->rhythm);
    o.humerus_axial = ab->humerus_axial == "bonepin" ? AbductionOptions::HumerusAxial::kBonepin
                                                     : AbductionOptions::HumerusAxial::kReference;
    o.plane_deg = ab->plane_deg;
    o.elbow_deg = ab->elbow_deg;
    o.forearm_deg = ab->forearm_deg;
    o.load.mass_kg = ab->hand_mass_kg;
    o.kinematics.derivatives = parseDerivatives(ab->derivatives);
    return report(model, generateAbduction(model, o), ab->c, std::cout);
  });

  // shrug
  auto sh = std::make_shared<ShrugCli>();
  CLI::App* shr = motion->add_subcommand("shrug", "shoulder shrug with the arm still");
  addCommon(shr, sh->c);
  shr->add_option("--elevation-deg", sh->o.elevation_deg, "rise of the clavicle elevation (deg, default 20)");
  shr->add_option("--duration", sh->o.duration_s, "duration in s (default 4)");
  shr->add_option("--rate", sh->o.rate_hz, "frames per second (default 20)");
  shr->add_option("--arm-deg", sh->arm_deg, "humeral elevation in the coronal plane (default: the reference pose)");
  shr->add_option("--elbow-deg", sh->elbow_deg, "elbow flexion in deg");
  shr->add_option("--forearm-deg", sh->forearm_deg, "forearm rotation in deg");
  shr->add_option("--hand-mass-kg", sh->hand_mass_kg, "mass held in the hand (kg, default 0)");
  registerAction(shr, [sh] {
    pipeline::requireKnownModel(sh->c.model);
    const Model model = loadModel(sh->c.model);
    ShrugOptions o = sh->o;
    o.arm_elevation_deg = sh->arm_deg;
    o.elbow_deg = sh->elbow_deg;
    o.forearm_deg = sh->forearm_deg;
    o.load.mass_kg = sh->hand_mass_kg;
    return report(model, generateShrug(model, o), sh->c, std::cout);
  });

  // measured joint angles
  auto an = std::make_shared<AnglesCli>();
  CLI::App* ang = motion->add_subcommand("angles", "a motion from measured joint angles (.mot, .sto, .csv)");
  addCommon(ang, an->c);
  ang->add_option("FILE", an->file, "joint-angle table")->required();
  ang->add_option("--cutoff-hz", an->o.cutoff_hz, "zero-lag Butterworth low-pass cut-off (Hz, default 6; 0 = none)");
  ang->add_flag("--csv-radians", an->csv_radians, "CSV angles are in radians (default degrees)");
  registerAction(ang, [an] {
    pipeline::requireKnownModel(an->c.model);
    const Model model = loadModel(an->c.model);
    AngleReadOptions ro;
    ro.csv_in_degrees = !an->csv_radians;
    return report(model, motionFromJointAngles(model, readAngleFile(an->file, ro), an->o), an->c, std::cout);
  });

  // measured markers
  auto mk = std::make_shared<MarkersCli>();
  CLI::App* mar = motion->add_subcommand(
      "markers", "a motion from landmark trajectories (.trc, .csv, OpenSim marker-locations .sto)");
  addCommon(mar, mk->c);
  mar->add_option("FILE", mk->file, "marker trajectories")->required();
  mar->add_option("--cutoff-hz", mk->o.cutoff_hz, "zero-lag Butterworth low-pass cut-off (Hz, default 6; 0 = none)");
  mar->add_option("--csv-units", mk->csv_units, "units of CSV coordinates: m (default), cm or mm");
  mar->add_option("--weight", mk->weights, "marker weight NAME=W (repeatable; default 1)");
  mar->add_option("--marker-map", mk->marker_map, "rename markers OLD=NEW,... (e.g. US2=US,RS2=RS)");
  mar->add_flag("--no-thorax", mk->no_thorax, "do not build the thorax frame from IJ, PX, C7, T8");
  mar->add_option("--clavicle-rotation", mk->clavicle_rotation,
                  "the clavicle's axial rotation, which SC and AC cannot see: ludewig2009 (default: the bone-pin mean "
                  "at the frame's elevation) or hold (kept from frame to frame)");
  addForearmHoldOptions(mar, mk->elbow_deg, mk->forearm_deg);
  mar->add_option("--residuals", mk->residuals, "write the per-frame marker residuals (mm) to this CSV file")
      ->check(writableFile());
  registerAction(mar, [mk] {
    pipeline::requireKnownModel(mk->c.model);
    const Model model = loadModel(mk->c.model);
    MarkerReadOptions ro;
    ro.csv_units_to_m = mk->csv_units == "mm" ? 1e-3 : mk->csv_units == "cm" ? 1e-2 : mk->csv_units == "m" ? 1.0 : -1.0;
    if (ro.csv_units_to_m < 0) throw MotionError("--csv-units must be m, cm or mm");
    MarkerMotionOptions o = mk->o;
    o.thorax_from_markers = !mk->no_thorax;
    o.clavicle_rotation = parseClavicleRotation(mk->clavicle_rotation);
    o.elbow_hold = mk->elbow_deg * M_PI / 180.0;
    o.forearm_hold = mk->forearm_deg * M_PI / 180.0;
    for (const auto& w : mk->weights) {
      const auto eq = w.find('=');
      if (eq == std::string::npos) throw MotionError("--weight expects NAME=W, got '" + w + "'");
      o.weights[w.substr(0, eq)] = std::stod(w.substr(eq + 1));
    }
    MarkerTable table = readMarkerFile(mk->file, ro);
    renameMarkers(table, parseMarkerMap(mk->marker_map));
    const MarkerMotion r = motionFromMarkers(model, table, o);
    double rms = 0.0, worst = 0.0;
    std::vector<double> per_frame;
    for (int k = 0; k < r.motion.frames(); ++k) {
      if (std::isfinite(r.residuals.rms_mm[k])) {
        rms = std::max(rms, r.residuals.rms_mm[k]);
        per_frame.push_back(r.residuals.rms_mm[k]);
      }
      if (std::isfinite(r.residuals.worst_mm[k])) worst = std::max(worst, r.residuals.worst_mm[k]);
    }
    std::sort(per_frame.begin(), per_frame.end());
    const double median = per_frame.empty() ? std::nan("") : per_frame[per_frame.size() / 2];
    std::cout << "marker residuals: " << r.residuals.markers.size() << " model markers, median per-frame RMS " << median
              << " mm, largest " << rms << " mm, worst marker " << worst << " mm\n";
    if (!mk->residuals.empty()) writeResiduals(mk->residuals, r.motion, r.residuals);
    return report(model, r.motion, mk->c, std::cout);
  });

  // check a motion file
  struct CheckOptions {
    Common c;
    std::string file, marker_locations;
  };
  auto ck = std::make_shared<CheckOptions>();
  CLI::App* chk = motion->add_subcommand("check", "read a motion file back and report it");
  chk->add_option("FILE", ck->file, "motion file (.sto); with an .osim model an OpenSim coordinates file (.mot/.sto)")
      ->required();
  chk->add_option("--model", ck->c.model, "model (default quental2012) or an OpenSim model (.osim)");
  chk->add_option("--marker-locations", ck->marker_locations,
                  "write every marker's (landmark's) position in ground at every frame to this .sto "
                  "(OpenSim's _ik_model_marker_locations layout: NAME_tx NAME_ty NAME_tz, m)")
      ->check(writableFile());
  registerAction(chk, [ck] {
    pipeline::requireKnownModel(ck->c.model);
    Common c = ck->c;
    c.out.clear();
    const bool osim = isOsimFile(c.model);
    const OsimModel imported = osim ? readOsimFile(c.model) : OsimModel{};
    const Model model = osim ? imported.model : loadModel(c.model);
    const Motion m =
        osim ? openSimCoordinateMotion(imported, readStorage(ck->file), {}, ck->file) : readMotion(ck->file, model);
    const int code = report(model, m, c, std::cout);
    if (!ck->marker_locations.empty()) {
      writeStorage(ck->marker_locations, markerLocations(model, m), "marker locations of " + model.name());
      std::cout << "  marker locations       " << ck->marker_locations << " (" << model.landmarks().size()
                << " markers)\n";
    }
    return code;
  });
}

}  // namespace girdle::cli
