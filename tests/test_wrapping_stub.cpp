// Sphere-capped cylinder ("stub"): the cylinder-only and cap-only cases against the single
// obstacles, the cylinder-then-cap geodesic against a brute-force search over the seam
// point, reversal symmetry, the sense of the cylinder part, end points inside.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "geometry/cylinder_wrap.hpp"
#include "geometry/sphere_wrap.hpp"
#include "geometry/stub_wrap.hpp"
#include "test_path_support.hpp"

using namespace girdle;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double R = 0.04628;  // DLTa's stub (diameter 0.09256)

Vec3 polar(double rho, double angle_deg, double z = 0.0) {
  const double a = angle_deg * kPi / 180.0;
  return {rho * std::cos(a), rho * std::sin(a), z};
}

// Brute force for the cylinder + cap geodesic: paths from lo (below the seam) to hi (above)
// that wrap the cylinder in the prescribed sense from its tangent point Q by an angle
// Δ ∈ (0, π) up to the seam point W(Δ), then go over the cap: L(Δ) = ℓ_cyl(lo, W) +
// ℓ_cap(W, hi). A geodesic is an interior local minimum of L; this finds them all by a dense
// scan refined by golden sections (no derivatives) and returns the smallest. (A smaller
// value at Δ → 0 would be a path with a kink at the seam: not a geodesic.)
double seamFamilyMinimum(const Vec3& lo, const Vec3& hi, int sense) {
  const double d = std::hypot(lo.x(), lo.y());
  const double theta_q = std::atan2(lo.y(), lo.x()) + sense * std::atan2(std::sqrt(d * d - R * R), R);
  auto length = [&](double delta) {
    const double phi = theta_q + sense * delta;
    const Vec3 w(R * std::cos(phi), R * std::sin(phi), 0.0);
    return wrapCylinderOutside(lo, w, R, sense).length + wrapSphereOutside(w, hi, R).length;
  };
  const int n = 4000;
  std::vector<double> l(n + 1);
  for (int i = 0; i <= n; ++i) l[i] = length(kPi * i / n);
  double best = std::numeric_limits<double>::infinity();
  for (int i = 1; i < n; ++i) {
    if (!(l[i] <= l[i - 1] && l[i] <= l[i + 1])) continue;
    double x0 = kPi * (i - 1) / n, x1 = kPi * (i + 1) / n;
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    for (int k = 0; k < 80; ++k) {
      const double a = x1 - g * (x1 - x0), b = x0 + g * (x1 - x0);
      if (length(a) < length(b))
        x1 = b;
      else
        x0 = a;
    }
    best = std::min(best, length(0.5 * (x0 + x1)));
  }
  return best;
}

TEST(WrappingStub, BothBelowTheSeamIsTheCylinder) {
  const Vec3 a = polar(2 * R, 200, -R), b = polar(2 * R, 340, -2 * R);
  for (int s : {+1, -1}) {
    const SurfaceWrap w = wrapStub(a, b, R, s), c = wrapCylinder(a, b, R, s);
    EXPECT_EQ(w.stub_contact, StubContact::kCylinder);
    EXPECT_NEAR(w.length, c.length, 1e-16);
    const double arc = s > 0 ? kPi / 9 : 5 * kPi / 9;
    EXPECT_NEAR(w.length, std::hypot(2 * std::sqrt(3.0) * R + R * arc, R), 1e-15);
  }
}

