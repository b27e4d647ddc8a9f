// A landmark trial with a gap (motion/measured_motion.hpp): the scapula markers TS and AI
// lost for 10 consecutive frames (0.5 s) of the default abduction. Every frame must come out
// on the constraints (ok, interpolated or bridged, never unassembled) and the poses in the gap
// must stay close to the motion the markers came from.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "motion/consistent_kinematics.hpp"
#include "motion/euler_angles.hpp"
#include "motion/measured_motion.hpp"

#include "marker_fixtures.hpp"
#include "quental_fixtures.hpp"

using namespace girdle;
using namespace girdle::motion;

namespace {

double rotationError(const Eigen::VectorXd& a, const Eigen::VectorXd& b, int body) {
  return relativeRotationVector(a.segment<4>(7 * body + 3), b.segment<4>(7 * body + 3)).norm();
}

constexpr double kRadToDeg = 57.29577951308232;

}  // namespace

TEST(MarkerGap, TenFramesWithoutTsAndAiStayConsistentAndClose) {
  const Model& model = test::quental();
  const Motion& ref = test::defaultAbduction();  // 141 frames, 20 Hz, 13° → 109°
  const std::vector<std::pair<std::string, std::string>> lm{
      {"Thorax", "IJ"},  {"Thorax", "PX"},  {"Thorax", "C7"},  {"Thorax", "T8"},  {"Clavicle", "SC"},
      {"Scapula", "AC"}, {"Scapula", "TS"}, {"Scapula", "AI"}, {"Humerus", "GH"}, {"Humerus", "EL"},
      {"Humerus", "EM"}, {"Ulna", "US"},    {"Radius", "RS"}};
  MarkerTable t = test::landmarkTable(model, ref, lm, "gap.trc");
  const int ts = 6, ai = 7;
  const int gap0 = 60, gap1 = 69;  // t = 3.0 s to 3.45 s, mid-elevation where the scapula moves fastest
  for (int k = gap0; k <= gap1; ++k) {
    t.xyz.row(k).segment<3>(3 * ts).setConstant(std::nan(""));
    t.xyz.row(k).segment<3>(3 * ai).setConstant(std::nan(""));
  }
  const MarkerMotion r = motionFromMarkers(model, t, MarkerMotionOptions{});
  const auto residualRow = [&](const std::string& name) {
    for (std::size_t i = 0; i < r.residuals.markers.size(); ++i)
      if (r.residuals.markers[i] == name) return static_cast<int>(i);
    return -1;
  };
  const int ts_row = residualRow("TS"), ai_row = residualRow("AI");
  ASSERT_GE(ts_row, 0);
  ASSERT_GE(ai_row, 0);
  EXPECT_EQ(r.residuals.markers.size(), lm.size() - 3);  // PX, C7, T8 register the thorax frame only
  const Motion& m = r.motion;
  ASSERT_EQ(m.frames(), ref.frames());
  EXPECT_EQ(m.count(FrameStatus::kUnassembled), 0);
  Workspace ws(model);
  const int scapula = *model.findBody("Scapula"), clavicle = *model.findBody("Clavicle"),
            humerus = *model.findBody("Humerus");
  const Vec3 clav_axis_B = (model.landmarks()[*model.findLandmark("Clavicle", "AC")].p_BL_B -
                            model.landmarks()[*model.findLandmark("Clavicle", "SC")].p_BL_B)
                               .normalized();
  double gap_clav_axis = 0.0;
  double gap_scap = 0.0, gap_clav = 0.0, gap_hum = 0.0, gap_rms = 0.0, out_scap = 0.0, out_clav = 0.0, out_rms = 0.0,
         worst_res = 0.0;
  for (int k = 0; k < m.frames(); ++k) {
    const FrameStatus s = m.status[static_cast<std::size_t>(k)];
    EXPECT_TRUE(s == FrameStatus::kOk || s == FrameStatus::kInterpolated || s == FrameStatus::kBridged)
        << "frame " << k << ": " << toString(s);
    const ConsistencyCheck c = checkFrame(model, ws, m, k);
    worst_res = std::max(worst_res, c.position_m);
    EXPECT_LT(c.position_m, 1e-10) << "frame " << k;
    EXPECT_LT(c.velocity, 1e-9) << "frame " << k;
    const double es = rotationError(m.q.col(k), ref.q.col(k), scapula);
    if (k >= gap0 && k <= gap1) {
      EXPECT_NE(s, FrameStatus::kOk) << "frame " << k << " lacks TS and AI";
      EXPECT_TRUE(std::isnan(r.residuals.error_mm(ts_row, k)));
      EXPECT_TRUE(std::isnan(r.residuals.error_mm(ai_row, k)));
      gap_scap = std::max(gap_scap, es);
      gap_clav = std::max(gap_clav, rotationError(m.q.col(k), ref.q.col(k), clavicle));
      const Vec3 axis_m = rotationMatrix(m.q.col(k).segment<4>(7 * clavicle + 3)) * clav_axis_B;
      const Vec3 axis_r = rotationMatrix(ref.q.col(k).segment<4>(7 * clavicle + 3)) * clav_axis_B;
      gap_clav_axis = std::max(gap_clav_axis, std::atan2(axis_m.cross(axis_r).norm(), axis_m.dot(axis_r)));
      gap_hum = std::max(gap_hum, rotationError(m.q.col(k), ref.q.col(k), humerus));
      gap_rms = std::max(gap_rms, r.residuals.rms_mm[k]);
    } else {
      out_scap = std::max(out_scap, es);
      out_clav = std::max(out_clav, rotationError(m.q.col(k), ref.q.col(k), clavicle));
      out_rms = std::max(out_rms, r.residuals.rms_mm[k]);
    }
  }
  std::cout << "[marker gap, TS+AI lost in frames " << gap0 << "-" << gap1 << "] statuses: ok "
            << m.count(FrameStatus::kOk) << ", interpolated " << m.count(FrameStatus::kInterpolated) << ", bridged "
            << m.count(FrameStatus::kBridged) << "; in the gap: scapula " << gap_scap * kRadToDeg << " deg, clavicle "
            << gap_clav * kRadToDeg << " deg (its SC-AC axis " << gap_clav_axis * kRadToDeg << " deg), humerus "
            << gap_hum * kRadToDeg << " deg from the truth, largest RMS of the markers present " << gap_rms
            << " mm; outside: scapula " << out_scap * kRadToDeg << " deg, largest RMS " << out_rms << " mm, clavicle "
            << out_clav * kRadToDeg << " deg; largest |Phi| " << worst_res << " m\n";
  EXPECT_EQ(m.count(FrameStatus::kOk) + m.count(FrameStatus::kInterpolated) + m.count(FrameStatus::kBridged),
            m.frames());
  // Bounds: about 5 times the measured values (scapula 0.0076°, humerus 0.0053°, clavicle
  // SC–AC axis 0.011°, RMS 0.015 mm in the gap; scapula 0.0011°, RMS 0.0025 mm outside it).
  // The clavicle's spin about its SC–AC axis is not seen by any marker (marker_fit.hpp): it
  // stays where the fit starts it and is 5° (in the gap) to 17° (elsewhere) from the
  // generator's; only its axis is checked.
  EXPECT_LT(gap_scap * kRadToDeg, 0.05);
  EXPECT_LT(gap_clav_axis * kRadToDeg, 0.1);
  EXPECT_LT(gap_hum * kRadToDeg, 0.05);
  EXPECT_LT(gap_rms, 0.1);
  EXPECT_LT(out_scap * kRadToDeg, 0.01);
  EXPECT_LT(out_rms, 0.02);
}

