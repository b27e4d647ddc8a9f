#include "report/view_geometry.hpp"

#include <cmath>
#include <set>
#include <stdexcept>

#include "geometry/path_polyline.hpp"
#include "geometry/path_state.hpp"
#include "motion/shoulder_kinematics.hpp"
#include "multibody/assembly.hpp"
#include "multibody/model.hpp"
#include "multibody/point_on_ellipsoid.hpp"
#include "multibody/workspace.hpp"
#include "optim/joint_stability.hpp"

namespace girdle::report {

namespace {

// 0.1 mm: finer than any landmark is known, coarse enough to keep a 566-frame page small.
long long tenthMm(double metres) { return std::llround(metres * 1e4); }
long long scaled(double x, double unit) { return std::llround(x / unit); }

nlohmann::json point(const Vec3& p) { return {tenthMm(p.x()), tenthMm(p.y()), tenthMm(p.z())}; }
nlohmann::json unitVector(const Vec3& v) { return {scaled(v.x(), 1e-4), scaled(v.y(), 1e-4), scaled(v.z(), 1e-4)}; }

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// Drawing chains of ISB-named landmarks per body (a name starting with '*' closes the chain):
// thorax outline IJ–PX–T8–C7 and IJ–SC; clavicle SC–CT–AC; scapula AC–TS–AI–GH triangle with
// the acromion (AC–AA) and coracoid base (GH–CB); humerus GH–HUC and the epicondyles; ulna
// EJC–US, radius RUC–RS. A chain is drawn through the landmarks of it that the body has
// (at least two).
struct Chain {
  const char* body;
  std::vector<std::string> names;
  bool closed;
};
const std::vector<Chain>& knownChains() {
  static const std::vector<Chain> chains = {
      {"Thorax", {"IJ", "PX", "T8", "C7"}, true},
      {"Thorax", {"IJ", "SC"}, false},
      {"Clavicle", {"SC", "CT", "AC"}, false},
      {"Scapula", {"AC", "TS", "AI", "GH"}, true},
      {"Scapula", {"AC", "AA"}, false},
      {"Scapula", {"GH", "CB"}, false},
      {"Humerus", {"GH", "HUC"}, false},
      {"Humerus", {"EL", "HUC", "EM"}, false},
      {"Ulna", {"EJC", "US"}, false},
      {"Radius", {"RUC", "RS"}, false},
  };
  return chains;
}

// A body without landmarks (an OpenSim model's): a stick through its joint centres at the
// reference pose, in its frame; with one joint, from it through the centre of mass (the body
// origin) to as far again, a segment whose centre of mass is about halfway.
std::vector<Vec3> jointStick(const Model& skel, int b) {
  Workspace ws(skel);
  setPositions(skel, ws, skel.referencePositions());
  const BodyFrame ground;
  auto frame = [&](int i) -> const BodyFrame& { return i < 0 ? ground : ws.frames[i]; };
  std::vector<Vec3> pts;
  for (const auto& c : skel.constraints()) {
    if (c->bodyA() == c->bodyB() || (c->bodyA() != b && c->bodyB() != b)) continue;
    if (c->kind() != "spherical" && c->kind() != "revolute" && c->kind() != "weld") continue;
    const Vec3 p_G = c->reactionPoint_G(frame(c->bodyA()), frame(c->bodyB()));
    const Vec3 p_B = ws.frames[b].R_GB.transpose() * (p_G - ws.frames[b].r_GB_G);
    bool fresh = true;
    for (const Vec3& q : pts) fresh = fresh && (q - p_B).norm() > 1e-4;
    if (fresh) pts.push_back(p_B);
  }
  if (pts.size() == 1 && pts[0].norm() > 1e-4) pts.push_back(-pts[0]);
  return pts;
}

nlohmann::json boneOutline(int body, const std::string& name, const std::vector<Vec3>& pts, bool closed) {
  nlohmann::json flat = nlohmann::json::array();
  for (const Vec3& p : pts)
    for (const auto& c : point(p)) flat.push_back(c);
  return {{"body", body}, {"name", name}, {"points", flat}, {"closed", closed && pts.size() > 2}};
}

nlohmann::json boneOutlines(const Model& skel) {
  nlohmann::json bones = nlohmann::json::array();
  for (int b = 0; b < skel.bodyCount(); ++b) {
    const std::string& body = skel.bodies()[b].name;
    auto at = [&](const std::string& n) -> const Landmark* {
      for (const Landmark& l : skel.landmarks())
        if (l.body == b && l.name == n) return &l;
      return nullptr;
    };
    bool known = false;
    for (const Chain& c : knownChains()) {
      if (body != c.body) continue;
      std::vector<Vec3> pts;
      for (const std::string& n : c.names)
        if (const Landmark* l = at(n)) pts.push_back(l->p_BL_B);
      if (pts.size() < 2) continue;
      bones.push_back(boneOutline(b, body, pts, c.closed));
      known = true;
    }
    if (known) continue;
    // Another model's body: its landmarks in order, without contact and axis points.
    std::vector<Vec3> pts;
    for (const Landmark& l : skel.landmarks()) {
      if (l.body != b || endsWith(l.name, "_proj")) continue;
      if (l.name.size() > 1 && l.name[0] == 'P' && at(l.name.substr(1))) continue;
      pts.push_back(l.p_BL_B);
    }
    if (pts.size() < 2) pts = jointStick(skel, b);
    if (pts.size() >= 2) bones.push_back(boneOutline(b, body, pts, pts.size() > 2));
  }
  return bones;
}

nlohmann::json ellipsoids(const Model& skel) {
  nlohmann::json out = nlohmann::json::array();
  std::set<std::pair<int, std::vector<long long>>> seen;  // two contact points share one rib cage
  for (const auto& c : skel.constraints()) {
    const auto* e = dynamic_cast<const PointOnEllipsoid*>(c.get());
    if (!e) continue;
    const Ellipsoid& el = e->ellipsoid();
    const std::vector<long long> key = {tenthMm(el.centre_A.x()),  tenthMm(el.centre_A.y()),
                                        tenthMm(el.centre_A.z()),  tenthMm(el.semi_axes.x()),
                                        tenthMm(el.semi_axes.y()), tenthMm(el.semi_axes.z())};
    if (!seen.insert({e->bodyA(), key}).second) continue;
    nlohmann::json axes = nlohmann::json::array();
    for (int col = 0; col < 3; ++col)
      for (const auto& v : unitVector(el.axes_A.col(col))) axes.push_back(v);
    out.push_back(
        {{"body", e->bodyA()}, {"centre", point(el.centre_A)}, {"axes", axes}, {"semi_axes", point(el.semi_axes)}});
  }
  return out;
}

std::optional<ScapularGlenoidFrame> defaultGlenoid(const MusculoskeletalModel& model) {
  try {
    return scapularGlenoidFrame(model, "Scapula", "GH");
  } catch (const std::exception&) {
    return std::nullopt;  // not a shoulder model (e.g. arm26): no glenoid to draw
  }
}

void checkShape(const Eigen::MatrixXd& m, Eigen::Index rows, Eigen::Index cols, const char* what) {
  if (m.size() != 0 && (m.rows() != rows || m.cols() != cols))
    throw std::invalid_argument(std::string("view: ") + what + " is " + std::to_string(m.rows()) + " x " +
                                std::to_string(m.cols()) + ", expected " + std::to_string(rows) + " x " +
                                std::to_string(cols));
}

/// The frame times (0.1 ms), and the humeral elevation (0.1°) if the motion has its angles.
void addTimes(const motion::Motion& motion, nlohmann::json& j) {
  const int n = motion.frames();
  nlohmann::json time = nlohmann::json::array();
  for (int k = 0; k < n; ++k) time.push_back(std::round(motion.time[k] * 1e4) / 1e4);
  j["time"] = time;
  if (motion.angles.rows() == motion::kJointAngleCount && motion.angles.cols() == n) {
    nlohmann::json e = nlohmann::json::array();
    for (int k = 0; k < n; ++k)
      e.push_back(std::round(motion.angles(motion::kHumerusElevation, k) * 1800.0 / M_PI) / 10.0);
    j["elevation_deg"] = e;
  }
}

/// The glenoid to draw (given, or the model's default if asked), in the scapula.
void addGlenoid(const MusculoskeletalModel& model, const ViewValues& values, nlohmann::json& j) {
  const std::optional<ScapularGlenoidFrame> g = values.glenoid           ? values.glenoid
                                                : values.default_glenoid ? defaultGlenoid(model)
                                                                         : std::nullopt;
  const std::optional<int> scapula = model.skeleton().findBody("Scapula");
  if (!g || !scapula) return;
  nlohmann::json ratios = nlohmann::json::array();
  for (double r : kLippittMatsenRatios) ratios.push_back(r);
  j["glenoid"] = {{"body", *scapula},
                  {"head", point(g->head_centre_B)},
                  {"centre", point(g->centre_B)},
                  {"normal", unitVector(g->normal_B)},
                  {"e0", unitVector(g->superior_B)},
                  {"e90", unitVector(g->anterior_B)},
                  {"radius", tenthMm(g->head_radius_m)},
                  {"ratios", ratios}};
}

/// Every body's origin and rotation (scaled as the paths see it) at the workspace's pose.
nlohmann::json bodyPoses(const Workspace& ws, int bodies) {
  nlohmann::json pose = nlohmann::json::array();
  for (int b = 0; b < bodies; ++b) {
    const BodyFrame& f = ws.frames[b];
    for (const auto& c : point(f.r_GB_G)) pose.push_back(c);
    const Mat3 R = f.R_GB / f.p_GB.squaredNorm();  // as the paths see it (geometry/body_poses.hpp)
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) pose.push_back(scaled(R(r, c), 1e-4));
  }
  return pose;
}

/// Each segment's polyline at frame k (0.1 mm), as differences to its last frame's where the
/// point count is the same: from one frame to the next a path moves by a few 0.1 mm, and its
/// differences take about half the characters of the coordinates.
nlohmann::json framePaths(const MusculoskeletalModel& model, const Workspace& ws, const std::vector<PathState>& states,
                          int k, std::vector<std::vector<long long>>& previous) {
  nlohmann::json frame_paths = nlohmann::json::array();
  for (int s = 0; s < model.segmentCount(); ++s) {
    std::vector<long long> coords;
    for (const Vec3& p : pathPolyline(model.segment(s).path, states[s], ws.frames))
      for (double x : {p.x(), p.y(), p.z()}) coords.push_back(tenthMm(x));
    std::vector<long long>& last = previous[static_cast<std::size_t>(s)];
    const bool delta = k > 0 && last.size() == coords.size();
    nlohmann::json line = nlohmann::json::array({delta ? 1 : 0});
    for (std::size_t i = 0; i < coords.size(); ++i) line.push_back(delta ? coords[i] - last[i] : coords[i]);
    last = std::move(coords);
    frame_paths.push_back(std::move(line));
  }
  return frame_paths;
}

/// A rows × frames table as one array per frame, in `unit` (non-finite values as 0).
nlohmann::json perFrame(const Eigen::MatrixXd& v, double unit) {
  nlohmann::json out = nlohmann::json::array();
  for (Eigen::Index k = 0; k < v.cols(); ++k) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index r = 0; r < v.rows(); ++r) row.push_back(std::isfinite(v(r, k)) ? scaled(v(r, k), unit) : 0);
    out.push_back(std::move(row));
  }
  return out;
}

}  // namespace

