// Measured motions (motion/measured_motion.hpp): joint angles and landmark trajectories mapped
// onto the Quental model; bad frames filled and marked, never dropped.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>
#include <sstream>

#include "io/builtin_models.hpp"
#include "motion/abduction.hpp"
#include "motion/consistent_kinematics.hpp"
#include "motion/euler_angles.hpp"
#include "motion/measured_motion.hpp"

#include "marker_fixtures.hpp"
#include "quental_fixtures.hpp"

using namespace girdle;
using namespace girdle::motion;

namespace {

using test::quental;

using test::defaultAbduction;

/// The abduction's measured joint angles as a table (degrees), `columns` of them.
SampledTable angleTable(const Motion& m, const std::vector<int>& columns) {
  SampledTable t;
  t.source = "abduction.mot";
  t.in_degrees = true;
  t.time = m.time;
  t.values.resize(m.frames(), static_cast<Eigen::Index>(columns.size()));
  for (std::size_t c = 0; c < columns.size(); ++c) {
    t.columns.push_back(jointAngleNames()[static_cast<std::size_t>(columns[c])]);
    for (int k = 0; k < m.frames(); ++k) t.values(k, static_cast<Eigen::Index>(c)) = degrees(m.angles(columns[c], k));
  }
  for (int k = 0; k < m.frames(); ++k) {
    t.data_rows.push_back(k + 1);
    t.lines.push_back(k + 8);
  }
  return t;
}

std::vector<int> allAngles() {
  std::vector<int> a;
  for (int i = 0; i < kJointAngleCount; ++i) a.push_back(i);
  return a;
}

const std::vector<std::pair<std::string, std::string>> kLandmarks{
    {"Thorax", "IJ"},  {"Clavicle", "SC"}, {"Scapula", "AC"}, {"Scapula", "TS"}, {"Scapula", "AI"},
    {"Humerus", "GH"}, {"Humerus", "HUC"}, {"Ulna", "US"},    {"Radius", "RS"}};

std::string dump(const std::vector<FrameIssue>& issues) {
  std::string s;
  for (const auto& i : issues) s += "  " + i.message + "\n";
  return s;
}

double bodyRotationError(const Model& model, const Eigen::VectorXd& a, const Eigen::VectorXd& b, int body) {
  return relativeRotationVector(a.segment<4>(7 * body + 3), b.segment<4>(7 * body + 3)).norm();
}

}  // namespace

// The abduction's own joint angles, read back as a measured motion (no filter): the same poses;
// velocities from the splines of 20 Hz samples close to the exact ones.
TEST(MeasuredAngles, TheAbductionsAnglesGiveItsPoses) {
  const Model& model = quental();
  const Motion& ref = defaultAbduction();
  AngleMotionOptions o;
  o.cutoff_hz = 0.0;
  const Motion m = motionFromJointAngles(model, angleTable(ref, allAngles()), o);
  ASSERT_EQ(m.frames(), ref.frames());
  EXPECT_EQ(m.count(FrameStatus::kOk), m.frames()) << dump(m.issues);
  Workspace ws(model);
  double dq = 0.0, dv = 0.0, vmax = 0.0;
  for (int k = 0; k < m.frames(); ++k) {
    dq = std::max(dq, (m.q.col(k) - ref.q.col(k)).cwiseAbs().maxCoeff());
    dv = std::max(dv, (m.v.col(k) - ref.v.col(k)).cwiseAbs().maxCoeff());
    vmax = std::max(vmax, ref.v.col(k).cwiseAbs().maxCoeff());
    const ConsistencyCheck c = checkFrame(model, ws, m, k);
    EXPECT_LT(c.position_m, 1e-12);
    EXPECT_LT(c.velocity, 1e-12);
    EXPECT_LT(c.acceleration, 1e-12);
  }
  std::cout << "[angles] poses within " << dq << ", velocities within " << dv << " of " << vmax << "\n";
  EXPECT_LT(dq, 1e-10);
  EXPECT_LT(dv, 5e-3 * vmax);
}

