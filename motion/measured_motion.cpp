#include "motion/measured_motion.hpp"

#include "motion/clavicle_rotation_prior.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>

#include "io/text.hpp"
#include "motion/euler_angles.hpp"
#include "motion/forearm_hold.hpp"
#include "motion/signal.hpp"
#include "multibody/assembly.hpp"
#include "multibody/kinematic_analysis.hpp"

namespace girdle::motion {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string fmt(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

/// One smoothed, interpolated column.
struct Smoothed {
  CubicSpline spline;
  std::vector<bool> valid;
  double t_lo = 0.0, t_hi = 0.0;

  /// Value and derivatives at t. Up to `margin` outside the valid range the spline's end
  /// cubics continue it (so that central differences at the first and last valid frames see a
  /// smooth path); further out it is held at its end value, at rest.
  void at(double t, double margin, double& y, double& dy, double& ddy) const {
    if (t < t_lo - margin || t > t_hi + margin) {
      spline.evaluate(t < t_lo ? t_lo : t_hi, y, dy, ddy);
      dy = ddy = 0.0;
      return;
    }
    spline.evaluate(t, y, dy, ddy);
  }
};

bool uniformlySampled(const Eigen::VectorXd& t, double& rate) {
  const int n = static_cast<int>(t.size());
  if (n < 3) return false;
  std::vector<double> dt(static_cast<std::size_t>(n - 1));
  for (int k = 1; k < n; ++k) dt[static_cast<std::size_t>(k - 1)] = t[k] - t[k - 1];
  std::vector<double> sorted = dt;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2), sorted.end());
  const double median = sorted[sorted.size() / 2];
  rate = 1.0 / median;
  for (double d : dt)
    if (std::abs(d - median) > 0.01 * median) return false;
  return true;
}

/// Whether the low-pass filter can run: uniform sampling and a cut-off below half the sampling
/// rate (Nyquist). Otherwise one issue says why there is no filter.
bool canFilter(const Eigen::VectorXd& t, double cutoff_hz, const std::string& source, double& rate,
               std::vector<FrameIssue>& issues) {
  if (!(cutoff_hz > 0.0) || t.size() < 3) return false;
  if (!uniformlySampled(t, rate)) {
    issues.push_back({-1, -1, 0.0, "time",
                      source + ": the sampling is not uniform (time steps differ by more than 1 %): no low-pass "
                               "filter applied"});
    return false;
  }
  if (cutoff_hz >= 0.5 * rate) {
    issues.push_back({-1, -1, 0.0, "time",
                      source + ": the low-pass cut-off " + fmt(cutoff_hz) +
                          " Hz is not below half the sampling rate (" + fmt(0.5 * rate) +
                          " Hz): no low-pass filter applied (choose a lower cut-off to filter)"});
    return false;
  }
  return true;
}

/// Smooths column x (NaN = missing) of time t. Throws MotionError if no sample is valid.
Smoothed smoothColumn(const Eigen::VectorXd& t, const Eigen::VectorXd& x, double cutoff_hz, bool filter, double rate,
                      const std::string& source, const std::string& column) {
  Smoothed s;
  const int n = static_cast<int>(x.size());
  s.valid.resize(static_cast<std::size_t>(n));
  int count = 0;
  for (int k = 0; k < n; ++k) count += (s.valid[static_cast<std::size_t>(k)] = std::isfinite(x[k])) ? 1 : 0;
  if (count == 0) throw MotionError(source + ", column '" + column + "': no valid value in any frame");
  Eigen::VectorXd y = fillGapsLinear(t, x, s.valid);
  if (filter && cutoff_hz > 0.0 && n >= 3) y = butterworthLowPass(y, rate, cutoff_hz);
  Eigen::VectorXd tk(count), yk(count);
  for (int k = 0, j = 0; k < n; ++k)
    if (s.valid[static_cast<std::size_t>(k)]) {
      tk[j] = t[k];
      yk[j++] = y[k];
    }
  s.spline = CubicSpline(tk, yk);
  s.t_lo = tk[0];
  s.t_hi = tk[count - 1];
  return s;
}

/// Frame status from the columns used: interpolated inside a column's valid range, extrapolated outside.
void markFrames(const Eigen::VectorXd& t, const std::vector<const Smoothed*>& cols, std::vector<FrameStatus>& status) {
  for (int k = 0; k < t.size(); ++k)
    for (const Smoothed* c : cols) {
      if (c->valid[static_cast<std::size_t>(k)]) continue;
      FrameStatus& s = status[static_cast<std::size_t>(k)];
      const FrameStatus here =
          (t[k] < c->t_lo || t[k] > c->t_hi) ? FrameStatus::kExtrapolated : FrameStatus::kInterpolated;
      if (static_cast<int>(here) > static_cast<int>(s)) s = here;
    }
}

