// The elbow and forearm where no landmark sees them (motion/forearm_hold.hpp): held at the
// reference pose's angles or at given ones, with its gradient on the hinge; not applied when a
// landmark on the forearm is fitted.
#include <gtest/gtest.h>

#include <cmath>

#include "motion/forearm_hold.hpp"
#include "motion/measured_motion.hpp"
#include "multibody/assembly.hpp"
#include "multibody/workspace.hpp"

#include "marker_fixtures.hpp"
#include "quental_fixtures.hpp"

using namespace girdle;
using namespace girdle::motion;

namespace {

const std::vector<std::pair<std::string, std::string>> kArmless{
    {"Thorax", "IJ"},  {"Clavicle", "SC"}, {"Scapula", "AC"}, {"Scapula", "TS"},
    {"Scapula", "AI"}, {"Humerus", "GH"},  {"Humerus", "EL"}, {"Humerus", "EM"}};

bool hasIssue(const Motion& m, const std::string& text) {
  for (const auto& i : m.issues)
    if (i.message.find(text) != std::string::npos) return true;
  return false;
}

std::pair<double, double> range(const Motion& m, int angle) {
  return {m.angles.row(angle).minCoeff(), m.angles.row(angle).maxCoeff()};
}

}  // namespace

TEST(ForearmHold, GradientIsTheHingeRateOnTheHinge) {
  const Model& model = test::quental();
  const Motion& ref = test::defaultAbduction();
  const auto hold = forearmHold(model, std::nan(""), std::nan(""));
  ASSERT_EQ(hold.size(), 2u);
  Workspace ws(model);
  const Eigen::VectorXd q = ref.q.col(ref.frames() / 2);
  setPositions(model, ws, q);
  const ShoulderKinematics sk(model);
  const int humerus = *model.findBody("Humerus"), ulna = *model.findBody("Ulna"), radius = *model.findBody("Radius");
  struct Case {
    const HingeAngleHold* hold;
    int parent;
    std::vector<int> distal;  // the child and the bodies beyond it
    Vec3 axis_P;
  } cases[] = {{hold[0].get(), humerus, {ulna, radius}, sk.elbowAxis_H()},
               {hold[1].get(), ulna, {radius}, sk.forearmAxis_U()}};
  for (const Case& c : cases) {
    Eigen::VectorXd g(model.velocityCoordinateCount());
    const double r0 = c.hold->residual(ws, q, g);
    // Turn the child (and everything distal of it) about the hinge: the angle grows by the turn.
    const Vec3 n = ws.frames[static_cast<std::size_t>(c.parent)].R_GB * c.axis_P;
    Eigen::VectorXd dv = Eigen::VectorXd::Zero(model.velocityCoordinateCount());
    for (int b : c.distal) dv.segment<3>(6 * b + 3) = ws.frames[static_cast<std::size_t>(b)].R_GB.transpose() * n;
    constexpr double h = 1e-6;
    Eigen::VectorXd qp = q, qm = q;
    integratePositions(model, qp, h * dv);
    integratePositions(model, qm, -h * dv);
    Eigen::VectorXd gp(g.size()), gm(g.size());
    setPositions(model, ws, qp);
    const double rp = c.hold->residual(ws, qp, gp);
    setPositions(model, ws, qm);
    const double rm = c.hold->residual(ws, qm, gm);
    setPositions(model, ws, q);
    EXPECT_NEAR((rp - rm) / (2 * h), 1.0, 1e-8);
    EXPECT_NEAR(g.dot(dv), 1.0, 1e-12);
    // Turning parent and child together (the whole arm about that axis) leaves the angle.
    Eigen::VectorXd both = dv;
    both.segment<3>(6 * c.parent + 3) = ws.frames[static_cast<std::size_t>(c.parent)].R_GB.transpose() * n;
    EXPECT_NEAR(g.dot(both), 0.0, 1e-12);
    EXPECT_NEAR(r0, 0.0, 1e-9);  // the abduction keeps the reference elbow and forearm
  }
}