// Only the humerus measured: the girdle comes from the regression, as in the generator with
// the de Groot & Brand rhythm (measured angles do not use the bone-pin rhythm; docs/motions.md §5).
TEST(MeasuredAngles, HumerusOnlyUsesTheRegressionLikeTheGenerator) {
  AbductionOptions regression;
  regression.rhythm = ShoulderRhythm::kDegroot2001;
  const Motion ref = generateAbduction(quental(), regression);
  AngleMotionOptions o;
  o.cutoff_hz = 0.0;
  const Motion m = motionFromJointAngles(quental(), angleTable(ref, {kHumerusPlane, kHumerusElevation}), o);
  double dq = 0.0;
  for (int k = 0; k < m.frames(); ++k) dq = std::max(dq, (m.q.col(k) - ref.q.col(k)).cwiseAbs().maxCoeff());
  EXPECT_LT(dq, 1e-10);
}

TEST(MeasuredAngles, NanAndNonMonotonicRowsAreFilledOrReportedNotDropped) {
  const Model& model = quental();
  const Motion& ref = defaultAbduction();
  SampledTable t = angleTable(ref, allAngles());
  // Frame 50: one NaN; frames 80 to 82: a whole gap; the last two frames: the elevation missing.
  t.values(50, kScapulaLateralRotation) = std::nan("");
  t.issues.push_back({50, 51, t.time[50], "scapula_lateral_rotation", "abduction.mot: NaN (test)"});
  for (int k = 80; k <= 82; ++k) t.values.row(k).setConstant(std::nan(""));
  t.values(139, kHumerusElevation) = t.values(140, kHumerusElevation) = std::nan("");
  AngleMotionOptions o;
  const Motion m = motionFromJointAngles(model, t, o);
  ASSERT_EQ(m.frames(), ref.frames());  // nothing dropped
  EXPECT_EQ(m.status[50], FrameStatus::kInterpolated);
  for (int k = 80; k <= 82; ++k) EXPECT_EQ(m.status[static_cast<std::size_t>(k)], FrameStatus::kInterpolated);
  EXPECT_EQ(m.status[139], FrameStatus::kExtrapolated);
  EXPECT_EQ(m.status[140], FrameStatus::kExtrapolated);
  EXPECT_EQ(m.status[0], FrameStatus::kOk);
  EXPECT_EQ(m.count(FrameStatus::kOk), ref.frames() - 6);
  bool named = false;
  for (const FrameIssue& i : m.issues)
    named = named ||
            (i.column == "humerus_elevation" && i.message.find("no valid value after frame 138") != std::string::npos);
  EXPECT_TRUE(named) << dump(m.issues);
  // Filled frames are consistent and close to the truth (a smooth 7 s motion, 6 Hz low-pass).
  Workspace ws(model);
  const int scapula = *model.findBody("Scapula");
  for (int k : {50, 80, 81, 82}) {
    EXPECT_LT(checkFrame(model, ws, m, k).position_m, 1e-12);
    EXPECT_LT(bodyRotationError(model, m.q.col(k), ref.q.col(k), scapula), radians(0.5)) << "frame " << k;
  }
  // Extrapolated frames hold the last valid elevation, at rest.
  EXPECT_NEAR(m.angles(kHumerusElevation, 140), m.angles(kHumerusElevation, 138), 1e-9);
}

TEST(MeasuredAngles, ReadFromAFileWithAMissingValue) {
  std::ostringstream mot;
  mot << "abd\nversion=1\ninDegrees=yes\nendheader\ntime\thumerus_plane\thumerus_elevation\n";
  for (int k = 0; k <= 20; ++k) {
    mot << 0.05 * k << "\t0\t";
    if (k == 7)
      mot << "nan";
    else
      mot << 20.0 + 2.0 * k;
    mot << "\n";
  }
  const SampledTable t = readAngleText(mot.str(), "abd.mot");
  const Motion m = motionFromJointAngles(quental(), t);
  ASSERT_EQ(m.frames(), 21);
  EXPECT_EQ(m.status[7], FrameStatus::kInterpolated);
  EXPECT_NEAR(degrees(m.angles(kHumerusElevation, 7)), 34.0, 0.05);
  ASSERT_FALSE(m.issues.empty());
  EXPECT_NE(m.issues[0].message.find("abd.mot line 13 (data row 8, frame 7, t = 0.35 s), column 'humerus_elevation'"),
            std::string::npos)
      << dump(m.issues);
}

// ---------------------------------------------------------------- markers