void unwrap(Eigen::VectorXd& x) {
  double offset = 0.0, prev = std::numeric_limits<double>::quiet_NaN();
  for (int k = 0; k < x.size(); ++k) {
    if (!std::isfinite(x[k])) continue;
    if (std::isfinite(prev)) {
      const double d = x[k] + offset - prev;
      if (d > kPi)
        offset -= 2.0 * kPi * std::round(d / (2.0 * kPi));
      else if (d < -kPi)
        offset += 2.0 * kPi * std::round(-d / (2.0 * kPi));
    }
    x[k] += offset;
    prev = x[k];
  }
}

void endIssues(const std::string& source, const std::string& column, const Smoothed& s, const Eigen::VectorXd& t,
               std::vector<FrameIssue>& issues) {
  const int n = static_cast<int>(t.size());
  int first = 0, last = n - 1;
  while (first < n && !s.valid[static_cast<std::size_t>(first)]) ++first;
  while (last >= 0 && !s.valid[static_cast<std::size_t>(last)]) --last;
  if (first > 0)
    issues.push_back({0, -1, t[0], column,
                      source + ", column '" + column + "': no valid value before frame " + std::to_string(first) +
                          " (t = " + fmt(t[first]) + " s): frames 0 to " + std::to_string(first - 1) +
                          " hold its first valid value (status extrapolated)"});
  if (last < n - 1)
    issues.push_back({last + 1, -1, t[last + 1], column,
                      source + ", column '" + column + "': no valid value after frame " + std::to_string(last) +
                          " (t = " + fmt(t[last]) + " s): frames " + std::to_string(last + 1) + " to " +
                          std::to_string(n - 1) + " hold its last valid value (status extrapolated)"});
}

void mergeStatus(std::vector<FrameStatus>& into, const std::vector<FrameStatus>& from) {
  for (std::size_t k = 0; k < into.size(); ++k)
    if (static_cast<int>(from[k]) > static_cast<int>(into[k])) into[k] = from[k];
}

/// Frames whose fit failed (status unassembled on entry to nothing: `fits[k].converged`
/// false) get the pose interpolated between the nearest fitted frames on either side (or held
/// at the one side there is), put on the constraints, and the status `bridged`; their rates
/// come from the neighbouring frames. A frame that even then cannot be assembled stays
/// `unassembled`. Each gets an issue.
void bridgeFrames(const Model& model, Workspace& ws, const MarkerTable& table, const std::vector<MarkerFitResult>& fits,
                  Motion& mo, std::vector<FrameIssue>& issues) {
  const int n = static_cast<int>(fits.size());
  const auto ok = [&](int k) { return k >= 0 && k < n && fits[static_cast<std::size_t>(k)].converged; };
  std::vector<bool> bridged(static_cast<std::size_t>(n), false);
  for (int k = 0; k < n; ++k) {
    if (ok(k)) continue;
    int before = k - 1, after = k + 1;
    while (before >= 0 && !ok(before)) --before;
    while (after < n && !ok(after)) ++after;
    const double t = table.time[k];
    std::string where = table.source + " frame " + std::to_string(k) + " (t = " + fmt(t) +
                        " s): " + fits[static_cast<std::size_t>(k)].message;
    if (before < 0 && after >= n) {
      mo.status[static_cast<std::size_t>(k)] = FrameStatus::kUnassembled;
      issues.push_back(
          {k, table.data_rows[static_cast<std::size_t>(k)], t, "", where + "; no frame of the motion could be fitted"});
      continue;
    }
    Eigen::VectorXd guess;
    if (before < 0 || after >= n) {
      guess = mo.q.col(before < 0 ? after : before);
    } else {
      const double s = (t - table.time[before]) / (table.time[after] - table.time[before]);
      guess = (1.0 - s) * mo.q.col(before) + s * mo.q.col(after);
    }
    normaliseEulerParameters(model, guess);
    const ProjectionResult p = projectPositions(model, ws, guess);
    mo.q.col(k) = p.q;
    mo.max_residual_m[k] = p.max_residual;
    if (!p.converged) {
      mo.status[static_cast<std::size_t>(k)] = FrameStatus::kUnassembled;
      issues.push_back(
          {k, table.data_rows[static_cast<std::size_t>(k)], t, "", where + "; bridging failed too: " + p.message});
      continue;
    }
    bridged[static_cast<std::size_t>(k)] = true;
    mo.status[static_cast<std::size_t>(k)] = FrameStatus::kBridged;
    issues.push_back({k, table.data_rows[static_cast<std::size_t>(k)], t, "",
                      where + "; bridged: pose " +
                          (before < 0 || after >= n ? "held at frame " + std::to_string(before < 0 ? after : before)
                                                    : "interpolated between frames " + std::to_string(before) +
                                                          " and " + std::to_string(after)) +
                          ", put on the constraints (status bridged)"});
  }
  const Eigen::VectorXd W = defaultKinematicWeights(model);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.velocityCoordinateCount());
  for (int k = 0; k < n; ++k) {
    if (!bridged[static_cast<std::size_t>(k)]) continue;
    const bool inner = k > 0 && k + 1 < n && isConsistent(mo.status[static_cast<std::size_t>(k - 1)]) &&
                       isConsistent(mo.status[static_cast<std::size_t>(k + 1)]);
    const Eigen::VectorXd q = mo.q.col(k);
    Eigen::VectorXd v, vd;
    if (inner)
      consistentRates(model, ws, q, mo.q.col(k - 1), mo.q.col(k + 1), 0.5 * (table.time[k + 1] - table.time[k - 1]), W,
                      zero, zero, v, vd);
    else
      consistentRates(model, ws, q, q, q, 1.0, W, zero, zero, v, vd);
    mo.v.col(k) = v;
    mo.vdot.col(k) = vd;
  }
}

}  // namespace

