// geometry/ellipsoid_fit.hpp: the rib-cage ellipsoid of a subject fitted to points near its
// surface (centre and semi-axes in the ellipsoid's frame, a prior keeping the directions a
// patch does not see near the start).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

#include "geometry/ellipsoid_fit.hpp"

using namespace girdle;

namespace {

// A rib-cage-sized ellipsoid (m).
const Vec3 kCentre(0.01, -0.02, 0.03);
const Vec3 kSemiAxes(0.08, 0.12, 0.19);

/// Points c + diag(a) u(azimuth, elevation) on a grid of the given ranges (rad), u the unit
/// vector (cos e cos φ, cos e sin φ, sin e), plus isotropic Gaussian noise of σ per coordinate.
Eigen::Matrix3Xd surfacePoints(double az0, double az1, double el0, double el1, int n_az, int n_el, double sigma_m,
                               unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  Eigen::Matrix3Xd p(3, n_az * n_el);
  int col = 0;
  for (int i = 0; i < n_az; ++i)
    for (int j = 0; j < n_el; ++j) {
      const double az = az0 + (az1 - az0) * i / (n_az - 1), el = el0 + (el1 - el0) * j / (n_el - 1);
      const Vec3 u(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
      const Vec3 n(noise(rng), noise(rng), noise(rng));
      p.col(col++) = kCentre + kSemiAxes.cwiseProduct(u) + sigma_m * n;
    }
  return p;
}

constexpr double kPi = 3.14159265358979323846;
double rad(double deg) { return deg * kPi / 180.0; }

}  // namespace

// On a sphere the radial distance is the distance to the surface, exactly; on any ellipsoid it
// vanishes on the surface and has the sign of outside/inside.
TEST(EllipsoidFit, RadialDistanceIsExactOnASphere) {
  const Vec3 c(0.1, -0.2, 0.05);
  const double R = 0.13;
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int i = 0; i < 50; ++i) {
    const Vec3 dir = Vec3(n(rng), n(rng), n(rng)).normalized();
    const double r = 0.01 + 0.3 * (i / 49.0);  // inside and outside
    const Vec3 p = c + r * dir;
    EXPECT_NEAR(radialDistance(p, c, Vec3::Constant(R)), r - R, 1e-15) << "r = " << r;
  }
  // At the centre: inside by the shortest semi-axis.
  EXPECT_DOUBLE_EQ(radialDistance(kCentre, kCentre, kSemiAxes), -0.08);
  // On the ellipsoid: zero; 10 mm further out along the ray from the centre: exactly +10 mm.
  const Eigen::Matrix3Xd on = surfacePoints(-kPi, kPi, -1.4, 1.4, 9, 7, 0.0, 1);
  for (Eigen::Index i = 0; i < on.cols(); ++i) {
    const Vec3 p = on.col(i);
    EXPECT_NEAR(radialDistance(p, kCentre, kSemiAxes), 0.0, 1e-15);
    const Vec3 d = p - kCentre;
    const Vec3 out = p + 0.01 * d.normalized();  // 10 mm further along the ray from the centre
    EXPECT_NEAR(radialDistance(out, kCentre, kSemiAxes), 0.01, 1e-14);
  }
}

