#include "motion/motion_file.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "io/text.hpp"
#include "motion/isb_angles.hpp"
#include "motion/signal.hpp"
#include "multibody/assembly.hpp"
#include "multibody/kinematic_analysis.hpp"
#include "multibody/workspace.hpp"

namespace girdle::motion {

namespace {

const char* const kPoseSuffix[7] = {"_rx", "_ry", "_rz", "_e0", "_e1", "_e2", "_e3"};
const char* const kVelocitySuffix[6] = {"_vx", "_vy", "_vz", "_wx", "_wy", "_wz"};
const char* const kAccelerationSuffix[6] = {"_ax", "_ay", "_az", "_dwx", "_dwy", "_dwz"};

double headerNumber(const std::string& text, const std::string& source, const std::string& what) {
  const auto x = parseNumber(std::string_view(text).substr(std::min(text.find_first_not_of(" \t"), text.size())));
  if (!x || !std::isfinite(*x))
    throw MotionError(source + ": header entry " + what + ": '" + text + "' is not a finite number");
  return *x;
}

std::vector<std::string> withSuffixes(const Model& model, const char* const* suffix, int count) {
  std::vector<std::string> out;
  for (const Body& b : model.bodies())
    for (int j = 0; j < count; ++j) out.push_back(b.name + suffix[j]);
  return out;
}

std::string loadLabel(const PointMass& m, char axis) { return "load_" + m.name + "_F" + axis; }

bool validLoadName(const std::string& n) {
  if (n.empty()) return false;
  for (char c : n)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  return true;
}

}  // namespace

std::vector<std::string> poseLabels(const Model& model) { return withSuffixes(model, kPoseSuffix, 7); }
std::vector<std::string> velocityLabels(const Model& model) { return withSuffixes(model, kVelocitySuffix, 6); }
std::vector<std::string> accelerationLabels(const Model& model) { return withSuffixes(model, kAccelerationSuffix, 6); }

Table motionToTable(const Model& model, const Motion& m) {
  const int n = m.frames();
  if (m.q.cols() != n || m.v.cols() != n || m.vdot.cols() != n || static_cast<int>(m.status.size()) != n ||
      m.max_residual_m.size() != n || m.q.rows() != model.positionCoordinateCount() ||
      m.v.rows() != model.velocityCoordinateCount())
    throw MotionError("motionToTable: the motion's arrays do not match its " + std::to_string(n) +
                      " frames and the model '" + model.name() + "'");
  Table t;
  t.name = "girdle motion";
  t.in_degrees = false;
  t.header["girdle_motion"] = "1";
  t.header["model"] = model.name();
  std::string d = m.description;
  for (char& c : d)
    if (c == '\n' || c == '\r') c = ' ';
  if (!d.empty()) t.header["description"] = d;
  t.header["units"] =
      "SI (m, s, rad); q = r and Euler parameters per body; v = rdot (global) and omega' (body "
      "frame); vdot = rddot (global) and omega'dot (body frame)";
  t.header["status_codes"] = "0 ok, 1 interpolated, 2 extrapolated, 3 unassembled, 4 bridged";
  t.header["frames_not_ok"] = std::to_string(n - m.count(FrameStatus::kOk));
  std::set<std::string> names;
  for (const PointMass& l : m.loads) {
    if (!validLoadName(l.name) || !names.insert(l.name).second)
      throw MotionError("motionToTable: load name '" + l.name + "' must be unique and made of letters, digits, _ or -");
    const std::string k = "load." + l.name + ".";
    t.header[k + "body"] = l.body;
    t.header[k + "point_m"] = formatNumber(l.p_B.x()) + "," + formatNumber(l.p_B.y()) + "," + formatNumber(l.p_B.z());
    t.header[k + "mass_kg"] = formatNumber(l.mass_kg);
  }

  t.labels.push_back("time");
  const auto add = [&](const std::vector<std::string>& labels) {
    t.labels.insert(t.labels.end(), labels.begin(), labels.end());
  };
  add(poseLabels(model));
  add(velocityLabels(model));
  add(accelerationLabels(model));
  const bool has_angles = m.angles.rows() == kJointAngleCount && m.angles.cols() == n;
  if (has_angles) add({jointAngleNames().begin(), jointAngleNames().end()});
  // ISB angles of the poses, for other tools (a reader ignores them); only for shoulder models.
  const Eigen::MatrixXd isb = isbAngleMatrixIfShoulder(model, m.q, ScapulaFrame::kAC);
  const bool has_isb = isb.rows() == kIsbAngleCount;
  if (has_isb) {
    add({isbAngleNames().begin(), isbAngleNames().end()});
    t.header["isb_angles"] =
        "rad; Wu et al. 2005: SC, AC, ST Euler Y-X-Z, HT, GH Y-X-Y; scapula frame AC-TS-AI "
        "(Ludewig et al. 2009); girdle docs/motions.md, ISB angles";
  }
  t.labels.push_back("status");
  t.labels.push_back("max_residual_m");
  for (const PointMass& l : m.loads)
    for (char a : {'x', 'y', 'z'}) t.labels.push_back(loadLabel(l, a));

  t.data.resize(n, static_cast<Eigen::Index>(t.labels.size()));
  for (int k = 0; k < n; ++k) {
    int c = 0;
    t.data(k, c++) = m.time[k];
    for (int j = 0; j < m.q.rows(); ++j) t.data(k, c++) = m.q(j, k);
    for (int j = 0; j < m.v.rows(); ++j) t.data(k, c++) = m.v(j, k);
    for (int j = 0; j < m.vdot.rows(); ++j) t.data(k, c++) = m.vdot(j, k);
    if (has_angles)
      for (int j = 0; j < kJointAngleCount; ++j) t.data(k, c++) = m.angles(j, k);
    if (has_isb)
      for (int j = 0; j < kIsbAngleCount; ++j) t.data(k, c++) = isb(j, k);
    t.data(k, c++) = static_cast<double>(static_cast<int>(m.status[static_cast<std::size_t>(k)]));
    t.data(k, c++) = m.max_residual_m[k];
    const std::vector<PointLoad> loads = m.pointLoads(model, k);
    for (const PointLoad& l : loads)
      for (int a = 0; a < 3; ++a) t.data(k, c++) = l.force_G[a];
  }
  return t;
}

namespace {

/// io/storage numbers the rows when a file has no time column; a motion without its times is
/// not a motion (its rates would be per row), so say so instead.
void requireTimeColumn(const Table& t, const std::string& source) {
  for (const std::string& w : t.warnings)
    if (w.find("no time column") != std::string::npos)
      throw MotionError(source +
                        ": no time column (the first column must be 'time'); a motion file needs the time of "
                        "every frame");
}

/// The header's model name (a note if it is another model's file) and description.
void readHeaderNotes(const Model& model, const Table& t, const std::string& source, Motion& m) {
  if (const auto it = t.header.find("model"); it != t.header.end() && it->second != model.name())
    m.issues.push_back(
        {-1, -1, 0.0, "",
         source + ": the file was written for model '" + it->second + "', read with model '" + model.name() + "'"});
  if (const auto it = t.header.find("description"); it != t.header.end()) m.description = it->second;
}

void readPoses(const Model& model, const Table& t, const std::string& source, Motion& m) {
  const std::vector<std::string> pl = poseLabels(model);
  for (std::size_t j = 0; j < pl.size(); ++j) {
    const auto c = t.findColumn(pl[j]);
    if (!c)
      throw MotionError(source + ": no column '" + pl[j] + "': a motion of model '" + model.name() +
                        "' needs the pose columns <Body>_rx _ry _rz _e0 _e1 _e2 _e3 of every body");
    for (int k = 0; k < t.rows(); ++k) m.q(static_cast<Eigen::Index>(j), k) = t.data(k, *c);
  }
}

/// The columns `labels` into the rows of `out`, if all are present; false if none is.
bool readBlock(const Table& t, const std::string& source, const std::vector<std::string>& labels,
               Eigen::MatrixXd& out) {
  std::vector<int> cols;
  for (const auto& l : labels)
    if (const auto c = t.findColumn(l)) cols.push_back(*c);
  if (cols.empty()) return false;
  if (cols.size() != labels.size())
    throw MotionError(source + ": some but not all of the columns " + labels.front() + " ... " + labels.back() +
                      " are present");
  for (std::size_t j = 0; j < cols.size(); ++j)
    for (int k = 0; k < t.rows(); ++k) out(static_cast<Eigen::Index>(j), k) = t.data(k, cols[j]);
  return true;
}

void readStatus(const Table& t, const std::string& source, Motion& m) {
  const auto c = t.findColumn("status");
  if (!c) return;
  for (int k = 0; k < t.rows(); ++k) {
    const double s = t.data(k, *c);
    if (!(s == 0.0 || s == 1.0 || s == 2.0 || s == 3.0 || s == 4.0))
      throw MotionError(source + ": data row " + std::to_string(k + 1) + " (frame " + std::to_string(k) +
                        "), column 'status': " + formatNumber(s) + " is not a status code (0 to 4)");
    m.status[static_cast<std::size_t>(k)] = static_cast<FrameStatus>(static_cast<int>(s));
  }
}

/// Loads from the header: load.<name>.body / .point_m / .mass_kg, in name order.
std::vector<PointMass> readLoads(const Model& model, const Table& t, const std::string& source) {
  std::map<std::string, PointMass> loads;
  for (const auto& [key, value] : t.header) {
    if (key.rfind("load.", 0) != 0) continue;
    const auto dot = key.find('.', 5);
    if (dot == std::string::npos) throw MotionError(source + ": header entry '" + key + "' is not load.<name>.<field>");
    const std::string name = key.substr(5, dot - 5), field = key.substr(dot + 1);
    PointMass& l = loads[name];
    l.name = name;
    if (field == "body") {
      if (!model.findBody(value))
        throw MotionError(source + ": header entry '" + key + "': model '" + model.name() + "' has no body '" + value +
                          "'");
      l.body = value;
    } else if (field == "mass_kg") {
      l.mass_kg = headerNumber(value, source, key);
    } else if (field == "point_m") {
      std::stringstream ss(value);
      std::string part;
      int i = 0;
      while (std::getline(ss, part, ',')) {
        if (i > 2) break;
        l.p_B[i++] = headerNumber(part, source, key);
      }
      if (i != 3) throw MotionError(source + ": header entry '" + key + "' must be x,y,z (m), got '" + value + "'");
    } else {
      throw MotionError(source + ": header entry '" + key + "': unknown load field '" + field + "'");
    }
  }
  std::vector<PointMass> out;
  for (auto& [name, l] : loads) out.push_back(l);
  return out;
}

void setAssemblyResiduals(const Model& model, Motion& m) {
  Workspace ws(model);
  Eigen::VectorXd phi;
  for (int k = 0; k < m.frames(); ++k) {
    setPositions(model, ws, m.q.col(k));
    kinematicResiduals(model, ws, phi);
    m.max_residual_m[k] = phi.size() ? phi.cwiseAbs().maxCoeff() : 0.0;
  }
}

}  // namespace

Motion motionFromTable(const Model& model, const Table& t, const std::string& source) {
  requireTimeColumn(t, source);
  Motion m;
  const int n = t.rows();
  m.resize(model, n);
  m.time = t.time();
  readHeaderNotes(model, t, source, m);
  readPoses(model, t, source, m);
  const bool has_v = readBlock(t, source, velocityLabels(model), m.v);
  const bool has_a = readBlock(t, source, accelerationLabels(model), m.vdot);
  readStatus(t, source, m);
  // Angles: read if all present, else measured below when the model allows.
  Eigen::MatrixXd angles(kJointAngleCount, n);
  const std::vector<std::string> an(jointAngleNames().begin(), jointAngleNames().end());
  const bool has_angles = readBlock(t, source, an, angles);
  m.loads = readLoads(model, t, source);

  setAssemblyResiduals(model, m);
  if (!has_v || !has_a) {
    differentiatePoses(model, m, defaultKinematicWeights(model));
    m.issues.push_back({-1, -1, 0.0, "",
                        source + ": no velocity or acceleration columns: v and v-dot computed from the poses by cubic "
                                 "splines and projected onto the constraints"});
  }
  m.angles = has_angles ? angles : jointAngleMatrixIfShoulder(model, m.q);
  return m;
}

void writeMotion(const std::string& path, const Model& model, const Motion& motion) {
  writeStorage(path, motionToTable(model, motion), "girdle motion");
}

Motion readMotion(const std::string& path, const Model& model) {
  return motionFromTable(model, readStorage(path), path);
}

void differentiatePoses(const Model& model, Motion& m, const Eigen::VectorXd& weights) {
  const int n = m.frames();
  std::vector<int> good;
  for (int k = 0; k < n; ++k)
    if (isConsistent(m.status[static_cast<std::size_t>(k)])) good.push_back(k);
  if (good.empty()) return;
  // Align quaternion signs along the path (p and −p are the same orientation).
  Eigen::MatrixXd q = m.q;
  for (int i = 0; i < model.bodyCount(); ++i)
    for (std::size_t g = 1; g < good.size(); ++g) {
      auto cur = q.col(good[g]).segment<4>(7 * i + 3);
      if (cur.dot(q.col(good[g - 1]).segment<4>(7 * i + 3)) < 0.0) cur = -cur;
    }
  Eigen::VectorXd tk(static_cast<Eigen::Index>(good.size()));
  for (std::size_t g = 0; g < good.size(); ++g) tk[static_cast<Eigen::Index>(g)] = m.time[good[g]];
  std::vector<CubicSpline> splines;
  for (int j = 0; j < q.rows(); ++j) {
    Eigen::VectorXd y(tk.size());
    for (std::size_t g = 0; g < good.size(); ++g) y[static_cast<Eigen::Index>(g)] = q(j, good[g]);
    splines.emplace_back(tk, y);
  }
  Workspace ws(model);
  for (int k = 0; k < n; ++k) {
    Eigen::VectorXd dq(q.rows()), ddq(q.rows());
    for (int j = 0; j < q.rows(); ++j) {
      double y;
      splines[static_cast<std::size_t>(j)].evaluate(m.time[k], y, dq[j], ddq[j]);
    }
    Eigen::VectorXd v(model.velocityCoordinateCount()), a(model.velocityCoordinateCount());
    for (int i = 0; i < model.bodyCount(); ++i) {
      const Vec4 p = q.col(k).segment<4>(7 * i + 3);
      const Mat34 L = matrixL(p);
      v.segment<3>(6 * i) = dq.segment<3>(7 * i);
      v.segment<3>(6 * i + 3) = 2.0 * L * dq.segment<4>(7 * i + 3);
      a.segment<3>(6 * i) = ddq.segment<3>(7 * i);
      a.segment<3>(6 * i + 3) = 2.0 * L * ddq.segment<4>(7 * i + 3);
    }
    setPositions(model, ws, m.q.col(k));
    m.v.col(k) = projectVelocities(model, ws, v, weights);
    setVelocities(model, ws, m.v.col(k));
    m.vdot.col(k) = projectAccelerations(model, ws, a, weights);
  }
}

}  // namespace girdle::motion