TEST(WrappingStub, BothAboveTheSeamIsTheCap) {
  // In the x–z plane, over the top: 20° and 160° elevation at 2R, arc 140° − 120° = 20°.
  const Vec3 a(2 * R * std::cos(0.349065850398866), 0, 2 * R * std::sin(0.349065850398866));
  const Vec3 b(-a.x(), 0, a.z());
  for (int s : {+1, -1}) {  // the cap has no sense
    const SurfaceWrap w = wrapStub(a, b, R, s);
    EXPECT_EQ(w.status, ObstacleStatus::kWrapped);
    EXPECT_EQ(w.stub_contact, StubContact::kCap);
    EXPECT_NEAR(w.length, 2 * std::sqrt(3.0) * R + R * kPi / 9, 1e-15);
    EXPECT_GT(w.first.z(), 0.0);
    EXPECT_GT(w.last.z(), 0.0);
  }
  // A segment above the cap that misses it.
  const SurfaceWrap clear = wrapStub(Vec3(-2 * R, 0, 1.5 * R), Vec3(2 * R, 0.1 * R, 1.2 * R), R, 1);
  EXPECT_EQ(clear.status, ObstacleStatus::kNoContact);
}

TEST(WrappingStub, CylinderThenCapIsTheShortestPathThroughTheSeam) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> rho(1.05 * R, 3.5 * R), ang(-kPi, kPi), zlo(-3 * R, -0.05 * R),
      zhi(0.05 * R, 3 * R);
  int counts[4] = {0, 0, 0, 0};
  double worst = 0.0;
  for (int i = 0; i < 600; ++i) {
    const Vec3 lo = polar(rho(rng), ang(rng) * 180 / kPi, zlo(rng));
    Vec3 hi = polar(rho(rng), ang(rng) * 180 / kPi, zhi(rng));
    if (hi.norm() < 1.05 * R) hi *= 1.05 * R / hi.norm();
    for (int s : {+1, -1}) {
      const SurfaceWrap w = wrapStub(lo, hi, R, s);
      ASSERT_TRUE(std::isfinite(w.length));
      ++counts[static_cast<int>(w.stub_contact)];
      EXPECT_NE(w.status, ObstacleStatus::kNoSolution);
      if (w.stub_contact == StubContact::kNone) {
        EXPECT_NEAR(w.length, (hi - lo).norm(), 1e-15);
        continue;
      }
      if (w.status == ObstacleStatus::kWrapped) EXPECT_GE(w.length, (hi - lo).norm() - 1e-15);
      if (w.stub_contact == StubContact::kCylinderAndCap) {
        // The seam search found the shortest geodesic of its family.
        const double family = seamFamilyMinimum(lo, hi, s);
        EXPECT_NEAR(w.length, family, 1e-12) << i << " s=" << s;
        worst = std::max(worst, std::abs(w.length - family));
        EXPECT_NEAR(w.seam.z(), 0.0, 1e-16);
        EXPECT_NEAR(w.seam.norm(), R, 1e-15);
        EXPECT_LE(w.first.z(), 1e-15);
        EXPECT_GE(w.last.z(), -1e-15);
        // Tangent to the surface at both contact points.
        EXPECT_NEAR(w.t_first.dot(Vec3(w.first.x(), w.first.y(), 0)), 0.0, 1e-14);
        EXPECT_NEAR(w.t_last.dot(w.last), 0.0, 1e-14);
      }
      if (w.stub_contact == StubContact::kCap) EXPECT_GE(std::min(w.first.z(), w.last.z()), -1e-9 * R);
      if (w.stub_contact == StubContact::kCylinder) EXPECT_LE(std::max(w.first.z(), w.last.z()), 1e-9 * R);
    }
  }
  std::printf("stub contacts: none %d, cylinder %d, cap %d, cylinder+cap %d; |L − brute force| ≤ %.2e m\n", counts[0],
              counts[1], counts[2], counts[3], worst);
  EXPECT_GT(counts[1], 50);
  EXPECT_GT(counts[2], 50);
  EXPECT_GT(counts[3], 50);
}

