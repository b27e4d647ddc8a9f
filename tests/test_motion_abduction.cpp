// The built-in motions (motion/abduction.hpp): the default abduction of Quental et al. 2012
// satisfies every constraint, follows the prescribed elevation profile and the de Groot &
// Brand (2001) rhythm, and its velocities and accelerations are the derivatives of its poses;
// the shrug, the loaded variant and the options.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "io/builtin_models.hpp"
#include "motion/abduction.hpp"
#include "motion/consistent_kinematics.hpp"
#include "motion/euler_angles.hpp"
#include "motion/time_profile.hpp"
#include "multibody/assembly.hpp"

#include "quental_fixtures.hpp"

using namespace girdle;
using namespace girdle::motion;

namespace {

using test::quental;

using test::defaultAbduction;

}  // namespace

TEST(MotionAbduction, DefaultHas141FramesAt20HzOver7s) {
  const Motion& m = defaultAbduction();
  ASSERT_EQ(m.frames(), 141);
  EXPECT_DOUBLE_EQ(m.time[0], 0.0);
  EXPECT_DOUBLE_EQ(m.time[140], 7.0);
  EXPECT_NEAR(m.time[1], 0.05, 1e-15);
  EXPECT_EQ(m.q.rows(), 49);
  EXPECT_EQ(m.v.rows(), 42);
  EXPECT_EQ(m.count(FrameStatus::kOk), 141);
  EXPECT_TRUE(m.issues.empty());
}

TEST(MotionAbduction, EveryConstraintHoldsAtEveryFrame) {
  const Model& model = quental();
  const Motion& m = defaultAbduction();
  Workspace ws(model);
  double worst_phi = 0.0, worst_v = 0.0, worst_a = 0.0, worst_norm = 0.0;
  for (int k = 0; k < m.frames(); ++k) {
    const ConsistencyCheck c = checkFrame(model, ws, m, k);
    worst_phi = std::max(worst_phi, c.position_m);
    worst_v = std::max(worst_v, c.velocity);
    worst_a = std::max(worst_a, c.acceleration);
    worst_norm = std::max(worst_norm, normalisationResiduals(model, m.q.col(k)).cwiseAbs().maxCoeff());
    EXPECT_DOUBLE_EQ(m.max_residual_m[k], c.position_m) << "frame " << k;
  }
  std::cout << "[abduction] max |Phi| " << worst_phi << " m, max |Phi_v v| " << worst_v << ", max |Phi_v vdot - gamma| "
            << worst_a << ", max | |p|^2 - 1 | " << worst_norm << "\n";
  EXPECT_LT(worst_phi, 1e-9);   // the issue's requirement
  EXPECT_LT(worst_phi, 1e-12);  // what the projection delivers
  EXPECT_LT(worst_v, 1e-12);
  EXPECT_LT(worst_a, 1e-12);
  EXPECT_LT(worst_norm, 1e-14);
}