// Frames whose fit fails are bridged, not left as holes: the markers of frames 40-44 are moved
// 0.3 m away and the iteration cap is 8 (the other frames, warm-started, converge in a few
// steps; the displaced ones cannot). Those frames get the pose interpolated between fitted
// neighbours, put on the constraints, status bridged and an issue each (measured: 136 ok,
// the 5 displaced frames bridged, also with caps 6 and 12).
TEST(MarkerGap, FramesTheFitCannotFinishAreBridged) {
  const Model& model = test::quental();
  const Motion& ref = test::defaultAbduction();
  const std::vector<std::pair<std::string, std::string>> lm{
      {"Thorax", "IJ"},  {"Clavicle", "SC"}, {"Scapula", "AC"}, {"Scapula", "TS"}, {"Scapula", "AI"},
      {"Humerus", "GH"}, {"Humerus", "EL"},  {"Humerus", "EM"}, {"Ulna", "US"},    {"Radius", "RS"}};
  MarkerTable t = test::landmarkTable(model, ref, lm, "gap.trc");
  // Markers of frames 40-44 moved 0.3 m away.
  for (int k = 40; k <= 44; ++k)
    for (std::size_t j = 0; j < lm.size(); ++j) t.xyz(k, 3 * static_cast<Eigen::Index>(j)) += 0.3;
  MarkerMotionOptions o;
  o.fit.max_iterations = 12;
  o.cutoff_hz = 0.0;  // keep the displaced frames displaced
  const MarkerMotion r = motionFromMarkers(model, t, o);
  const Motion& m = r.motion;
  const int bridged = m.count(FrameStatus::kBridged);
  std::cout << "[bridging] ok " << m.count(FrameStatus::kOk) << ", bridged " << bridged << ", unassembled "
            << m.count(FrameStatus::kUnassembled) << "\n";
  EXPECT_EQ(m.count(FrameStatus::kUnassembled), 0);
  ASSERT_EQ(bridged, 5);
  for (int k = 40; k <= 44; ++k) EXPECT_EQ(m.status[static_cast<std::size_t>(k)], FrameStatus::kBridged) << k;
  Workspace ws(model);
  int issues = 0;
  for (int k = 0; k < m.frames(); ++k) {
    if (m.status[static_cast<std::size_t>(k)] != FrameStatus::kBridged) continue;
    EXPECT_LT(checkFrame(model, ws, m, k).position_m, 1e-10) << "frame " << k;
    EXPECT_LT(checkFrame(model, ws, m, k).velocity, 1e-9) << "frame " << k;
    for (const FrameIssue& i : m.issues)
      if (i.frame == k && i.message.find("bridged") != std::string::npos) ++issues;
    // A bridged frame lies between its neighbours: the humerus within their rotation of each other.
    const int h = *model.findBody("Humerus");
    if (k > 0 && k + 1 < m.frames())
      EXPECT_LE(rotationError(m.q.col(k), m.q.col(k - 1), h), rotationError(m.q.col(k + 1), m.q.col(k - 1), h) + 0.02)
          << "frame " << k;
  }
  EXPECT_EQ(issues, bridged);
}