TEST(WrappingStub, ReversedTravelWithReversedSenseIsTheSamePath) {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> rho(1.05 * R, 3.5 * R), ang(-180, 180), z(-3 * R, 3 * R);
  for (int i = 0; i < 500; ++i) {
    Vec3 a = polar(rho(rng), ang(rng), z(rng)), b = polar(rho(rng), ang(rng), z(rng));
    for (Vec3* p : {&a, &b})
      if (p->z() > 0 && p->norm() < 1.05 * R) *p *= 1.05 * R / p->norm();
    const SurfaceWrap f = wrapStub(a, b, R, +1), r = wrapStub(b, a, R, -1);
    EXPECT_NEAR(f.length, r.length, 1e-15);
    EXPECT_EQ(f.stub_contact, r.stub_contact);
    if (f.contact) {
      EXPECT_LT((f.first - r.last).norm(), 1e-14);
      EXPECT_LT((f.grad_a - r.grad_b).norm(), 1e-12);
    }
  }
}

TEST(WrappingStub, SenseSelectsTheSideOfTheCylinderPart) {
  // Below the seam on both sides of the axis, going round it: + passes the −y side.
  const Vec3 a = polar(2 * R, 200, -2 * R), b = polar(2 * R, 340, 0.5 * R);
  const SurfaceWrap p = wrapStub(a, b, R, +1), m = wrapStub(a, b, R, -1);
  ASSERT_TRUE(p.contact && m.contact);
  EXPECT_LT(p.first.y(), 0.0);
  EXPECT_GT(m.first.y(), 0.0);
  EXPECT_GT(p.first.cross(p.t_first).z(), 0.0);
  EXPECT_LT(m.first.cross(m.t_first).z(), 0.0);
}

TEST(WrappingStub, EndPointInsideIsReportedAndContinuous) {
  const Vec3 b = polar(2.5 * R, 150, 1.5 * R);
  for (const Vec3& dir : {Vec3(1, 0, -1.0), Vec3(1, 0.3, 0.8), Vec3(0.2, 1, -0.01)}) {
    // Along a ray from inside to outside the stub surface.
    Vec3 a_in, a_out;
    if (dir.z() >= 0) {
      const Vec3 u = dir.normalized();
      a_in = R * (1 - 1e-10) * u;
      a_out = R * (1 + 1e-10) * u;
    } else {
      const Vec3 u = Vec3(dir.x(), dir.y(), 0).normalized();
      a_in = R * (1 - 1e-10) * u + Vec3(0, 0, dir.z() * R);
      a_out = R * (1 + 1e-10) * u + Vec3(0, 0, dir.z() * R);
    }
    for (int s : {+1, -1}) {
      const SurfaceWrap wi = wrapStub(a_in, b, R, s), wo = wrapStub(a_out, b, R, s);
      EXPECT_EQ(wi.status, ObstacleStatus::kEndPointInside);
      EXPECT_NE(wo.status, ObstacleStatus::kEndPointInside);
      EXPECT_NEAR(wi.length, wo.length, 1e-10);
    }
  }
  const SurfaceWrap deep = wrapStub(Vec3(0, 0, -R), b, R, 1);
  EXPECT_TRUE(std::isfinite(deep.length) && deep.grad_a.allFinite());
}

TEST(WrappingStub, SegmentEntersStub) {
  EXPECT_TRUE(segmentEntersStub(Vec3(-2 * R, 0, -5 * R), Vec3(2 * R, 0, -5 * R), R));
  EXPECT_FALSE(segmentEntersStub(Vec3(-2 * R, 0, 1.1 * R), Vec3(2 * R, 0, 1.1 * R), R));
  EXPECT_TRUE(segmentEntersStub(Vec3(-2 * R, 0, 0.9 * R), Vec3(2 * R, 0, 0.9 * R), R));
  EXPECT_FALSE(segmentEntersStub(Vec3(-2 * R, 1.01 * R, -3 * R), Vec3(2 * R, 1.01 * R, 0.0), R));
  EXPECT_FALSE(segmentEntersStub(Vec3(0.5 * R, 0, 1.5 * R), Vec3(0, 0.5 * R, 3 * R), R));
}

}  // namespace