// ------------------------------------------------------------------ joint angles

namespace {

/// The file's header notes first, then its per-value issues.
std::vector<FrameIssue> fileIssues(const std::vector<std::string>& warnings,
                                   const std::vector<FrameIssue>& value_issues) {
  std::vector<FrameIssue> issues;
  for (const std::string& w : warnings) issues.push_back({-1, -1, 0.0, "", w});
  issues.insert(issues.end(), value_issues.begin(), value_issues.end());
  return issues;
}

/// The table column of each joint angle (−1: none). A column that is not a joint angle, or a
/// second one for an angle, is ignored with an issue; the humerus's plane of elevation and
/// elevation are required.
std::array<int, kJointAngleCount> jointAngleColumns(const SampledTable& table, std::vector<FrameIssue>& issues) {
  std::array<int, kJointAngleCount> col;
  col.fill(-1);
  const auto& names = jointAngleNames();
  std::string known;
  for (const auto& nm : names) known += (known.empty() ? "" : ", ") + nm;
  for (int c = 0; c < static_cast<int>(table.columns.size()); ++c) {
    const std::string l = lower(table.columns[c]);
    const auto it = std::find(names.begin(), names.end(), l);
    if (it == names.end()) {
      issues.push_back({-1, -1, 0.0, table.columns[c],
                        table.source + ", column '" + table.columns[c] + "' (column " + std::to_string(c + 2) +
                            "): not a girdle joint angle, ignored (the angles girdle reads: " + known + ")"});
      continue;
    }
    const int a = static_cast<int>(it - names.begin());
    if (col[a] >= 0) {
      issues.push_back({-1, -1, 0.0, table.columns[c],
                        table.source + ", column '" + table.columns[c] + "' (column " + std::to_string(c + 2) +
                            "): a second column for " + names[a] + ", ignored"});
      continue;
    }
    col[a] = c;
  }
  for (int a : {kHumerusPlane, kHumerusElevation})
    if (col[a] < 0)
      throw MotionError(table.source + ": no column '" + names[a] +
                        "': a joint-angle motion needs at least the humerus's plane of elevation and elevation");
  return col;
}

/// The used angle columns in radians, unwrapped and smoothed, and the frames' input status.
struct SmoothedAngles {
  std::array<Smoothed, kJointAngleCount> columns;
  std::vector<FrameStatus> input_status;
  bool filtered = false;
};

SmoothedAngles smoothAngles(const SampledTable& table, const std::array<int, kJointAngleCount>& col, double cutoff_hz,
                            std::vector<FrameIssue>& issues) {
  SmoothedAngles out;
  double rate = 0.0;
  out.filtered = canFilter(table.time, cutoff_hz, table.source, rate, issues);
  const double to_rad = table.in_degrees ? kPi / 180.0 : 1.0;
  std::vector<const Smoothed*> used;
  for (int a = 0; a < kJointAngleCount; ++a) {
    if (col[a] < 0) continue;
    Eigen::VectorXd x = table.values.col(col[a]) * to_rad;
    unwrap(x);
    out.columns[a] = smoothColumn(table.time, x, cutoff_hz, out.filtered, rate, table.source, table.columns[col[a]]);
    used.push_back(&out.columns[a]);
    endIssues(table.source, table.columns[col[a]], out.columns[a], table.time, issues);
  }
  out.input_status.assign(table.time.size(), FrameStatus::kOk);
  markFrames(table.time, used, out.input_status);
  return out;
}

/// The prescribed path of a joint-angle motion: the measured angles where the table has them;
/// the clavicle and scapula from de Groot & Brand 2001 (reference + G(Hy, Hz) − G(0, Hz_ref));
/// the reference axial orientation of the humerus, (Hy + Ha)_ref − Hy; the other angles held
/// at the reference pose's.
class JointAnglePath {
 public:
  JointAnglePath(const ShoulderKinematics& sk, const std::array<int, kJointAngleCount>& col,
                 const std::array<Smoothed, kJointAngleCount>& smoothed, const RhythmRest& rest, double margin)
      : sk_(sk),
        col_(col),
        smoothed_(smoothed),
        rest_(rest),
        margin_(margin),
        ref_(sk.referenceAngles()),
        g_rest_(deGrootBrand2001(0.0, ref_[kHumerusElevation], rest)),
        slopes_(deGrootBrand2001Slopes()) {}

  /// Whether a clavicle or scapula angle comes from the rhythm.
  bool usesRhythm() const {
    for (int i = 0; i < 6; ++i)
      if (col_[i] < 0) return true;
    return false;
  }