TEST(MotionAbduction, HumeralElevationFollowsTheMinimumJerkProfile) {
  const Model& model = quental();
  const Motion& m = defaultAbduction();
  const ShoulderKinematics sk(model);
  const int h = sk.bodies().humerus;
  double worst = 0.0, worst_rate = 0.0;
  for (int k = 0; k < m.frames(); ++k) {
    const double tau = m.time[k] / 7.0;
    const ProfileValue s = minimumJerk(tau);
    const double expected = radians(13.0 + 96.0 * s.value);
    // Elevation = the angle between the humerus's long axis (y) and the thorax's superior axis.
    const Mat3 R = rotationMatrix(m.q.col(k).segment<4>(7 * h + 3));
    const double elevation = std::acos(std::clamp(R.col(1).dot(Vec3::UnitY()), -1.0, 1.0));
    worst = std::max(worst, std::abs(elevation - expected));
    EXPECT_NEAR(m.angles(kHumerusElevation, k), expected, 1e-9) << "frame " << k;
    // The humerus's angular speed is the elevation rate (plane and axial rotation constant).
    const double rate = radians(96.0) * s.rate / 7.0;
    worst_rate = std::max(worst_rate, std::abs(m.v.col(k).segment<3>(6 * h + 3).norm() - std::abs(rate)));
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(worst_rate, 1e-9);
  EXPECT_NEAR(m.angles(kHumerusElevation, 0), radians(13.0), 1e-12);
  EXPECT_NEAR(m.angles(kHumerusElevation, 140), radians(109.0), 1e-12);
  // No jerk at the ends: zero velocity and acceleration at the first and last frame (the
  // humerus's exactly; the girdle's to the differencing error O(δ · jerk) = 5e-5 rad/s², because
  // the jerk jumps there).
  for (int k : {0, 140}) {
    EXPECT_LT(m.v.col(k).cwiseAbs().maxCoeff(), 1e-7) << "frame " << k;
    EXPECT_LT(m.vdot.col(k).cwiseAbs().maxCoeff(), 1e-4) << "frame " << k;
    EXPECT_EQ(m.vdot.col(k).segment<3>(6 * h + 3).norm(), 0.0) << "frame " << k;
  }
  // Peak speed at mid-motion: 1.875 · 96° / 7 s.
  EXPECT_NEAR(m.v.col(70).segment<3>(6 * h + 3).norm(), 1.875 * radians(96.0) / 7.0, 1e-9);
}

TEST(MotionAbduction, ElbowAndForearmAreHeld) {
  const Motion& m = defaultAbduction();
  const ShoulderKinematics sk(quental());
  for (int k = 0; k < m.frames(); ++k) {
    EXPECT_NEAR(m.angles(kElbowFlexion, k), sk.referenceAngles()[kElbowFlexion], 1e-7) << "frame " << k;
    EXPECT_NEAR(m.angles(kForearmRotation, k), sk.referenceAngles()[kForearmRotation], 1e-7) << "frame " << k;
  }
  AbductionOptions o;
  o.elbow_deg = 30.0;
  o.forearm_deg = 100.0;
  o.duration_s = 1.0;
  const Motion bent = generateAbduction(quental(), o);
  for (int k = 0; k < bent.frames(); ++k) {
    EXPECT_NEAR(degrees(bent.angles(kElbowFlexion, k)), 30.0, 1e-5);
    EXPECT_NEAR(degrees(bent.angles(kForearmRotation, k)), 100.0, 1e-5);
  }
}

// The clavicle elevation and the scapula's lateral (upward) rotation change as the regression
// says, within the accuracy the model's rib-cage ellipsoid allows (docs/motions.md §3):
// clavicle elevation 0.5°, scapular lateral rotation 2.5°; their ratios to the humeral
// elevation are the regression's slopes 0.123 and 0.396 within 0.01 and 0.03.
TEST(MotionAbduction, GirdleFollowsTheRegression) {
  const Model& model = quental();
  const ShoulderKinematics sk(model);
  for (ElevationPlane plane : {ElevationPlane::kCoronal, ElevationPlane::kScapular, ElevationPlane::kFlexion}) {
    AbductionOptions o;
    o.plane = plane;
    o.rhythm = ShoulderRhythm::kDegroot2001;
    const Motion m = generateAbduction(model, o);
    const AbductionPath path(sk, o);
    double dev_ce = 0.0, dev_sl = 0.0, dev_cp = 0.0, dev_sp = 0.0, dev_st = 0.0;
    for (int k = 0; k < m.frames(); ++k) {
      AngleVector a, da, dda;
      path.angles(m.time[k], a, da, dda);
      dev_ce = std::max(dev_ce, std::abs(degrees(m.angles(kClavicleElevation, k) - a[kClavicleElevation])));
      dev_sl = std::max(dev_sl, std::abs(degrees(m.angles(kScapulaLateralRotation, k) - a[kScapulaLateralRotation])));
      dev_cp = std::max(dev_cp, std::abs(degrees(m.angles(kClavicleProtraction, k) - a[kClavicleProtraction])));
      dev_sp = std::max(dev_sp, std::abs(degrees(m.angles(kScapulaProtraction, k) - a[kScapulaProtraction])));
      dev_st = std::max(dev_st, std::abs(degrees(m.angles(kScapulaTilt, k) - a[kScapulaTilt])));
    }
    const int last = m.frames() - 1;
    const double dH = m.angles(kHumerusElevation, last) - m.angles(kHumerusElevation, 0);
    const double st_ratio = (m.angles(kScapulaLateralRotation, last) - m.angles(kScapulaLateralRotation, 0)) / dH;
    const double ce_ratio = (m.angles(kClavicleElevation, last) - m.angles(kClavicleElevation, 0)) / dH;
    std::cout << "[abduction plane " << degrees(planeOfElevation(plane))
              << " deg] max deviation from the regression (deg): "
              << "clavicle elevation " << dev_ce << ", clavicle protraction " << dev_cp << ", scapula lateral rotation "
              << dev_sl << ", scapula protraction " << dev_sp << ", scapula tilt " << dev_st
              << "; ratios to humeral elevation: scapula lateral rotation " << st_ratio << ", clavicle elevation "
              << ce_ratio << "\n";
    EXPECT_LT(dev_ce, 0.5);
    EXPECT_LT(dev_cp, 1.0);
    EXPECT_LT(dev_sl, 2.5);
    EXPECT_NEAR(st_ratio, 0.396, 0.03);
    EXPECT_NEAR(ce_ratio, 0.123, 0.01);
    // Upward rotation about a third of the humeral elevation (Inman's 1 : 2 GH : ST ratio is
    // 0.33; de Groot & Brand 0.396): plausible.
    EXPECT_GT(st_ratio, 0.3);
    EXPECT_LT(st_ratio, 0.45);
  }
}

// v and v̇ are the derivatives of the delivered pose path: compared with central differences
// of the same fit at a step independent of the generator's (h = 0.1 ms for v, 10 ms for v̇).
TEST(MotionAbduction, VelocitiesAndAccelerationsAgreeWithFiniteDifferencesOfThePoses) {
  const Model& model = quental();
  const ShoulderKinematics sk(model);
  const AbductionOptions o;
  const AbductionPath path(sk, o);
  const PrescribedPath p = [&path](double t) { return path(t); };
  const Eigen::VectorXd W = shoulderWeights(sk, abductionWeights(o));
  Workspace ws(model);
  double dv = 0.0, da = 0.0, vmax = 0.0, amax = 0.0;
  for (double t : {0.35, 1.2, 2.0, 3.1, 3.5, 4.4, 5.25, 6.6}) {
    const FrameKinematics f = frameKinematics(model, ws, p, t, W, o.kinematics);
    ASSERT_TRUE(f.assembled);
    const auto fit = [&](double s) { return fitPose(model, ws, path(s).q, W, o.kinematics).q; };
    const double h = 1e-4, H = 1e-2;
    const Eigen::VectorXd v_fd =
        (poseDifference(model, f.q, fit(t + h)) - poseDifference(model, f.q, fit(t - h))) / (2 * h);
    const Eigen::VectorXd a_fd =
        (poseDifference(model, f.q, fit(t + H)) + poseDifference(model, f.q, fit(t - H))) / (H * H);
    dv = std::max(dv, (f.v - v_fd).cwiseAbs().maxCoeff());
    da = std::max(da, (f.vdot - a_fd).cwiseAbs().maxCoeff());
    vmax = std::max(vmax, v_fd.cwiseAbs().maxCoeff());
    amax = std::max(amax, a_fd.cwiseAbs().maxCoeff());
  }
  std::cout << "[abduction] |v - FD| " << dv << " (largest |v| " << vmax << "), |vdot - FD| " << da
            << " (largest |vdot| " << amax << ")\n";
  EXPECT_LT(dv, 1e-6 * vmax);
  EXPECT_LT(da, 1e-4 * amax);
}

// The same check on the delivered frames themselves (central differences over two frames,
// dt = 50 ms): agreement to the differencing error O(dt²).
TEST(MotionAbduction, FramesAgreeWithFiniteDifferencesAcrossFrames) {
  const Model& model = quental();
  const Motion& m = defaultAbduction();
  const double dt = 0.05;
  double dv = 0.0, da = 0.0, vmax = 0.0, amax = 0.0;
  for (int k = 1; k + 1 < m.frames(); ++k) {
    const Eigen::VectorXd dp = poseDifference(model, m.q.col(k), m.q.col(k + 1));
    const Eigen::VectorXd dm = poseDifference(model, m.q.col(k), m.q.col(k - 1));
    dv = std::max(dv, (m.v.col(k) - (dp - dm) / (2 * dt)).cwiseAbs().maxCoeff());
    da = std::max(da, (m.vdot.col(k) - (dp + dm) / (dt * dt)).cwiseAbs().maxCoeff());
    vmax = std::max(vmax, m.v.col(k).cwiseAbs().maxCoeff());
    amax = std::max(amax, m.vdot.col(k).cwiseAbs().maxCoeff());
  }
  std::cout << "[abduction frames] |v - FD(dt)| " << dv << " of " << vmax << ", |vdot - FD(dt)| " << da << " of "
            << amax << "\n";
  EXPECT_LT(dv, 2e-3 * vmax);
  EXPECT_LT(da, 5e-3 * amax);
}

// The naive alternative (project the prescribed rates) is consistent but not the derivative of
// the fitted poses: documented in docs/motions.md, kept as an option.
TEST(MotionAbduction, ProjectedPrescribedRatesAreConsistentButNotThePathDerivative) {
  const Model& model = quental();
  AbductionOptions o;
  o.kinematics.derivatives = DerivativeMethod::kProjectedPrescribed;
  const Motion naive = generateAbduction(model, o);
  const Motion& exact = defaultAbduction();
  Workspace ws(model);
  double diff = 0.0, vmax = 0.0;
  for (int k = 0; k < naive.frames(); ++k) {
    const ConsistencyCheck c = checkFrame(model, ws, naive, k);
    EXPECT_LT(c.velocity, 1e-12);
    EXPECT_LT(c.acceleration, 1e-12);
    EXPECT_EQ(naive.q.col(k), exact.q.col(k));  // same poses
    diff = std::max(diff, (naive.v.col(k) - exact.v.col(k)).cwiseAbs().maxCoeff());
    vmax = std::max(vmax, exact.v.col(k).cwiseAbs().maxCoeff());
  }
  std::cout << "[abduction] projected prescribed rates differ from the path derivative by " << diff << " (of " << vmax
            << ")\n";
  EXPECT_GT(diff, 1e-3 * vmax);
}

TEST(MotionAbduction, ReferencePoseIsReproducedByItsAngles) {
  const ShoulderKinematics sk(quental());
  const Eigen::VectorXd q = sk.pose(sk.referenceAngles());
  EXPECT_LT((q - sk.referencePose()).cwiseAbs().maxCoeff(), 1e-12);
  // The model's rest posture in DSEM angles (docs/motions.md §1): the paper's clavicle and arm,
  // the scapula seated on the fitted rib cage (turned 7.7° about AC from Table 3's 46.18° of
  // protraction; models/quental2012/README.md §4.2).
  const AngleVector& a = sk.referenceAngles();
  EXPECT_NEAR(degrees(a[kHumerusElevation]), 4.75, 0.01);
  EXPECT_NEAR(degrees(a[kClavicleElevation]), 27.36, 0.01);
  EXPECT_NEAR(degrees(a[kScapulaProtraction]), 40.22, 0.01);
  EXPECT_NEAR(degrees(a[kScapulaLateralRotation]), 19.01, 0.01);
  EXPECT_NEAR(degrees(a[kElbowFlexion]), 85.25, 0.01);
}

TEST(MotionAbduction, BodyRatesAreTheDerivativesOfThePoseOfTheAngles) {
  const ShoulderKinematics sk(quental());
  const Model& model = quental();
  const AbductionPath path(sk, AbductionOptions{});
  for (double t : {1.0, 3.3, 5.0}) {
    const PrescribedFrame f = path(t);
    const double h = 1e-5;
    const Eigen::VectorXd dp = poseDifference(model, f.q, path(t + h).q);
    const Eigen::VectorXd dm = poseDifference(model, f.q, path(t - h).q);
    EXPECT_LT((f.v - (dp - dm) / (2 * h)).cwiseAbs().maxCoeff(), 1e-8) << "t = " << t;
    const double H = 1e-3;
    const Eigen::VectorXd dP = poseDifference(model, f.q, path(t + H).q);
    const Eigen::VectorXd dM = poseDifference(model, f.q, path(t - H).q);
    EXPECT_LT((f.vdot - (dP + dM) / (H * H)).cwiseAbs().maxCoeff(), 1e-5) << "t = " << t;
  }
}

TEST(MotionAbduction, HandLoadIsTheWeightMinusTheInertialForce) {
  const Model& model = quental();
  AbductionOptions o;
  o.load.mass_kg = 2.0;
  const Motion m = generateAbduction(model, o);
  ASSERT_EQ(m.loads.size(), 1u);
  EXPECT_EQ(m.loads[0].body, "Radius");
  EXPECT_EQ(m.q, defaultAbduction().q);  // the load does not change the kinematics
  const int r = *model.findBody("Radius");
  const Vec3 rs = model.landmarks()[*model.findLandmark("Radius", "RS")].p_BL_B;
  EXPECT_EQ(m.loads[0].p_B, rs + Vec3(0.0, -0.07, 0.0));
  for (int k : {0, 40, 70, 140}) {
    const std::vector<PointLoad> loads = m.pointLoads(model, k);
    ASSERT_EQ(loads.size(), 1u);
    EXPECT_EQ(loads[0].body, r);
    // Central difference of the hand point's position over the frames' own fit.
    const Vec3 g = model.gravity_G();
    if (k == 0 || k == 140) {
      EXPECT_LT((loads[0].force_G - 2.0 * g).norm(), 1e-4) << "at rest: the weight";
    } else {
      const auto point = [&](int j) {
        const Eigen::VectorXd q = m.q.col(j);
        return Vec3(q.segment<3>(7 * r) + rotationMatrix(q.segment<4>(7 * r + 3)) * m.loads[0].p_B);
      };
      const Vec3 a_fd = (point(k + 1) - 2 * point(k) + point(k - 1)) / (0.05 * 0.05);
      EXPECT_LT((loads[0].force_G - 2.0 * (g - a_fd)).norm(), 2e-3) << "frame " << k;
    }
  }
}

TEST(MotionShrug, ClavicleRisesAndReturnsWithTheArmStill) {
  const Model& model = quental();
  const ShoulderKinematics sk(model);
  const Motion m = generateShrug(model, ShrugOptions{});
  ASSERT_EQ(m.frames(), 81);
  Workspace ws(model);
  for (int k = 0; k < m.frames(); ++k) {
    const ConsistencyCheck c = checkFrame(model, ws, m, k);
    EXPECT_LT(c.position_m, 1e-12) << "frame " << k;
    EXPECT_LT(c.velocity, 1e-12);
    EXPECT_LT(c.acceleration, 1e-12);
    // Arm still: the humerus orientation is the reference one throughout.
    for (int i : {kHumerusPlane, kHumerusElevation, kHumerusAxial})
      EXPECT_NEAR(m.angles(i, k), sk.referenceAngles()[i], 1e-9);
  }
  const double ref = sk.referenceAngles()[kClavicleElevation];
  EXPECT_NEAR(m.angles(kClavicleElevation, 0), ref, 1e-12);
  EXPECT_NEAR(m.angles(kClavicleElevation, 40), ref + radians(20.0), 1e-12);  // the hold (default 20°)
  EXPECT_NEAR(m.angles(kClavicleElevation, 80), ref, 1e-12);
  // The scapula rises with the clavicle: its centre of mass goes up by centimetres.
  const int s = sk.bodies().scapula;
  EXPECT_GT(m.q(7 * s + 1, 40) - m.q(7 * s + 1, 0), 0.01);
}

// A shrug far beyond what the rib-cage ellipsoid allows: the frames that cannot be assembled
// are kept, marked and named; the others are consistent.
TEST(MotionShrug, UnassemblableFramesAreMarkedNotDropped) {
  const Model& model = quental();
  ShrugOptions o;
  o.elevation_deg = 80.0;
  const Motion m = generateShrug(model, o);
  ASSERT_EQ(m.frames(), 81);
  const int bad = m.count(FrameStatus::kUnassembled);
  EXPECT_GT(bad, 0);
  EXPECT_LT(bad, 81);
  EXPECT_EQ(m.status[0], FrameStatus::kOk);
  Workspace ws(model);
  int named = 0;
  for (int k = 0; k < m.frames(); ++k) {
    if (m.status[static_cast<std::size_t>(k)] == FrameStatus::kUnassembled) {
      EXPECT_GT(m.max_residual_m[k], 1e-9);
      for (const FrameIssue& i : m.issues)
        if (i.frame == k && i.message.find("frame " + std::to_string(k) + " (t = ") == 0 &&
            i.message.find("could not assemble") != std::string::npos)
          ++named;
    } else {
      EXPECT_LT(checkFrame(model, ws, m, k).position_m, 1e-12) << "frame " << k;
    }
  }
  EXPECT_EQ(named, bad);
}

TEST(MotionAbduction, OptionsAreChecked) {
  const Model& model = quental();
  AbductionOptions o;
  o.start_deg = 0.0;
  EXPECT_THROW(generateAbduction(model, o), MotionError);
  o = {};
  o.duration_s = -1.0;
  EXPECT_THROW(generateAbduction(model, o), MotionError);
  o = {};
  o.load.mass_kg = -2.0;
  EXPECT_THROW(generateAbduction(model, o), MotionError);
  EXPECT_THROW(parseElevationPlane("sideways"), MotionError);
  EXPECT_EQ(parseElevationPlane("scapular"), ElevationPlane::kScapular);
  o = {};
  o.rate_hz = 100.0;
  o.duration_s = 0.5;
  EXPECT_EQ(generateAbduction(model, o).frames(), 51);
}

TEST(MotionAbduction, NeedsAShoulderModel) {
  ModelBuilder b("box");
  b.addBody("Box", 1.0, Mat3::Identity(), Vec3::Zero(), Mat3::Identity());
  const Model box = std::move(b).build();
  try {
    generateAbduction(box, AbductionOptions{});
    FAIL() << "expected MotionError";
  } catch (const MotionError& e) {
    EXPECT_NE(std::string(e.what()).find("has no body 'Thorax'"), std::string::npos) << e.what();
  }
}