TEST(MeasuredMarkers, ExactLandmarksGiveThePosesBack) {
  const Model& model = quental();
  const Motion& ref = defaultAbduction();
  MarkerMotionOptions o;
  o.cutoff_hz = 0.0;
  const MarkerMotion r = motionFromMarkers(model, test::landmarkTable(model, ref, kLandmarks), o);
  const Motion& m = r.motion;
  ASSERT_EQ(m.frames(), ref.frames());
  EXPECT_EQ(m.count(FrameStatus::kOk), m.frames()) << dump(m.issues);
  double rms = 0.0, worst = 0.0, rot = 0.0;
  Workspace ws(model);
  for (int k = 0; k < m.frames(); ++k) {
    rms = std::max(rms, r.residuals.rms_mm[k]);
    worst = std::max(worst, r.residuals.worst_mm[k]);
    for (const char* b : {"Scapula", "Humerus", "Ulna", "Radius"})
      rot = std::max(rot, bodyRotationError(model, m.q.col(k), ref.q.col(k), *model.findBody(b)));
    const ConsistencyCheck c = checkFrame(model, ws, m, k);
    EXPECT_LT(c.position_m, 1e-11);
    EXPECT_LT(c.velocity, 1e-11);
    EXPECT_LT(c.acceleration, 1e-10);
  }
  std::cout << "[markers, exact] largest RMS " << rms << " mm, worst " << worst << " mm, body rotation error " << rot
            << " rad\n";
  EXPECT_LT(rms, 1e-6);
  EXPECT_LT(worst, 1e-6);
  EXPECT_LT(rot, 1e-8);
  EXPECT_EQ(r.residuals.markers.size(), kLandmarks.size());
  // Velocities: the derivatives of the delivered poses (central differences over frames, and
  // the exact humerus velocity of the generator; splines of 20 Hz samples in between).
  const int h = *model.findBody("Humerus");
  double dfd = 0.0, dh = 0.0, vmax = 0.0;
  for (int k = 1; k + 1 < m.frames(); ++k) {
    const Eigen::VectorXd fd =
        (poseDifference(model, m.q.col(k), m.q.col(k + 1)) - poseDifference(model, m.q.col(k), m.q.col(k - 1))) / 0.1;
    dfd = std::max(dfd, (m.v.col(k) - fd).cwiseAbs().maxCoeff());
    dh = std::max(dh, (m.v.col(k).segment<6>(6 * h) - ref.v.col(k).segment<6>(6 * h)).cwiseAbs().maxCoeff());
    vmax = std::max(vmax, ref.v.col(k).cwiseAbs().maxCoeff());
  }
  std::cout << "[markers, exact] |v - FD(frames)| " << dfd << ", humerus |v - exact| " << dh << " of " << vmax << "\n";
  EXPECT_LT(dfd, 2e-3 * vmax);
  EXPECT_LT(dh, 2e-3 * vmax);
}

