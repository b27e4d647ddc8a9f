// Building blocks of the motions: angle conventions (motion/euler_angles.hpp), the rhythm
// regression, time profiles, the zero-lag Butterworth filter and the splines (motion/signal.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "motion/euler_angles.hpp"
#include "motion/scapulohumeral_rhythm.hpp"
#include "motion/signal.hpp"
#include "motion/time_profile.hpp"

using namespace girdle;
using namespace girdle::motion;

TEST(MotionAngles, DsemAxesMapIsbAxes) {
  const Mat3& P = isbToDsem();
  EXPECT_EQ(P * Vec3(0, 0, 1), Vec3(1, 0, 0));   // ISB right = DSEM x
  EXPECT_EQ(P * Vec3(0, 1, 0), Vec3(0, 1, 0));   // superior
  EXPECT_EQ(P * Vec3(1, 0, 0), Vec3(0, 0, -1));  // ISB anterior = DSEM −z (z posterior)
  EXPECT_DOUBLE_EQ(P.determinant(), 1.0);
}

TEST(MotionAngles, EulerRoundTripsAndSenses) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  for (int i = 0; i < 50; ++i) {
    const Vec3 a(u(rng), u(rng), u(rng));
    EXPECT_LT((eulerAngles(EulerSequence::kYZX, eulerMatrix(EulerSequence::kYZX, a)) - a).cwiseAbs().maxCoeff(), 1e-12);
    const Vec3 b(u(rng), 0.2 + std::abs(u(rng)), u(rng));
    EXPECT_LT((eulerAngles(EulerSequence::kYZY, eulerMatrix(EulerSequence::kYZY, b)) - b).cwiseAbs().maxCoeff(), 1e-12);
  }
  // Y-Z-Y: elevation is the angle of the bone's y axis from the thorax's y; plane 0 abducts
  // laterally (DSEM +x), plane 90° flexes forwards (DSEM −z = ISB anterior).
  const Vec3 arm0 = -(eulerMatrix(EulerSequence::kYZY, Vec3(0.0, radians(90), 0.0)) * Vec3::UnitY());
  EXPECT_LT((arm0 - Vec3(1, 0, 0)).norm(), 1e-12);
  const Vec3 arm90 = -(eulerMatrix(EulerSequence::kYZY, Vec3(radians(90), radians(90), 0.0)) * Vec3::UnitY());
  EXPECT_LT((arm90 - Vec3(0, 0, -1)).norm(), 1e-12);
  // Y-Z-X clavicle: negative protraction (retraction) points the bone backwards (+z DSEM).
  EXPECT_GT((eulerMatrix(EulerSequence::kYZX, Vec3(radians(-28.6), radians(11.7), 0)) * Vec3::UnitX()).z(), 0.4);
}

TEST(MotionAngles, AngularKinematicsMatchFiniteDifferences) {
  for (EulerSequence seq : {EulerSequence::kYZX, EulerSequence::kYZY}) {
    const auto angles = [](double t) {
      return Vec3(0.3 + 0.4 * t * t, 0.8 - 0.2 * t + 0.1 * t * t * t, -0.5 + 0.7 * t);
    };
    const auto rates = [](double t) { return Vec3(0.8 * t, -0.2 + 0.3 * t * t, 0.7); };
    const auto accel = [](double t) { return Vec3(0.8, 0.6 * t, 0.0); };
    const double t = 0.6, h = 1e-5;
    const AngularKinematics k = eulerAngularKinematics(seq, angles(t), rates(t), accel(t));
    const Mat3 R = eulerMatrix(seq, angles(t));
    const Vec4 p = eulerParametersFromMatrix(R);
    const Vec3 wp = relativeRotationVector(p, eulerParametersFromMatrix(eulerMatrix(seq, angles(t + h))));
    const Vec3 wm = relativeRotationVector(p, eulerParametersFromMatrix(eulerMatrix(seq, angles(t - h))));
    EXPECT_LT((k.w_B - (wp - wm) / (2 * h)).norm(), 1e-8);
    const double H = 1e-3;
    const Vec3 wP = relativeRotationVector(p, eulerParametersFromMatrix(eulerMatrix(seq, angles(t + H))));
    const Vec3 wM = relativeRotationVector(p, eulerParametersFromMatrix(eulerMatrix(seq, angles(t - H))));
    EXPECT_LT((k.dw_B - (wP + wM) / (H * H)).norm(), 1e-5);
  }
}