// A broad patch with 1 mm noise (σ per coordinate): without a prior the fit recovers the
// ellipsoid from a start 10–19 mm off (measured: centre 0.10 mm, semi-axes 0.16 mm), and its
// RMS distance is the noise seen along the rays from the centre: 1.13 mm (the radial distance
// exceeds the normal one where the ray is oblique to the surface of this 80/120/190 mm shape).
TEST(EllipsoidFit, BroadPatchWithNoiseRecoversCentreAndSemiAxes) {
  const double sigma = 0.001;
  const Eigen::Matrix3Xd pts = surfacePoints(rad(-120), rad(120), rad(-65), rad(65), 41, 27, sigma, 7);
  const Vec3 c0 = kCentre + Vec3(0.010, -0.010, 0.015);
  const Vec3 a0 = kSemiAxes * 1.1;
  EllipsoidFitOptions o;
  o.prior_weight = 0.0;
  const EllipsoidFit f = fitEllipsoid(pts, c0, a0, o);
  const double dc = (f.centre - kCentre).norm(), da = (f.semi_axes - kSemiAxes).cwiseAbs().maxCoeff();
  std::cout << "[ellipsoid, broad patch, 1 mm noise, no prior] " << f.points << " points, " << f.iterations
            << " iterations: centre error " << 1e3 * dc << " mm, largest semi-axis error " << 1e3 * da << " mm, RMS "
            << 1e3 * f.rms_m << " mm, largest " << 1e3 * f.max_m << " mm\n";
  EXPECT_TRUE(f.converged) << f.message;
  EXPECT_EQ(f.points, 41 * 27);
  EXPECT_LT(dc, 0.001);
  EXPECT_LT(da, 0.001);
  EXPECT_GT(f.rms_m, 1.0 * sigma);
  EXPECT_LT(f.rms_m, 1.25 * sigma);
  EXPECT_LT(f.max_m, 5.0 * sigma);
  // The residual it reports is the one of its solution.
  double ss = 0.0;
  for (Eigen::Index i = 0; i < pts.cols(); ++i) ss += std::pow(radialDistance(pts.col(i), f.centre, f.semi_axes), 2);
  EXPECT_NEAR(f.rms_m, std::sqrt(ss / static_cast<double>(pts.cols())), 1e-12);
  // Noise-free points: recovered to round-off.
  const EllipsoidFit exact =
      fitEllipsoid(surfacePoints(rad(-120), rad(120), rad(-65), rad(65), 21, 15, 0.0, 7), c0, a0, o);
  std::cout << "[ellipsoid, broad patch, exact points] centre error " << 1e3 * (exact.centre - kCentre).norm()
            << " mm, semi-axes error " << 1e3 * (exact.semi_axes - kSemiAxes).cwiseAbs().maxCoeff() << " mm, RMS "
            << 1e3 * exact.rms_m << " mm\n";
  EXPECT_LT((exact.centre - kCentre).norm(), 1e-6);
  EXPECT_LT((exact.semi_axes - kSemiAxes).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT(exact.rms_m, 1e-7);
}

// A narrow strip (azimuth ±4° about −x, elevation ±40°), as a scapula covers only part of the
// rib cage: the y semi-axis is hardly seen. With the prior (λ = 0.05) it stays near the prior's
// value (10 mm off the truth here), while the observed x and z semi-axes move from the prior
// towards the truth; without the prior the same points let the fit wander off (measured: semi-axes
// 362/284/385 mm, centre 292 mm off in x) at a lower RMS (1.03 against 1.22 mm).
TEST(EllipsoidFit, NarrowPatchKeepsTheUnobservedSemiAxisNearThePrior) {
  const double sigma = 0.001;
  const Eigen::Matrix3Xd pts = surfacePoints(rad(176), rad(184), rad(-40), rad(40), 5, 60, sigma, 3);
  const Vec3 a0 = kSemiAxes + Vec3(0.004, 0.010, -0.005);
  const Vec3 c0 = kCentre;
  EllipsoidFitOptions with;
  with.prior_weight = 0.05;
  const EllipsoidFit f = fitEllipsoid(pts, c0, a0, with);
  EllipsoidFitOptions without;
  without.prior_weight = 0.0;
  const EllipsoidFit g = fitEllipsoid(pts, c0, a0, without);
  std::cout << "[ellipsoid, narrow strip, prior 0.05] semi-axes " << 1e3 * f.semi_axes.transpose() << " mm (prior "
            << 1e3 * a0.transpose() << ", truth " << 1e3 * kSemiAxes.transpose() << "), centre "
            << 1e3 * f.centre.transpose() << " mm, RMS " << 1e3 * f.rms_m << " mm\n"
            << "[ellipsoid, narrow strip, no prior] semi-axes " << 1e3 * g.semi_axes.transpose() << " mm, centre "
            << 1e3 * g.centre.transpose() << " mm, RMS " << 1e3 * g.rms_m << " mm\n";
  EXPECT_TRUE(f.converged) << f.message;
  // The unobserved y semi-axis: near the prior, not pulled to the truth.
  EXPECT_NEAR(f.semi_axes.y(), a0.y(), 0.002);
  // The points are still fitted to about the noise.
  EXPECT_LT(f.rms_m, 1.3 * sigma);
  // The surface where the points are (x = c_x − a_x) is where the points say.
  EXPECT_NEAR(f.centre.x() - f.semi_axes.x(), kCentre.x() - kSemiAxes.x(), 0.001);
  // x and z: pulled from the prior towards the truth (measured 81.3 and 188.8 mm).
  EXPECT_LT(std::abs(f.semi_axes.x() - kSemiAxes.x()), 0.5 * std::abs(a0.x() - kSemiAxes.x()));
  EXPECT_LT(std::abs(f.semi_axes.z() - kSemiAxes.z()), 0.5 * std::abs(a0.z() - kSemiAxes.z()));
  // The prior is what holds it: without it the y semi-axis is not determined by these points.
  EXPECT_GT(std::abs(g.semi_axes.y() - kSemiAxes.y()), 0.05);
  EXPECT_LE(g.rms_m, f.rms_m + 1e-12);
}