TEST(ForearmHold, LandmarksWithoutTheForearmHoldTheElbowAndForearm) {
  const Model& model = test::quental();
  const Motion& ref = test::defaultAbduction();
  MarkerTable table = test::landmarkTable(model, ref, kArmless, "armless.trc");
  MarkerMotionOptions o;
  o.cutoff_hz = 0.0;
  const MarkerMotion r = motionFromMarkers(model, table, o);
  const ShoulderKinematics sk(model);
  const AngleVector& a0 = sk.referenceAngles();
  EXPECT_EQ(r.motion.count(FrameStatus::kOk), ref.frames());
  for (int angle : {kElbowFlexion, kForearmRotation}) {
    const auto [lo, hi] = range(r.motion, angle);
    EXPECT_NEAR(lo, a0[angle], 1e-9);
    EXPECT_NEAR(hi, a0[angle], 1e-9);
  }
  EXPECT_TRUE(
      hasIssue(r.motion, "armless.trc: no landmark on the Ulna or the Radius (US, RS): the elbow flexion is held at"));
  EXPECT_NE(r.motion.description.find("elbow and forearm held"), std::string::npos);
  // Other angles to hold: reached on every frame, and the girdle and humerus are not moved by them.
  MarkerMotionOptions straight = o;
  straight.elbow_hold = 0.0;
  straight.forearm_hold = 1.0;
  const MarkerMotion s = motionFromMarkers(model, table, straight);
  EXPECT_NEAR(range(s.motion, kElbowFlexion).first, 0.0, 1e-9);
  EXPECT_NEAR(range(s.motion, kElbowFlexion).second, 0.0, 1e-9);
  EXPECT_NEAR(range(s.motion, kForearmRotation).first, 1.0, 1e-9);
  EXPECT_NEAR(range(s.motion, kForearmRotation).second, 1.0, 1e-9);
  for (int angle = 0; angle <= kHumerusAxial; ++angle)
    EXPECT_LT((s.motion.angles.row(angle) - r.motion.angles.row(angle)).cwiseAbs().maxCoeff(), 1e-8) << angle;
  // The held forearm turns with the humerus: no elbow or forearm rates in the velocities.
  const int humerus = *model.findBody("Humerus"), ulna = *model.findBody("Ulna"), radius = *model.findBody("Radius");
  double w_rel = 0.0;
  for (int k = 0; k < s.motion.frames(); ++k) {
    const Eigen::VectorXd q = s.motion.q.col(k), v = s.motion.v.col(k);
    const auto w = [&](int b) { return Vec3(rotationMatrix(q.segment<4>(7 * b + 3)) * v.segment<3>(6 * b + 3)); };
    w_rel = std::max({w_rel, (w(ulna) - w(humerus)).norm(), (w(radius) - w(ulna)).norm()});
  }
  EXPECT_LT(w_rel, 1e-5);
}

TEST(ForearmHold, NotAppliedWhenAForearmLandmarkIsFitted) {
  const Model& model = test::quental();
  const Motion& ref = test::defaultAbduction();
  auto lm = kArmless;
  lm.push_back({"Ulna", "US"});
  lm.push_back({"Radius", "RS"});
  MarkerMotionOptions o;
  o.cutoff_hz = 0.0;
  o.elbow_hold = 0.0;
  const MarkerMotion r = motionFromMarkers(model, test::landmarkTable(model, ref, lm, "arm.trc"), o);
  EXPECT_FALSE(hasIssue(r.motion, "no landmark on the Ulna or the Radius"));
  EXPECT_TRUE(hasIssue(
      r.motion, "arm.trc: the file has landmarks on the forearm: the elbow and forearm angles to hold are not used"));
  // The landmarks put the elbow where the abduction has it (its reference flexion), not at 0.
  EXPECT_NEAR(range(r.motion, kElbowFlexion).first, ref.angles(kElbowFlexion, 0), 1e-6);
  // A forearm landmark of weight 0 is not fitted: the hold applies.
  o.weights["US"] = 0.0;
  o.weights["RS"] = 0.0;
  const MarkerMotion w = motionFromMarkers(model, test::landmarkTable(model, ref, lm, "arm.trc"), o);
  EXPECT_TRUE(hasIssue(w.motion, "no landmark on the Ulna or the Radius"));
  EXPECT_NEAR(range(w.motion, kElbowFlexion).second, 0.0, 1e-9);
}