nlohmann::json viewGeometry(const MusculoskeletalModel& model, const motion::Motion& motion, const ViewValues& values) {
  const Model& skel = model.skeleton();
  const int n = motion.frames(), m = model.segmentCount(), nb = skel.bodyCount();
  checkShape(values.activations, m, n, "the activation table");
  checkShape(values.forces_N, m, n, "the force table");
  checkShape(values.gh_on_glenoid_N, 3, n, "the GH force");

  nlohmann::json j;
  j["format"] = "girdle-view";
  j["version"] = 1;
  j["title"] = values.title;
  j["model"] = model.name();
  addTimes(motion, j);
  nlohmann::json bodies = nlohmann::json::array();
  for (const Body& b : skel.bodies()) bodies.push_back(b.name);
  j["bodies"] = bodies;
  j["bones"] = boneOutlines(skel);
  j["ellipsoids"] = ellipsoids(skel);
  addGlenoid(model, values, j);
  nlohmann::json segments = nlohmann::json::array(), muscles = nlohmann::json::array();
  for (int s = 0; s < m; ++s) {
    segments.push_back(model.segment(s).name);
    muscles.push_back(model.segment(s).muscle);
  }
  j["segments"] = segments;
  j["muscles"] = muscles;

  // The GH joint centre per frame, where the arrow ends when there is no glenoid polygon.
  const Constraint* gh_joint = nullptr;
  for (const auto& c : skel.constraints())
    if (c->name() == "GH") gh_joint = c.get();
  const bool gh_centre = values.gh_on_glenoid_N.size() && gh_joint;
  nlohmann::json gh_at = nlohmann::json::array();
  const BodyFrame ground;
  Workspace ws(skel);
  std::vector<PathState> states;
  std::vector<std::vector<long long>> previous(static_cast<std::size_t>(m));  // each segment's last frame
  nlohmann::json poses = nlohmann::json::array(), paths = nlohmann::json::array();
  for (int k = 0; k < n; ++k) {
    setPositions(skel, ws, motion.q.col(k));
    poses.push_back(bodyPoses(ws, nb));
    if (gh_centre) {
      auto frame = [&](int i) -> const BodyFrame& { return i < 0 ? ground : ws.frames[i]; };
      gh_at.push_back(point(gh_joint->reactionPoint_G(frame(gh_joint->bodyA()), frame(gh_joint->bodyB()))));
    }
    evaluateMusclePaths(model, ws.frames, states);
    paths.push_back(framePaths(model, ws, states, k, previous));
  }
  j["pose"] = std::move(poses);
  j["paths"] = std::move(paths);
  if (values.activations.size()) j["activation"] = perFrame(values.activations, 1e-3);
  if (values.forces_N.size()) j["force"] = perFrame(values.forces_N, 1.0);
  if (values.gh_on_glenoid_N.size()) j["gh"] = perFrame(values.gh_on_glenoid_N, 1.0);
  if (gh_centre) j["gh_at"] = std::move(gh_at);
  return j;
}