  PrescribedFrame operator()(double t) const {
    AngleVector a, da, dda;
    angles(t, a, da, dda);
    PrescribedFrame f;
    f.q = sk_.pose(a);
    sk_.bodyRates(a, da, dda, f.v, f.vdot);
    return f;
  }

 private:
  void angles(double t, AngleVector& a, AngleVector& da, AngleVector& dda) const {
    a = ref_;
    da.setZero();
    dda.setZero();
    for (int i = 0; i < kJointAngleCount; ++i)
      if (col_[i] >= 0) smoothed_[i].at(t, margin_, a[i], da[i], dda[i]);
    const double hy = a[kHumerusPlane], hz = a[kHumerusElevation];
    const GirdleAngles g = deGrootBrand2001(hy, hz, rest_);
    const Vec3 gc[2] = {g.clavicle - g_rest_.clavicle, g.scapula - g_rest_.scapula};
    const Vec3 sp[2] = {slopes_.clavicle_d_plane, slopes_.scapula_d_plane};
    const Vec3 se[2] = {slopes_.clavicle_d_elevation, slopes_.scapula_d_elevation};
    for (int b = 0; b < 2; ++b)
      for (int j = 0; j < 3; ++j) {
        const int i = 3 * b + j;
        if (col_[i] >= 0) continue;
        a[i] = ref_[i] + gc[b][j];
        da[i] = sp[b][j] * da[kHumerusPlane] + se[b][j] * da[kHumerusElevation];
        dda[i] = sp[b][j] * dda[kHumerusPlane] + se[b][j] * dda[kHumerusElevation];
      }
    if (col_[kHumerusAxial] < 0) {
      a[kHumerusAxial] = ref_[kHumerusPlane] + ref_[kHumerusAxial] - hy;
      da[kHumerusAxial] = -da[kHumerusPlane];
      dda[kHumerusAxial] = -dda[kHumerusPlane];
    }
  }

  const ShoulderKinematics& sk_;
  const std::array<int, kJointAngleCount>& col_;
  const std::array<Smoothed, kJointAngleCount>& smoothed_;
  const RhythmRest& rest_;
  double margin_;
  AngleVector ref_;
  GirdleAngles g_rest_;
  RhythmSlopes slopes_;
};

}  // namespace

Motion motionFromJointAngles(const Model& model, const SampledTable& table, const AngleMotionOptions& o) {
  const ShoulderKinematics sk(model);
  const int n = static_cast<int>(table.time.size());
  if (n == 0) throw MotionError(table.source + ": no frame with a valid time");
  std::vector<FrameIssue> issues = fileIssues(table.warnings, table.issues);
  const std::array<int, kJointAngleCount> col = jointAngleColumns(table, issues);
  const SmoothedAngles sm = smoothAngles(table, col, o.cutoff_hz, issues);
  const JointAnglePath path(sk, col, sm.columns, o.rest, 1.5 * o.kinematics.step_s);
  const bool regression = path.usesRhythm();
  if (regression)
    issues.push_back({-1, -1, 0.0, "",
                      table.source + ": clavicle or scapula angles missing: they follow de Groot & Brand 2001 from the "
                                     "humerus angles"});

  Motion m;
  computeMotion(
      model, [&path](double t) { return path(t); }, table.time, shoulderWeights(sk, o.weights), o.kinematics, m);
  mergeStatus(m.status, sm.input_status);
  m.angles.resize(kJointAngleCount, n);
  for (int k = 0; k < n; ++k) m.angles.col(k) = sk.angles(m.q.col(k));
  issues.insert(issues.end(), m.issues.begin(), m.issues.end());
  m.issues = issues;
  std::ostringstream d;
  d << "joint angles from " << table.source << ", low-pass " << (sm.filtered ? fmt(o.cutoff_hz) + " Hz" : "none")
    << (regression ? ", girdle from de Groot & Brand 2001" : "");
  m.description = d.str();
  return m;
}

// ------------------------------------------------------------------ markers

Mat3 isbThoraxFrame(const Vec3& IJ, const Vec3& PX, const Vec3& C7, const Vec3& T8) {
  const Vec3 lower_mid = 0.5 * (PX + T8);
  const Vec3 y = (0.5 * (IJ + C7) - lower_mid).normalized();
  const Vec3 z = (C7 - IJ).cross(lower_mid - IJ).normalized();
  const Vec3 x = y.cross(z).normalized();
  Mat3 R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return R;
}