TEST(MotionAngles, SignedAngleAbout) {
  EXPECT_NEAR(signedAngleAbout(Vec3::UnitZ(), Vec3::UnitX(), Vec3::UnitY()), M_PI / 2, 1e-15);
  EXPECT_NEAR(signedAngleAbout(Vec3::UnitZ(), Vec3::UnitX(), Vec3(0, -1, 5)), -M_PI / 2, 1e-15);
}

TEST(MotionRhythm, DeGrootBrandAtRest) {
  // At Hy = Hz = 0 the regression gives the constants plus the rest terms.
  const GirdleAngles g = deGrootBrand2001(0.0, 0.0);
  EXPECT_NEAR(degrees(g.clavicle[0]), -4.983 + 0.851 * -28.573, 1e-12);
  EXPECT_NEAR(degrees(g.clavicle[1]), 3.917 + 0.493 * 11.680, 1e-12);
  EXPECT_NEAR(degrees(g.clavicle[2]), 7.482, 1e-12);
  EXPECT_NEAR(degrees(g.scapula[1]), 3.095 + 0.414 * 10.669, 1e-12);
  // Slopes: 96° of elevation raise the scapula's lateral rotation by 0.396 · 96°.
  const GirdleAngles h = deGrootBrand2001(0.0, radians(96.0));
  EXPECT_NEAR(degrees(h.scapula[1] - g.scapula[1]), 0.396 * 96.0, 1e-10);
  EXPECT_NEAR(deGrootBrand2001Slopes().scapula_d_elevation[1], 0.396, 0);
}

TEST(MotionProfile, MinimumJerkHasNoJerkAtTheEnds) {
  const ProfileValue a = minimumJerk(0.0), b = minimumJerk(1.0), m = minimumJerk(0.5);
  EXPECT_EQ(a.value, 0.0);
  EXPECT_EQ(a.rate, 0.0);
  EXPECT_EQ(a.acceleration, 0.0);
  EXPECT_DOUBLE_EQ(b.value, 1.0);
  EXPECT_DOUBLE_EQ(b.rate, 0.0);
  EXPECT_DOUBLE_EQ(b.acceleration, 0.0);
  EXPECT_DOUBLE_EQ(m.value, 0.5);
  EXPECT_DOUBLE_EQ(m.rate, 1.875);
  for (double t : {0.1, 0.37, 0.8}) {
    const double h = 1e-6;
    EXPECT_NEAR(minimumJerk(t).rate, (minimumJerk(t + h).value - minimumJerk(t - h).value) / (2 * h), 1e-8);
    EXPECT_NEAR(minimumJerk(t).acceleration, (minimumJerk(t + h).rate - minimumJerk(t - h).rate) / (2 * h), 1e-7);
  }
}

TEST(MotionProfile, PiecewiseProfileIsC2) {
  SmoothProfile p(1.0);
  p.rampTo(3.0, 2.0).hold(1.0).rampTo(1.0, 2.0);
  EXPECT_DOUBLE_EQ(p.endTime(), 5.0);
  EXPECT_DOUBLE_EQ(p.at(-1.0).value, 1.0);
  EXPECT_DOUBLE_EQ(p.at(2.5).value, 3.0);
  EXPECT_DOUBLE_EQ(p.at(9.0).value, 1.0);
  for (double t : {2.0, 3.0}) {
    EXPECT_NEAR(p.at(t - 1e-9).rate, p.at(t + 1e-9).rate, 1e-7);
    EXPECT_NEAR(p.at(t - 1e-9).acceleration, p.at(t + 1e-9).acceleration, 1e-6);
  }
  EXPECT_THROW(p.rampTo(2.0, 0.0), std::invalid_argument);
}