// Markers in a laboratory frame with thorax markers, 1 mm noise, a marker missing in a few frames.
TEST(MeasuredMarkers, ThoraxRegistrationNoiseAndGaps) {
  const Model& model = quental();
  const Motion& ref = defaultAbduction();
  MarkerTable t = test::landmarkTable(model, ref, kLandmarks);
  // Thorax markers in the thorax frame (their ISB frame is the identity), then everything to a lab frame.
  const Vec3 px(0.02, -0.18, 0.0), c7(-0.12, 0.03, 0.0), t8(-0.14, -0.18, 0.0);
  const Mat3 R_lab = rotationAbout(Vec3(0.3, 1.0, -0.2), 1.1);
  const Vec3 o_lab(1.2, 0.9, -0.4);
  std::mt19937 rng(4);
  std::normal_distribution<double> noise(0.0, 0.001 / std::sqrt(3.0));
  const int n_lm = static_cast<int>(t.markers.size());
  Eigen::MatrixXd xyz(t.frames(), 3 * (n_lm + 3));
  for (int k = 0; k < t.frames(); ++k) {
    for (int j = 0; j < n_lm + 3; ++j) {
      Vec3 p = j < n_lm ? t.position(k, j) : (j == n_lm ? px : j == n_lm + 1 ? c7 : t8);
      if (j > 0 && j < n_lm) p += Vec3(noise(rng), noise(rng), noise(rng));
      xyz.row(k).segment<3>(3 * j) = (R_lab * p + o_lab).transpose();
    }
  }
  t.markers.insert(t.markers.end(), {"PX", "C7", "T8", "MCP2"});
  xyz.conservativeResize(Eigen::NoChange, xyz.cols() + 3);
  xyz.rightCols(3).setZero();  // MCP2: not a model landmark
  t.xyz = xyz;
  const int ts = 3;  // TS missing in frames 60–62
  for (int k = 60; k <= 62; ++k) t.xyz.row(k).segment<3>(3 * ts).setConstant(std::nan(""));
  const MarkerMotion r = motionFromMarkers(model, t, MarkerMotionOptions{});
  const Motion& m = r.motion;
  ASSERT_EQ(m.frames(), ref.frames());
  for (int k = 60; k <= 62; ++k) {
    EXPECT_EQ(m.status[static_cast<std::size_t>(k)], FrameStatus::kInterpolated) << dump(m.issues);
    EXPECT_TRUE(std::isnan(r.residuals.error_mm(ts, k)));
    EXPECT_TRUE(std::isfinite(r.residuals.rms_mm[k]));
  }
  bool aa = false;
  for (const FrameIssue& i : m.issues)
    aa = aa || (i.column == "MCP2" && i.message.find("no model landmark") != std::string::npos);
  EXPECT_TRUE(aa) << dump(m.issues);
  double rms = 0.0, worst = 0.0, rot = 0.0;
  for (int k = 0; k < m.frames(); ++k) {
    rms = std::max(rms, r.residuals.rms_mm[k]);
    worst = std::max(worst, r.residuals.worst_mm[k]);
    rot = std::max(rot, bodyRotationError(model, m.q.col(k), ref.q.col(k), *model.findBody("Humerus")));
  }
  std::cout << "[markers, 1 mm noise, lab frame] largest RMS " << rms << " mm, worst " << worst
            << " mm, humerus rotation error " << degrees(rot) << " deg\n";
  EXPECT_LT(rms, 2.0);
  EXPECT_LT(worst, 4.0);
  EXPECT_LT(degrees(rot), 1.0);
  Workspace ws(model);
  for (int k = 0; k < m.frames(); ++k) EXPECT_LT(checkFrame(model, ws, m, k).position_m, 1e-11);
}

TEST(MeasuredMarkers, IsbThoraxFrame) {
  const Mat3 R = isbThoraxFrame(Vec3::Zero(), Vec3(0.02, -0.18, 0.0), Vec3(-0.12, 0.03, 0.0), Vec3(-0.14, -0.18, 0.0));
  EXPECT_LT((R - Mat3::Identity()).cwiseAbs().maxCoeff(), 1e-12);
}

// Per-marker weights: a marker with weight 0 does not pull the fit (its residual is still
// reported); a displaced marker with a small weight pulls it less than with weight 1.
TEST(MeasuredMarkers, PerMarkerWeights) {
  const Model& model = quental();
  AbductionOptions a;
  a.duration_s = 1.0;
  const Motion ref = generateAbduction(model, a);
  MarkerTable t = test::landmarkTable(model, ref, kLandmarks);
  const int ts = 3;
  for (int k = 0; k < t.frames(); ++k) t.xyz(k, 3 * ts + 1) += 0.02;  // TS 20 mm too high
  MarkerMotionOptions o;
  o.cutoff_hz = 0.0;
  const auto worstOther = [&](const MarkerMotion& r) {
    double w = 0.0;
    for (int k = 0; k < r.motion.frames(); ++k)
      for (int m = 0; m < static_cast<int>(r.residuals.markers.size()); ++m)
        if (m != ts) w = std::max(w, r.residuals.error_mm(m, k));
    return w;
  };
  const MarkerMotion one = motionFromMarkers(model, t, o);
  o.weights["TS"] = 0.01;
  const MarkerMotion low = motionFromMarkers(model, t, o);
  o.weights["TS"] = 0.0;
  const MarkerMotion none = motionFromMarkers(model, t, o);
  std::cout << "[markers, TS displaced 20 mm] worst other marker: weight 1 " << worstOther(one) << " mm, 0.01 "
            << worstOther(low) << " mm, 0 " << worstOther(none) << " mm; TS residual with weight 0 "
            << none.residuals.error_mm(ts, 5) << " mm\n";
  EXPECT_GT(worstOther(one), 1.0);
  EXPECT_LT(worstOther(low), worstOther(one));
  EXPECT_LT(worstOther(none), 1e-6);
  EXPECT_NEAR(none.residuals.error_mm(ts, 5), 20.0, 1e-6);
}