MarkerTable inThoraxFrame(const MarkerTable& table, bool& registered) {
  MarkerTable out = table;
  const int iIJ = table.find("IJ", true), iPX = table.find("PX", true), iC7 = table.find("C7", true),
            iT8 = table.find("T8", true);
  registered = iIJ >= 0 && iPX >= 0 && iC7 >= 0 && iT8 >= 0;
  if (!registered) {
    out.issues.push_back({-1, -1, 0.0, "",
                          table.source +
                              ": not all of IJ, PX, C7, T8 are present: marker positions are taken as given, in "
                              "the model's thorax frame (origin IJ, X anterior, Y superior, Z right)"});
    return out;
  }
  for (int k = 0; k < table.frames(); ++k) {
    if (!(table.present(k, iIJ) && table.present(k, iPX) && table.present(k, iC7) && table.present(k, iT8))) {
      out.issues.push_back(
          {k, table.data_rows[static_cast<std::size_t>(k)], table.time[k], "",
           table.source + " frame " + std::to_string(k) + " (t = " + fmt(table.time[k]) +
               " s): a thorax marker (IJ, PX, C7, T8) is missing: the frame's markers cannot be put in "
               "the thorax frame and are treated as missing"});
      out.xyz.row(k).setConstant(std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    const Vec3 origin = table.position(k, iIJ);
    const Mat3 R = isbThoraxFrame(origin, table.position(k, iPX), table.position(k, iC7), table.position(k, iT8));
    for (int m = 0; m < static_cast<int>(table.markers.size()); ++m)
      out.xyz.row(k).segment<3>(3 * m) = (R.transpose() * (table.position(k, m) - origin)).transpose();
  }
  return out;
}

namespace {

/// Whether a marker is one of those that define the thorax frame besides its origin IJ.
bool definesThoraxFrame(const std::string& name) {
  const std::string l = lower(name);
  return l == "px" || l == "c7" || l == "t8";
}

/// A marker without a value in any frame is ignored as if it were not declared (the reader
/// reported it).
std::vector<bool> emptyMarkers(const MarkerTable& table) {
  std::vector<bool> empty(table.markers.size());
  for (std::size_t i = 0; i < table.markers.size(); ++i)
    empty[i] = !table.xyz.middleCols(3 * static_cast<Eigen::Index>(i), 3).array().isFinite().rowwise().all().any();
  return empty;
}

/// The table's column of a non-empty marker of that name (any case), or −1.
int findTableMarker(const MarkerTable& table, const std::vector<bool>& empty, const std::string& name) {
  for (std::size_t i = 0; i < table.markers.size(); ++i)
    if (!empty[i] && lower(table.markers[i]) == lower(name)) return static_cast<int>(i);
  return -1;
}

/// Positions per frame, registered to the thorax if asked and possible (`thorax` says so).
Eigen::MatrixXd markerPositions(const MarkerTable& table, bool thorax_from_markers, bool& thorax,
                                std::vector<FrameIssue>& issues) {
  thorax = false;
  if (!thorax_from_markers) {
    issues.push_back({-1, -1, 0.0, "",
                      table.source + ": thorax registration off: marker positions are taken as given, in the model's "
                                     "thorax frame (origin IJ, X anterior, Y superior, Z right)"});
    return table.xyz;
  }
  const MarkerTable registered = inThoraxFrame(table, thorax);
  issues.insert(issues.end(), registered.issues.begin() + static_cast<long>(table.issues.size()),
                registered.issues.end());
  return registered.xyz;
}

/// The model's default markers, with the extra ones added or replacing those of their name.
std::vector<ModelMarker> candidateMarkers(const Model& model, const std::vector<ModelMarker>& extra) {
  std::vector<ModelMarker> candidates = defaultModelMarkers(model);
  for (const ModelMarker& e : extra) {
    auto it = std::find_if(candidates.begin(), candidates.end(),
                           [&](const ModelMarker& c) { return lower(c.name) == lower(e.name); });
    if (it != candidates.end())
      *it = e;
    else
      candidates.push_back(e);
  }
  return candidates;
}

/// The weight the options give any of `names` (the last match), else `w`.
double markerWeight(const std::map<std::string, double>& weights, const std::vector<std::string>& names, double w) {
  for (const auto& [name, value] : weights)
    for (const std::string& n : names)
      if (lower(name) == lower(n)) w = value;
  return w;
}

/// The model markers to fit and their measured positions (n × 3 each).
struct FittedMarkers {
  std::vector<ModelMarker> markers;
  std::vector<Eigen::MatrixXd> columns;

  bool uses(const std::string& name) const {
    return std::any_of(markers.begin(), markers.end(),
                       [&](const ModelMarker& m) { return lower(m.name) == lower(name); });
  }
};

/// Model markers present in the table: direct ones first, then composites (a marker the file
/// lacks, as the midpoint of points it has and the model does not). Every table marker used
/// is marked in `used_table`.
FittedMarkers selectMarkers(const std::vector<ModelMarker>& candidates, const MarkerTable& table,
                            const Eigen::MatrixXd& xyz, const std::vector<bool>& empty, bool thorax,
                            const MarkerMotionOptions& o, std::vector<bool>& used_table,
                            std::vector<FrameIssue>& issues) {
  const int n = table.frames();
  FittedMarkers out;
  std::vector<const ModelMarker*> composite_targets;
  for (const ModelMarker& c : candidates) {
    if (thorax && definesThoraxFrame(c.name)) continue;  // they define the frame
    const int i = findTableMarker(table, empty, c.name);
    if (i < 0) {
      composite_targets.push_back(&c);
      continue;
    }
    used_table[static_cast<std::size_t>(i)] = true;
    ModelMarker mm = c;
    mm.weight = markerWeight(o.weights, {c.name}, c.weight);
    out.markers.push_back(mm);
    out.columns.push_back(xyz.middleCols(3 * i, 3));
  }
  for (const ModelMarker* c : composite_targets) {
    for (const CompositeMarker& comp : compositeMarkers()) {
      if (lower(comp.target) != lower(c->name) || out.uses(c->name)) continue;
      std::vector<int> parts;
      for (const std::string& p : comp.parts)
        if (const int i = findTableMarker(table, empty, p); i >= 0 && !out.uses(p)) parts.push_back(i);
      if (parts.size() != comp.parts.size()) continue;
      Eigen::MatrixXd block = Eigen::MatrixXd::Zero(n, 3);
      for (int i : parts) {
        block += xyz.middleCols(3 * i, 3) / static_cast<double>(parts.size());
        used_table[static_cast<std::size_t>(i)] = true;
      }
      ModelMarker mm = *c;
      std::vector<std::string> names = comp.parts;
      names.push_back(c->name);
      mm.weight = markerWeight(o.weights, names, c->weight);
      out.markers.push_back(mm);
      out.columns.push_back(block);
      issues.push_back({-1, -1, 0.0, c->name,
                        table.source + ": model marker " + c->name + " fitted to the midpoint of " + comp.description});
    }
  }
  return out;
}

/// One issue per table marker left unused (neither a model landmark nor a frame marker).
void reportUnusedMarkers(const MarkerTable& table, const std::vector<ModelMarker>& candidates,
                         const std::vector<bool>& used_table, const std::vector<bool>& empty, bool thorax,
                         std::vector<FrameIssue>& issues) {
  std::string model_names;
  for (const IsbMarkerBody& e : isbMarkerBodies())
    if (std::any_of(candidates.begin(), candidates.end(), [&](const ModelMarker& c) { return c.name == e.marker; }))
      model_names += (model_names.empty() ? "" : ", ") + std::string(e.marker);
  for (std::size_t i = 0; i < table.markers.size(); ++i) {
    if (used_table[i] || empty[i]) continue;
    if (thorax && definesThoraxFrame(table.markers[i])) continue;
    issues.push_back({-1, -1, 0.0, table.markers[i],
                      table.source + ", marker '" + table.markers[i] +
                          "': no model landmark of that name, ignored (the model's ISB markers: " + model_names +
                          "; rename with a marker map, or let `girdle subject fit` register it)"});
  }
}

/// The fitted markers' coordinates smoothed (three columns per marker), which frames measure
/// each marker, and the frames' input status.
struct SmoothedMarkers {
  std::vector<Smoothed> columns;
  std::vector<std::vector<bool>> measured;  // [marker][frame]
  std::vector<FrameStatus> input_status;
  bool filtered = false;

  /// The smoothed marker positions at t (3 per marker).
  Eigen::VectorXd targets(double t, double margin) const {
    Eigen::VectorXd x(static_cast<Eigen::Index>(columns.size()));
    double dy, ddy;
    for (std::size_t j = 0; j < columns.size(); ++j) columns[j].at(t, margin, x[static_cast<Eigen::Index>(j)], dy, ddy);
    return x;
  }
};

SmoothedMarkers smoothMarkers(const MarkerTable& table, const FittedMarkers& fitted, double cutoff_hz,
                              std::vector<FrameIssue>& issues) {
  const int n = table.frames();
  const std::vector<ModelMarker>& markers = fitted.markers;
  SmoothedMarkers out;
  double rate = 0.0;
  out.filtered = canFilter(table.time, cutoff_hz, table.source, rate, issues);
  out.columns.reserve(3 * markers.size());
  out.measured.assign(markers.size(), std::vector<bool>(static_cast<std::size_t>(n)));
  for (std::size_t m = 0; m < markers.size(); ++m) {
    for (int k = 0; k < n; ++k) out.measured[m][static_cast<std::size_t>(k)] = fitted.columns[m].row(k).allFinite();
    for (int a = 0; a < 3; ++a) {
      Eigen::VectorXd x = fitted.columns[m].col(a);
      for (int k = 0; k < n; ++k)
        if (!out.measured[m][static_cast<std::size_t>(k)]) x[k] = std::numeric_limits<double>::quiet_NaN();
      out.columns.push_back(
          smoothColumn(table.time, x, cutoff_hz, out.filtered, rate, table.source, markers[m].name + "_" + "xyz"[a]));
    }
    endIssues(table.source, markers[m].name, out.columns.back(), table.time, issues);
  }
  std::vector<const Smoothed*> used;
  for (const Smoothed& s : out.columns) used.push_back(&s);
  out.input_status.assign(static_cast<std::size_t>(n), FrameStatus::kOk);
  markFrames(table.time, used, out.input_status);
  return out;
}

/// The fit options with the pose targets the markers need: the clavicle's axial rotation
/// prior, and the elbow and forearm held if no fitted landmark sees them.
struct MarkerFitSetup {
  MarkerFitOptions fit;
  bool clavicle_prior = false;
  bool forearm_held = false;
};

MarkerFitSetup markerFitSetup(const Model& model, const std::vector<ModelMarker>& markers, const MarkerTable& table,
                              const MarkerMotionOptions& o, std::vector<FrameIssue>& issues) {
  MarkerFitSetup setup;
  setup.fit = o.fit;
  const auto prior = o.clavicle_rotation == ClavicleRotation::kLudewig2009 ? clavicleRotationPrior(model) : nullptr;
  setup.clavicle_prior = prior != nullptr;
  if (prior) setup.fit.pose_targets.push_back(prior);
  const auto onBody = [&](const char* name) {
    const auto b = model.findBody(name);
    return b && std::any_of(markers.begin(), markers.end(),
                            [&](const ModelMarker& m) { return m.body == *b && m.weight > 0.0; });
  };
  if (!onBody("Ulna") && !onBody("Radius")) {
    const auto hold = forearmHold(model, o.elbow_hold, o.forearm_hold);
    if (hold.size() == 2) {
      setup.fit.pose_targets.insert(setup.fit.pose_targets.end(), hold.begin(), hold.end());
      setup.forearm_held = true;
      issues.push_back(
          {-1, -1, 0.0, "",
           table.source + ": no landmark on the Ulna or the Radius (US, RS): the elbow flexion is held at " +
               fmt(hold[0]->value() * 180.0 / M_PI) + " deg and the forearm rotation at " +
               fmt(hold[1]->value() * 180.0 / M_PI) + " deg" +
               (std::isnan(o.elbow_hold) && std::isnan(o.forearm_hold) ? " (the model's reference pose)" : "")});
    }
  } else if (!std::isnan(o.elbow_hold) || !std::isnan(o.forearm_hold)) {
    issues.push_back({-1, -1, 0.0, "",
                      table.source +
                          ": the file has landmarks on the forearm: the elbow and forearm angles to hold are "
                          "not used"});
  }
  return setup;
}

/// The pose fits: a forward sweep, each frame starting from the last assembled pose; a
/// backward sweep retries what it left from the next assembled pose (a bad start is the usual
/// cause).
std::vector<MarkerFitResult> fitFrames(const Model& model, Workspace& ws, const std::vector<ModelMarker>& markers,
                                       const std::function<Eigen::VectorXd(double)>& targets,
                                       const Eigen::VectorXd& time, const MarkerFitOptions& fit) {
  const int n = static_cast<int>(time.size());
  std::vector<MarkerFitResult> fits(static_cast<std::size_t>(n));
  const auto fitAt = [&](int k, const Eigen::VectorXd& start) {
    fits[static_cast<std::size_t>(k)] = fitMarkers(model, ws, markers, targets(time[k]), start, fit);
    return fits[static_cast<std::size_t>(k)].converged;
  };
  const auto fitted = [&](int k) { return fits[static_cast<std::size_t>(k)].converged; };
  Eigen::VectorXd warm = projectPositions(model, ws, model.referencePositions()).q;
  for (int k = 0; k < n; ++k)
    if (fitAt(k, warm)) warm = fits[static_cast<std::size_t>(k)].q;
  for (int k = n - 2; k >= 0; --k)
    if (!fitted(k) && fitted(k + 1)) {
      const MarkerFitResult forward = fits[static_cast<std::size_t>(k)];
      if (!fitAt(k, fits[static_cast<std::size_t>(k + 1)].q)) fits[static_cast<std::size_t>(k)] = forward;
    }
  return fits;
}

/// The fitted poses, and their rates from the fits at t ± δ (the consistent rates nearest
/// zero, with an issue, where those do not converge).
void setFittedFrames(const Model& model, Workspace& ws, const std::vector<ModelMarker>& markers,
                     const std::function<Eigen::VectorXd(double)>& targets, const MarkerTable& table,
                     const std::vector<MarkerFitResult>& fits, const MarkerFitOptions& fit, double step_s, Motion& mo,
                     std::vector<FrameIssue>& issues) {
  const Eigen::VectorXd W = defaultKinematicWeights(model);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.velocityCoordinateCount());
  for (int k = 0; k < table.frames(); ++k) {
    const double t = table.time[k];
    const MarkerFitResult& f = fits[static_cast<std::size_t>(k)];
    mo.q.col(k) = f.q;
    mo.max_residual_m[k] = f.max_residual_m;
    if (!f.converged) continue;
    const MarkerFitResult plus = fitMarkers(model, ws, markers, targets(t + step_s), f.q, fit);
    const MarkerFitResult minus = fitMarkers(model, ws, markers, targets(t - step_s), f.q, fit);
    Eigen::VectorXd v, vd;
    if (plus.converged && minus.converged) {
      consistentRates(model, ws, f.q, minus.q, plus.q, step_s, W, zero, zero, v, vd);
    } else {
      issues.push_back({k, table.data_rows[static_cast<std::size_t>(k)], t, "",
                        table.source + " frame " + std::to_string(k) + " (t = " + fmt(t) +
                            " s): the fit at t ± δ did not converge: velocity and acceleration set to the consistent "
                            "values nearest zero"});
      consistentRates(model, ws, f.q, f.q, f.q, step_s, W, zero, zero, v, vd);
    }
    mo.v.col(k) = v;
    mo.vdot.col(k) = vd;
  }
}

/// Residuals against the markers measured in each frame; RMS and worst over the fitted ones.
MarkerResiduals markerResiduals(const Model& model, Workspace& ws, const Motion& mo, const FittedMarkers& fitted,
                                const std::vector<std::vector<bool>>& measured) {
  const std::vector<ModelMarker>& markers = fitted.markers;
  const int n = mo.frames();
  MarkerResiduals res;
  for (const auto& mk : markers) res.markers.push_back(mk.name);
  res.error_mm =
      Eigen::MatrixXd::Constant(static_cast<Eigen::Index>(markers.size()), n, std::numeric_limits<double>::quiet_NaN());
  res.rms_mm = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::quiet_NaN());
  res.worst_mm = res.rms_mm;
  res.worst_marker.assign(static_cast<std::size_t>(n), -1);
  for (int k = 0; k < n; ++k) {
    if (!isConsistent(mo.status[static_cast<std::size_t>(k)])) continue;
    setPositions(model, ws, mo.q.col(k));
    double sum = 0.0;
    int count = 0;
    for (std::size_t m = 0; m < markers.size(); ++m) {
      if (!measured[m][static_cast<std::size_t>(k)]) continue;
      const Vec3 p = ws.frames[static_cast<std::size_t>(markers[m].body)].pointToGlobal(markers[m].p_B);
      const double e = 1000.0 * (p - fitted.columns[m].row(k).transpose()).norm();
      res.error_mm(static_cast<Eigen::Index>(m), k) = e;
      if (!(markers[m].weight > 0.0)) continue;  // reported, but a marker not fitted is not in the RMS
      sum += e * e;
      ++count;
      if (res.worst_marker[static_cast<std::size_t>(k)] < 0 || e > res.worst_mm[k]) {
        res.worst_mm[k] = e;
        res.worst_marker[static_cast<std::size_t>(k)] = static_cast<int>(m);
      }
    }
    if (count > 0) res.rms_mm[k] = std::sqrt(sum / count);
  }
  return res;
}

}  // namespace