TEST(MotionSignal, ButterworthIsMinus3dBAtTheCutOffAfterBothPasses) {
  EXPECT_NEAR(butterworthGain(6.0, 100.0, 6.0), 1.0 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(butterworthGain(0.0, 100.0, 6.0), 1.0, 1e-12);
  EXPECT_LT(butterworthGain(18.0, 100.0, 6.0), 0.02);
  EXPECT_THROW(butterworthLowPass(Eigen::VectorXd::Zero(10), 100.0, 60.0), std::invalid_argument);
}

TEST(MotionSignal, ButterworthHasNoLagAndKeepsRamps) {
  const int n = 400;
  const double fs = 100.0;
  Eigen::VectorXd t(n), x(n), ramp(n);
  for (int k = 0; k < n; ++k) {
    t[k] = k / fs;
    x[k] = std::sin(2 * M_PI * 1.0 * t[k]);
    ramp[k] = 0.3 + 2.0 * t[k];
  }
  const Eigen::VectorXd y = butterworthLowPass(x, fs, 6.0);
  // Away from the ends the 1 Hz sine comes out with the filter's gain and no phase shift.
  const double g = butterworthGain(1.0, fs, 6.0);
  for (int k = 100; k < 300; ++k) EXPECT_NEAR(y[k], g * x[k], 2e-4);
  EXPECT_LT((butterworthLowPass(ramp, fs, 6.0) - ramp).cwiseAbs().maxCoeff(), 1e-9);
  // High-frequency noise is removed.
  std::mt19937 rng(2);
  std::normal_distribution<double> noise(0.0, 0.01);
  Eigen::VectorXd noisy = ramp;
  for (int k = 0; k < n; ++k) noisy[k] += noise(rng);
  EXPECT_LT((butterworthLowPass(noisy, fs, 6.0) - ramp).cwiseAbs().maxCoeff(), 0.01);
}

TEST(MotionSignal, NotAKnotSplineIsExactForCubics) {
  Eigen::VectorXd t(7), y(7);
  const auto f = [](double s) { return 1.0 - 2.0 * s + 0.5 * s * s + 0.3 * s * s * s; };
  for (int k = 0; k < 7; ++k) {
    t[k] = 0.1 * k + 0.02 * k * k;  // uneven knots
    y[k] = f(t[k]);
  }
  const CubicSpline s(t, y);
  for (double x : {-0.1, 0.0, 0.05, 0.31, 0.77, 1.3}) {
    double v, d, dd;
    s.evaluate(x, v, d, dd);
    EXPECT_NEAR(v, f(x), 1e-12);
    EXPECT_NEAR(d, -2.0 + x + 0.9 * x * x, 1e-11);
    EXPECT_NEAR(dd, 1.0 + 1.8 * x, 1e-10);
  }
  EXPECT_DOUBLE_EQ(CubicSpline(Eigen::VectorXd::Constant(1, 2.0), Eigen::VectorXd::Constant(1, 5.0)).value(9.0), 5.0);
  EXPECT_THROW(CubicSpline(Eigen::Vector2d(1.0, 1.0), Eigen::Vector2d(0.0, 1.0)), std::invalid_argument);
}

TEST(MotionSignal, FillGapsLinear) {
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(6, 0.0, 5.0);
  Eigen::VectorXd x(6);
  x << 0.0, 1.0, 99.0, 99.0, 4.0, 99.0;
  const Eigen::VectorXd y = fillGapsLinear(t, x, {false, true, false, false, true, false});
  EXPECT_EQ(y[0], 1.0);
  EXPECT_DOUBLE_EQ(y[2], 2.0);
  EXPECT_DOUBLE_EQ(y[3], 3.0);
  EXPECT_EQ(y[5], 4.0);
}