Eigen::MatrixXd ghLoadOnGlenoid(const Model& skel, const Eigen::MatrixXd& on_b) {
  const std::optional<int> scapula = skel.findBody("Scapula");
  for (const auto& c : skel.constraints()) {
    if (c->name() != "GH" || !scapula || (c->bodyA() != *scapula && c->bodyB() != *scapula)) continue;
    // On B = the humerus: the glenoid gets the opposite; on B = the scapula: the force itself.
    return c->bodyB() == *scapula ? on_b : Eigen::MatrixXd(-on_b);
  }
  return {};
}

ViewValues solvedViewValues(const MusculoskeletalModel& model, const SharingAnalysis& a, std::string title) {
  ViewValues v;
  v.activations = a.solution.activations;
  v.forces_N = a.forces.tendon;
  // A solve without the polygon (--no-stability, or a reverse arthroplasty, whose limit is a
  // cone about the cup) draws none.
  if (!a.options.reverse_stability) v.glenoid = a.glenoid;
  v.default_glenoid = false;
  v.title = std::move(title);
  for (std::size_t k = 0; k < a.joint_names.size(); ++k)
    if (a.joint_names[k] == "GH")
      v.gh_on_glenoid_N =
          ghLoadOnGlenoid(model.skeleton(), a.reaction_force_N.middleRows(3 * static_cast<Eigen::Index>(k), 3));
  return v;
}

}  // namespace girdle::report