MarkerMotion motionFromMarkers(const Model& model, const MarkerTable& table, const MarkerMotionOptions& o) {
  const int n = table.frames();
  if (n == 0) throw MotionError(table.source + ": no frame with a valid time");
  std::vector<FrameIssue> issues = fileIssues(table.warnings, table.issues);
  const std::vector<bool> empty = emptyMarkers(table);
  bool thorax = false;
  const Eigen::MatrixXd xyz = markerPositions(table, o.thorax_from_markers, thorax, issues);

  const std::vector<ModelMarker> candidates = candidateMarkers(model, o.extra_markers);
  std::vector<bool> used_table(table.markers.size(), false);
  const FittedMarkers fitted = selectMarkers(candidates, table, xyz, empty, thorax, o, used_table, issues);
  reportUnusedMarkers(table, candidates, used_table, empty, thorax, issues);
  if (fitted.markers.empty()) throw MotionError(table.source + ": none of the markers has a model landmark");
  const std::vector<ModelMarker>& markers = fitted.markers;

  const SmoothedMarkers sm = smoothMarkers(table, fitted, o.cutoff_hz, issues);
  const double margin = 1.5 * o.step_s;
  const std::function<Eigen::VectorXd(double)> targets = [&sm, margin](double t) { return sm.targets(t, margin); };

  // A frame that no sweep fits is bridged between its assembled neighbours.
  MarkerMotion out;
  Motion& mo = out.motion;
  mo.resize(model, n);
  mo.time = table.time;
  Workspace ws(model);
  const MarkerFitSetup setup = markerFitSetup(model, markers, table, o, issues);
  const std::vector<MarkerFitResult> fits = fitFrames(model, ws, markers, targets, table.time, setup.fit);
  setFittedFrames(model, ws, markers, targets, table, fits, setup.fit, o.step_s, mo, issues);
  bridgeFrames(model, ws, table, fits, mo, issues);

  out.residuals = markerResiduals(model, ws, mo, fitted, sm.measured);
  mergeStatus(mo.status, sm.input_status);
  mo.angles = jointAngleMatrixIfShoulder(model, mo.q);
  mo.issues = issues;
  std::ostringstream d;
  d << "markers from " << table.source << " (" << markers.size() << " model markers), low-pass "
    << (sm.filtered ? fmt(o.cutoff_hz) + " Hz" : "none") << (thorax ? ", thorax frame from IJ, PX, C7, T8" : "")
    << (setup.clavicle_prior ? ", clavicle axial rotation from Ludewig et al. 2009" : "")
    << (setup.forearm_held ? ", elbow and forearm held (no forearm landmark)" : "");
  mo.description = d.str();
  return out;
}

}  // namespace girdle::motion
