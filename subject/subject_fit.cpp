#include "subject/subject_fit.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "io/text.hpp"
#include "motion/abduction.hpp"
#include "motion/elbow_range.hpp"
#include "multibody/assembly.hpp"
#include "multibody/kinematic_analysis.hpp"
#include "multibody/workspace.hpp"
#include "muscles/path_length_range.hpp"
#include "muscles/working_range.hpp"
#include "variants/anthropometric_scaling.hpp"

namespace girdle::subject {

using motion::MarkerTable;
using motion::MotionError;
using variants::ModelDocument;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Plausibility of a measured GH centre in the scapula frame (a glenohumeral translation of a
// few millimetres is physiological; more is a marker that does not follow the scapula); the
// largest distance from the scaled model's GH is SubjectFitOptions::gh_max_shift_m.
constexpr double kMaxGhScatter_m = 0.005;

std::string num(double x, int precision = 4) {
  std::ostringstream s;
  s.precision(precision);
  s << x;
  return s.str();
}

double median(std::vector<double> v) {
  if (v.empty()) return kNaN;
  const auto mid = v.begin() + static_cast<long>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

/// Positions (n × 3, NaN = missing) of a marker of the table, or of the midpoint the model's
/// composite names stand for (AC from ACv/ACd, EJC from EL/EM, SJC from US/RS).
class Tracks {
 public:
  explicit Tracks(const MarkerTable& t) : t_(t) {}

  Eigen::MatrixX3d get(const std::string& name) const {
    if (const int i = t_.find(name, true); i >= 0) return t_.xyz.middleCols(3 * i, 3);
    if (name == "AC") return mid("ACv", "ACd");
    if (name == "EJC") return mid("EL", "EM");
    if (name == "SJC") return mid("US", "RS");
    return Eigen::MatrixX3d::Constant(t_.frames(), 3, kNaN);
  }
  bool has(const std::string& name) const { return get(name).array().isFinite().rowwise().all().any(); }
  std::string describe(const std::string& name) const {
    if (t_.find(name, true) >= 0) return name;
    if (name == "AC") return "AC (midpoint of ACv, ACd)";
    if (name == "EJC") return "EJC (midpoint of EL, EM)";
    if (name == "SJC") return "SJC (midpoint of US, RS)";
    return name;
  }

 private:
  Eigen::MatrixX3d mid(const std::string& a, const std::string& b) const {
    const int i = t_.find(a, true), j = t_.find(b, true);
    if (i < 0 || j < 0) return Eigen::MatrixX3d::Constant(t_.frames(), 3, kNaN);
    return 0.5 * (t_.xyz.middleCols(3 * i, 3) + t_.xyz.middleCols(3 * j, 3));
  }
  const MarkerTable& t_;
};

double medianDistance(const Eigen::MatrixX3d& a, const Eigen::MatrixX3d& b) {
  std::vector<double> d;
  for (Eigen::Index k = 0; k < a.rows(); ++k)
    if (a.row(k).allFinite() && b.row(k).allFinite()) d.push_back((a.row(k) - b.row(k)).norm());
  return median(d);
}

/// Origin AC, z from TS to AC, x normal to the AC–TS–AI plane, y = z × x (columns).
Mat3 triangleFrame(const Vec3& ac, const Vec3& ts, const Vec3& ai) {
  const Vec3 z = (ac - ts).normalized();
  const Vec3 x = (ai - ac).cross(z).normalized();
  Mat3 R;
  R << x, z.cross(x), z;
  return R;
}

/// Landmark positions of the model at its reference pose (global), by composite name as Tracks.
class ModelPoints {
 public:
  explicit ModelPoints(const MusculoskeletalModel& m) : model_(m.skeleton()), ws_(model_) {
    setPositions(model_, ws_, model_.referencePositions());
  }
  std::optional<Vec3> get(const std::string& name) const {
    static const std::vector<std::pair<std::string, std::vector<std::pair<const char*, const char*>>>> table = {
        {"IJ", {{"Thorax", "IJ"}}},
        {"PX", {{"Thorax", "PX"}}},
        {"C7", {{"Thorax", "C7"}}},
        {"T8", {{"Thorax", "T8"}}},
        {"SC", {{"Clavicle", "SC"}}},
        {"AC", {{"Scapula", "AC"}}},
        {"TS", {{"Scapula", "TS"}}},
        {"AI", {{"Scapula", "AI"}}},
        {"GH", {{"Humerus", "GH"}}},
        {"EJC", {{"Humerus", "HUC"}}},
        {"SJC", {{"Ulna", "US"}, {"Radius", "RS"}}}};
    for (const auto& [n, parts] : table) {
      if (n != name) continue;
      Vec3 sum = Vec3::Zero();
      for (const auto& [body, lm] : parts) {
        const auto b = model_.findBody(body);
        const auto l = model_.findLandmark(body, lm);
        if (!b || !l) return std::nullopt;
        sum += ws_.frames[static_cast<std::size_t>(*b)].pointToGlobal(model_.landmarks()[*l].p_BL_B);
      }
      return Vec3(sum / static_cast<double>(parts.size()));
    }
    return std::nullopt;
  }

 private:
  const Model& model_;
  Workspace ws_;
};

struct SegmentSpec {
  const char* segment;
  std::vector<std::string> bodies;
  std::vector<std::pair<const char*, const char*>> pairs;
};

const std::vector<SegmentSpec>& segmentSpecs() {
  static const std::vector<SegmentSpec> specs = {
      {"thorax",
       {"Thorax", "RibCage"},
       {{"IJ", "PX"}, {"IJ", "C7"}, {"IJ", "T8"}, {"PX", "C7"}, {"PX", "T8"}, {"C7", "T8"}}},
      {"clavicle", {"Clavicle"}, {{"SC", "AC"}}},
      {"scapula", {"Scapula"}, {{"AC", "TS"}, {"AC", "AI"}, {"TS", "AI"}}},
      {"humerus", {"Humerus"}, {{"GH", "EJC"}}},
      {"forearm", {"Ulna", "Radius"}, {{"EJC", "SJC"}}}};
  return specs;
}

std::vector<SegmentScale> measureScales(const Tracks& tracks, const ModelPoints& model,
                                        std::vector<std::string>& notes) {
  std::vector<SegmentScale> out;
  double log_sum = 0.0;
  int measured = 0;
  for (const SegmentSpec& s : segmentSpecs()) {
    SegmentScale sc{s.segment, s.bodies, 1.0, "", false};
    double meas = 0.0, mod = 0.0;
    for (const auto& [a, b] : s.pairs) {
      const auto pa = model.get(a), pb = model.get(b);
      const double d = medianDistance(tracks.get(a), tracks.get(b));
      if (!pa || !pb || !std::isfinite(d)) continue;
      meas += d;
      mod += (*pa - *pb).norm();
      sc.from += (sc.from.empty() ? "" : ", ") + tracks.describe(a) + "-" + tracks.describe(b) + " " + num(1e3 * d, 4) +
                 " mm (model " + num(1e3 * (*pa - *pb).norm(), 4) + ")";
    }
    if (mod > 0.0) {
      sc.factor = meas / mod;
      sc.measured = true;
      log_sum += std::log(sc.factor);
      ++measured;
    }
    out.push_back(sc);
  }
  if (measured == 0) throw MotionError("subject fit: the file has none of the landmark pairs that scale a segment");
  const double mean = std::exp(log_sum / measured);
  for (SegmentScale& s : out)
    if (!s.measured) {
      s.factor = mean;
      s.from = "the file lacks its landmarks: the geometric mean of the measured factors";
      notes.push_back("segment " + s.segment +
                      ": the file has none of its landmark pairs; scaled by the geometric mean " + num(mean) +
                      " of the measured segments");
    }
  return out;
}

/// Per-frame scapula triangles (frames with AC, TS, AI): origin and axes.
struct Triangle {
  int frame;
  Vec3 ac;
  Mat3 R;
};
std::vector<Triangle> triangles(const Tracks& t) {
  const Eigen::MatrixX3d ac = t.get("AC"), ts = t.get("TS"), ai = t.get("AI");
  std::vector<Triangle> out;
  for (Eigen::Index k = 0; k < ac.rows(); ++k)
    if (ac.row(k).allFinite() && ts.row(k).allFinite() && ai.row(k).allFinite())
      out.push_back({static_cast<int>(k), ac.row(k).transpose(),
                     triangleFrame(ac.row(k).transpose(), ts.row(k).transpose(), ai.row(k).transpose())});
  return out;
}

Mat3 modelTriangle(const ModelDocument& doc) {
  return triangleFrame(doc.landmark("Scapula", "AC"), doc.landmark("Scapula", "TS"), doc.landmark("Scapula", "AI"));
}

/// The median of each coordinate.
Vec3 medianPoint(const std::vector<Vec3>& points) {
  std::vector<double> c[3];
  for (const Vec3& p : points)
    for (int a = 0; a < 3; ++a) c[a].push_back(p[a]);
  return Vec3(median(c[0]), median(c[1]), median(c[2]));
}

std::vector<Vec3> finiteRows(const Eigen::MatrixX3d& track) {
  std::vector<Vec3> out;
  for (Eigen::Index k = 0; k < track.rows(); ++k)
    if (track.row(k).allFinite()) out.push_back(track.row(k).transpose());
  return out;
}

/// The SC joint's thorax point at the measured SC (in the thorax frame the markers define).
void placeSternoclavicularJoint(ModelDocument& doc, const Tracks& tracks, SubjectFit& fit) {
  if (!tracks.has("SC") || !doc.hasLandmark("Thorax", "SC")) {
    fit.notes.push_back("SC: no SC marker; the scaled model's SC joint is kept");
    return;
  }
  const ModelDocument before = doc.clone();
  const Vec3 sc = medianPoint(finiteRows(tracks.get("SC")));
  fit.sc_shift_mm = 1e3 * (sc - doc.landmark("Thorax", "SC")).norm();
  doc.setLandmark("Thorax", "SC", sc);
  doc.replaceBodies(before, [](const std::string&) { return 1.0; });
}

/// The scapula's TS and AI at the subject's: the measured AC–TS–AI triangle (median over the
/// frames, in its own frame) laid onto the model's triangle frame; each contact point keeps its
/// offset from the landmark it is the projection of (TS_proj from TS, AI_proj from AI).
void reshapeScapula(ModelDocument& doc, const Tracks& tracks, SubjectFit& fit) {
  std::vector<double> ts_z, ai_y, ai_z;
  const Eigen::MatrixX3d ts = tracks.get("TS"), ai = tracks.get("AI");
  for (const Triangle& t : triangles(tracks)) {
    const Vec3 lt = t.R.transpose() * (ts.row(t.frame).transpose() - t.ac);
    const Vec3 la = t.R.transpose() * (ai.row(t.frame).transpose() - t.ac);
    ts_z.push_back(lt.z());
    ai_y.push_back(la.y());
    ai_z.push_back(la.z());
  }
  if (ts_z.empty()) {
    fit.notes.push_back("scapula: no frame has AC, TS and AI; the scaled scapula's shape is kept");
    return;
  }
  const Mat3 Rm = modelTriangle(doc);
  const Vec3 ac = doc.landmark("Scapula", "AC");
  const Vec3 ts_new = ac + Rm * Vec3(0.0, 0.0, median(ts_z));
  const Vec3 ai_new = ac + Rm * Vec3(0.0, median(ai_y), median(ai_z));
  const Vec3 d_ts = ts_new - doc.landmark("Scapula", "TS"), d_ai = ai_new - doc.landmark("Scapula", "AI");
  for (const auto& [proj, d] : {std::pair<const char*, Vec3>{"TS_proj", d_ts}, {"AI_proj", d_ai}})
    if (doc.hasLandmark("Scapula", proj)) doc.setLandmark("Scapula", proj, doc.landmark("Scapula", proj) + d);
  doc.setLandmark("Scapula", "TS", ts_new);
  doc.setLandmark("Scapula", "AI", ai_new);
  fit.scapula_reshape_mm = 1e3 * std::max(d_ts.norm(), d_ai.norm());
}

void placeGlenohumeralCentre(ModelDocument& doc, const Tracks& tracks, double max_shift_m, SubjectFit& fit) {
  const Eigen::MatrixX3d gh = tracks.get("GH");
  std::vector<Vec3> locals;  // GH in the measured triangle frame, per frame
  for (const Triangle& tri : triangles(tracks))
    if (gh.row(tri.frame).allFinite()) locals.push_back(tri.R.transpose() * (gh.row(tri.frame).transpose() - tri.ac));
  if (locals.empty() || !doc.hasLandmark("Scapula", "GH")) {
    fit.gh_source = "scaled model (the file has no GH marker with AC, TS and AI in one frame; no regression applied)";
    fit.notes.push_back("GH: no GH marker; the scaled model's GH centre is kept");
    return;
  }
  const Vec3 local = medianPoint(locals);
  double scatter = 0.0;
  for (const Vec3& l : locals) scatter += (l - local).squaredNorm();
  scatter = std::sqrt(scatter / static_cast<double>(locals.size()));
  const Vec3 gh_B = doc.landmark("Scapula", "AC") + modelTriangle(doc) * local;
  const double shift = (gh_B - doc.landmark("Scapula", "GH")).norm();
  const std::string figures = "median over " + std::to_string(locals.size()) +
                              " frames, in the scapula's AC-TS-AI frame: " + num(1e3 * shift) +
                              " mm from the scaled model's GH, scatter " + num(1e3 * scatter) + " mm RMS";
  // A GH marker is an estimate itself (a regression or a functional fit in the lab's software):
  // it moves the joint only if it is fixed in the scapula and near where anatomy puts it.
  if (shift > max_shift_m || scatter > kMaxGhScatter_m) {
    fit.gh_source = "scaled model (the GH marker is not used: " + figures + ", limits " + num(1e3 * max_shift_m) +
                    " and " + num(1e3 * kMaxGhScatter_m) + " mm)";
    fit.notes.push_back("GH: the file's GH marker is not a plausible scapula-fixed centre (" + figures +
                        "); the scaled model's GH centre is kept and the marker is not fitted (weight 0): give "
                        "`girdle motion markers` --weight GH=0 for this subject's trials");
    fit.marker_weights["GH"] = 0.0;
    return;
  }
  const ModelDocument before = doc.clone();
  fit.gh_shift_mm = 1e3 * shift;
  doc.setLandmark("Scapula", "GH", gh_B);
  doc.replaceBodies(before, [](const std::string&) { return 1.0; });
  fit.gh_source = "GH marker (" + figures + ")";
}

Vec3 contactPoint(const ModelDocument& doc, const YAML::Node& c) {
  const YAML::Node p = c["point"];
  return p.IsScalar() ? doc.landmark(c["point_body"].as<std::string>(), p.as<std::string>()) : variants::readVec3(p);
}

void refitEllipsoid(ModelDocument& doc, const Tracks& trial, const EllipsoidFitOptions& options, SubjectFit& fit) {
  YAML::Node contacts = doc.root()["contacts"];
  if (!contacts || contacts.size() == 0) {
    fit.notes.push_back("ellipsoid: the model has no scapulothoracic contact; nothing refitted");
    return;
  }
  const YAML::Node first = contacts[0];
  const std::string body = first["ellipsoid_body"].as<std::string>();
  const Vec3 c0 = variants::readVec3(first["ellipsoid"]["centre_m"]);
  const Vec3 a0 = variants::readVec3(first["ellipsoid"]["semi_axes_m"]);
  Mat3 E = Mat3::Identity();  // ellipsoid axes in the body frame (columns)
  if (const YAML::Node ax = first["ellipsoid"]["axes"])
    E << variants::readVec3(ax["x"]), variants::readVec3(ax["y"]), variants::readVec3(ax["z"]);
  for (const YAML::Node& c : contacts)
    if (c["ellipsoid_body"].as<std::string>() != body ||
        (variants::readVec3(c["ellipsoid"]["centre_m"]) - c0).norm() > 1e-12 ||
        (variants::readVec3(c["ellipsoid"]["semi_axes_m"]) - a0).norm() > 1e-12)
      throw MotionError("subject fit: the model's contacts are on different ellipsoids; refitting needs one");
  // Contact points in the model's scapula triangle frame, carried by the measured triangles.
  const Mat3 Rm = modelTriangle(doc);
  const Vec3 ac_B = doc.landmark("Scapula", "AC");
  std::vector<Vec3> local;
  for (const YAML::Node& c : contacts) {
    if (c["point_body"].as<std::string>() != "Scapula")
      throw MotionError("subject fit: contact " + c["name"].as<std::string>() + " is not on the Scapula");
    local.push_back(Rm.transpose() * (contactPoint(doc, c) - ac_B));
  }
  const Vec3 r_A = doc.position(body);
  const Mat3 R_GA = doc.rotation(body);
  const std::vector<Triangle> tris = triangles(trial);
  Eigen::Matrix3Xd pts(3, static_cast<Eigen::Index>(tris.size() * local.size()));
  Eigen::Index col = 0;
  for (const Triangle& t : tris)
    for (const Vec3& l : local) pts.col(col++) = E.transpose() * (R_GA.transpose() * (t.ac + t.R * l - r_A));
  if (tris.empty()) {
    fit.notes.push_back("ellipsoid: no frame has AC, TS and AI; the scaled ellipsoid is kept");
    return;
  }
  fit.ellipsoid_centre0 = c0;
  fit.ellipsoid_semi_axes0 = a0;
  fit.ellipsoid = fitEllipsoid(pts, E.transpose() * c0, a0, options);
  if (!fit.ellipsoid.converged) fit.notes.push_back("ellipsoid: " + fit.ellipsoid.message);
  fit.ellipsoid.centre = E * fit.ellipsoid.centre;  // back in the body frame
  for (YAML::Node c : contacts) {
    variants::writeVec3(c["ellipsoid"]["centre_m"], fit.ellipsoid.centre);
    variants::writeVec3(c["ellipsoid"]["semi_axes_m"], fit.ellipsoid.semi_axes);
  }
}

/// Puts the reference pose back on the constraints after the edits moved the contact points
/// off the ellipsoid (the model reader requires the reference pose to be assembled): the
/// document is built with a loose joint tolerance, its reference pose projected onto the
/// constraints (kinematic_analysis.hpp, default weights: the least motion), and the projected
/// body poses written back.
void seatReferencePose(ModelDocument& doc, std::vector<std::string>& notes) {
  ModelDocument loose = doc.clone();
  loose.root()["joint_tolerance_m"] = 1.0;
  const MusculoskeletalModel m = loose.build();
  const Model& sk = m.skeleton();
  Workspace ws(sk);
  const ProjectionResult p = projectPositions(sk, ws, sk.referencePositions());
  if (!p.converged)
    throw MotionError("subject fit: the scaled model's reference pose cannot be assembled: " + p.message);
  setPositions(sk, ws, sk.referencePositions());
  std::vector<Vec3> before;
  for (int i = 0; i < sk.bodyCount(); ++i) before.push_back(ws.frames[static_cast<std::size_t>(i)].r_GB_G);
  setPositions(sk, ws, p.q);
  double moved = 0.0;
  for (int i = 0; i < sk.bodyCount(); ++i) {
    const BodyFrame& f = ws.frames[static_cast<std::size_t>(i)];
    moved = std::max(moved, (f.r_GB_G - before[static_cast<std::size_t>(i)]).norm());
    const std::string& name = sk.body(i).name;
    doc.setPosition(name, f.r_GB_G);
    YAML::Node axes = doc.body(name)["axes"];
    variants::writeVec3(axes["x"], f.R_GB.col(0));
    variants::writeVec3(axes["y"], f.R_GB.col(1));
    variants::writeVec3(axes["z"], f.R_GB.col(2));
  }
  notes.push_back("reference pose re-assembled on the subject's constraints (bodies moved by up to " +
                  num(1e3 * moved) + " mm)");
}

void writeMuscleLengths(ModelDocument& doc, const MusculoskeletalModel& rescaled) {
  for (YAML::Node m : doc.root()["muscles"]) {
    const auto i = rescaled.findSegment(m["name"].as<std::string>());
    if (!i) continue;
    const MuscleParameters& p = rescaled.segment(*i).parameters;
    m["optimal_fibre_length_m"] = p.optimal_fibre_length;
    m["tendon_slack_length_m"] = p.tendon_slack_length;
    if (m["volume_m3"]) m["volume_m3"] = p.volume;
  }
}

double medianRms(const motion::MarkerMotion& m) {
  std::vector<double> v;
  for (Eigen::Index k = 0; k < m.residuals.rms_mm.size(); ++k)
    if (std::isfinite(m.residuals.rms_mm[k])) v.push_back(m.residuals.rms_mm[k]);
  return median(v);
}

/// Where a measured marker is registered: its body and landmark name (an ISB marker under its
/// table name; ACv and ACd on the scapula as the file names them); nothing for a marker of
/// unknown body or one of the landmarks that define the skeleton.
struct RegistrationTarget {
  std::string body, landmark;
};
std::optional<RegistrationTarget> registrationTarget(const std::string& marker) {
  static const std::vector<std::string> skeleton = {"ij", "sc", "ac", "ts", "ai", "gh", "ejc", "huc", "el_em"};
  const std::string l = lower(marker);
  if (std::find(skeleton.begin(), skeleton.end(), l) != skeleton.end()) return std::nullopt;
  for (const motion::IsbMarkerBody& e : motion::isbMarkerBodies())
    if (lower(e.marker) == l) return RegistrationTarget{e.body, e.landmark};
  if (l == "acv" || l == "acd") return RegistrationTarget{"Scapula", marker};
  return std::nullopt;
}

/// `table` as read, `local` the same in the thorax frame (positions to register).
void registerMarkers(ModelDocument& doc, const MarkerTable& table, const MarkerTable& local,
                     const motion::MarkerMotionOptions& ik, SubjectFit& fit) {
  const MusculoskeletalModel model = doc.build();
  const Model& sk = model.skeleton();
  const motion::MarkerMotion mm = motion::motionFromMarkers(sk, table, ik);
  Workspace ws(sk);
  for (std::size_t i = 0; i < local.markers.size(); ++i) {
    const auto target = registrationTarget(local.markers[i]);
    if (!target) continue;
    const auto b = sk.findBody(target->body);
    if (!b) continue;
    std::vector<Vec3> in_body;
    for (int k = 0; k < local.frames(); ++k) {
      if (!motion::isConsistent(mm.motion.status[static_cast<std::size_t>(k)]) ||
          !local.present(k, static_cast<int>(i)))
        continue;
      setPositions(sk, ws, mm.motion.q.col(k));
      const BodyFrame& f = ws.frames[static_cast<std::size_t>(*b)];
      in_body.push_back(f.R_GB.transpose() * (local.position(k, static_cast<int>(i)) - f.r_GB_G));
    }
    if (in_body.empty()) continue;
    RegisteredMarker r{target->landmark, target->body, medianPoint(in_body), static_cast<int>(in_body.size()),
                       doc.hasLandmark(target->body, target->landmark)};
    doc.setLandmark(r.body, r.name, r.p_B);
    fit.registered.push_back(r);
  }
}

/// The working-range rule (muscles/working_range.hpp) over the subject's calibration motions:
/// the model's own (the default abduction and the elbow range, on the subject model) and the
/// trial, fitted on it (`trial_motion`).
void calibrateMuscles(ModelDocument& doc, const motion::Motion& trial_motion, SubjectFit& fit) {
  const MusculoskeletalModel m = doc.build();
  const Model& sk = m.skeleton();
  PathLengthRange range(m);
  const auto take = [&](const motion::Motion& mo) {
    for (int k = 0; k < mo.frames(); ++k)
      if (motion::isConsistent(mo.status[static_cast<std::size_t>(k)])) range.add(mo.q.col(k));
  };
  const motion::Motion abduction = motion::generateAbduction(sk, motion::AbductionOptions{});
  take(abduction);
  take(motion::elbowRangeMotion(sk, abduction.q.col(0)));
  take(trial_motion);
  for (YAML::Node node : doc.root()["muscles"]) {
    const auto i = m.findSegment(node["name"].as<std::string>());
    if (!i || !std::isfinite(range.min(*i))) continue;
    MuscleParameters p = m.segment(*i).parameters;
    const WorkingRangeChange c = applyWorkingRange(p, range.min(*i), range.max(*i));
    if (!c.changed) continue;
    node["optimal_fibre_length_m"] = p.optimal_fibre_length;
    node["tendon_slack_length_m"] = p.tendon_slack_length;
    if (node["volume_m3"]) node["volume_m3"] = p.volume;
    std::ostringstream d;
    d << m.segment(*i).name << " l~ " << num(c.lo_before, 3) << "-" << num(c.hi_before, 3) << " -> "
      << num(c.lo_after, 3) << "-" << num(c.hi_after, 3)
      << (c.steps ? " (tendon shift and " + std::to_string(c.steps) + " steps of 2 %)" : " (tendon shift)")
      << (c.upper_only ? ", the range is wider than the window: only its upper bound enforced" : "");
    fit.muscles_adjusted.push_back(d.str());
  }
}

}  // namespace

SubjectFit fitSubject(const MarkerTable& trial, const MarkerTable* static_trial, const SubjectFitOptions& o) {
  if (!(o.body_mass_kg > 0.0)) throw MotionError("subject fit: the body mass must be positive (--body-mass-kg)");
  SubjectFit fit{ModelDocument::load(o.base_model)};
  fit.mass_factor = o.body_mass_kg / o.base_body_mass_kg;
  ModelDocument& doc = fit.model;
  const MusculoskeletalModel base = doc.build();
  const MarkerTable& scaling_table = static_trial ? *static_trial : trial;

  bool reg_trial = false, reg_scaling = false;
  const MarkerTable trial_T = motion::inThoraxFrame(trial, reg_trial);
  const MarkerTable scaling_T = motion::inThoraxFrame(scaling_table, reg_scaling);
  if (!reg_scaling)
    fit.notes.push_back("thorax: " + scaling_table.source +
                        " lacks IJ, PX, C7 or T8: positions taken as given, in the model's thorax frame");
  const Tracks tracks(scaling_T), trial_tracks(trial_T);
  fit.frames_used = scaling_T.frames();
  for (const char* lm : {"IJ", "PX", "C7", "T8", "SC", "AC", "TS", "AI", "GH", "EJC", "SJC"})
    if (!tracks.has(lm)) fit.notes.push_back("landmark " + tracks.describe(lm) + ": not in " + scaling_table.source);

  // 1-2. Scale.
  fit.scales = measureScales(tracks, ModelPoints(base), fit.notes);
  variants::BodyScaleFactors f;
  f.mass_factor = fit.mass_factor;
  for (const SegmentScale& s : fit.scales)
    for (const std::string& b : s.bodies) f.per_body[b] = s.factor;
  const ModelDocument unscaled = doc.clone();
  variants::scaleDocument(doc, f);
  doc.replaceBodies(unscaled, [&](const std::string& child) { return f.lengthFactor(child); });

  // 3-4. Joint centres, the scapula's shape, the ellipsoid.
  placeSternoclavicularJoint(doc, tracks, fit);
  reshapeScapula(doc, tracks, fit);
  placeGlenohumeralCentre(doc, tracks, o.gh_max_shift_m, fit);
  refitEllipsoid(doc, trial_tracks, o.ellipsoid, fit);
  seatReferencePose(doc, fit.notes);

  // 5. Muscles.
  writeMuscleLengths(doc, variants::rescaleMuscleLengths(base, doc.build()));

  // 6-8. Markers (with the weights the fit found, e.g. an implausible GH marker at 0) and muscles.
  motion::MarkerMotionOptions ik = o.ik;
  for (const auto& [name, w] : fit.marker_weights) ik.weights[name] = w;
  fit.rms_before_mm = medianRms(motion::motionFromMarkers(base.skeleton(), trial, ik));
  registerMarkers(doc, scaling_table, scaling_T, ik, fit);
  // The trial on the final skeleton (muscle parameters do not enter the fit): once, for both
  // the muscle calibration and the RMS.
  const motion::MarkerMotion trial_fit = motion::motionFromMarkers(doc.build().skeleton(), trial, ik);
  calibrateMuscles(doc, trial_fit.motion, fit);
  fit.rms_after_mm = medianRms(trial_fit);
  doc.root()["name"] = doc.root()["name"].as<std::string>() + "-subject";
  return fit;
}

std::string subjectModelText(const SubjectFit& fit, const std::string& trial_source) {
  std::ostringstream s;
  s << "# Subject model written by `girdle subject fit` from " << trial_source << "\n"
    << "# base model " << fit.model.sourceName() << "; mass factor " << num(fit.mass_factor) << "\n";
  for (const SegmentScale& sc : fit.scales)
    s << "# scale " << sc.segment << " " << num(sc.factor) << ": " << sc.from << "\n";
  s << "# GH centre: " << fit.gh_source << "\n";
  if (fit.ellipsoid.points > 0)
    s << "# rib-cage ellipsoid refitted to " << fit.ellipsoid.points << " contact-point positions: RMS "
      << num(1e3 * fit.ellipsoid.rms_m) << " mm, largest " << num(1e3 * fit.ellipsoid.max_m) << " mm\n";
  for (const RegisteredMarker& r : fit.registered)
    s << "# landmark " << r.body << "/" << r.name << " registered from " << r.frames << " frames\n";
  for (const std::string& n : fit.notes) s << "# note: " << n << "\n";
  s << "# marker RMS (median per frame): base model " << num(fit.rms_before_mm) << " mm, this model "
    << num(fit.rms_after_mm) << " mm\n";
  s << fit.model.emit();
  if (s.str().back() != '\n') s << "\n";
  return s.str();
}

}  // namespace girdle::subject
