// Single sphere: great-circle arcs with known answers, invariance under rotation, the
// collinear (plane-less) case, clearing paths, end points inside, geodesic property.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometry/sphere_wrap.hpp"
#include "test_path_support.hpp"

using namespace girdle;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double R = 0.02425;  // BICl's humeral head (diameter 0.0485)

Vec3 polar(double rho, double angle_deg) {
  const double a = angle_deg * kPi / 180.0;
  return {rho * std::cos(a), rho * std::sin(a), 0.0};
}

void expectGeodesic(const SurfaceWrap& w, const Vec3& a, const Vec3& b) {
  ASSERT_TRUE(w.contact);
  EXPECT_NEAR(w.first.norm(), R, 1e-14);
  EXPECT_NEAR(w.last.norm(), R, 1e-14);
  EXPECT_NEAR(w.t_first.dot(w.first), 0.0, 1e-14);
  EXPECT_NEAR(w.t_last.dot(w.last), 0.0, 1e-14);
  // One great circle: a, b, the contact points and the centre are coplanar.
  const Vec3 n = w.first.cross(w.t_first).normalized();
  EXPECT_NEAR(n.dot(a), 0.0, 1e-13);
  EXPECT_NEAR(n.dot(b), 0.0, 1e-13);
  EXPECT_NEAR(n.dot(w.last), 0.0, 1e-13);
  if ((w.first - a).norm() > 1e-9) EXPECT_LT(((w.first - a).normalized() - w.t_first).norm(), 1e-12);
  if ((b - w.last).norm() > 1e-9) EXPECT_LT(((b - w.last).normalized() - w.t_last).norm(), 1e-12);
  EXPECT_NEAR(w.length, (w.first - a).norm() + w.surface_length + (b - w.last).norm(), 1e-14);
}

TEST(WrappingSphere, GreatCircleArcByHand) {
  const Vec3 a = polar(2 * R, 200), b = polar(2 * R, 340);
  const SurfaceWrap w = wrapSphere(a, b, R);
  EXPECT_EQ(w.status, ObstacleStatus::kWrapped);
  EXPECT_NEAR(w.length, 2 * std::sqrt(3.0) * R + R * kPi / 9, 1e-15);
  EXPECT_NEAR(w.surface_length, R * kPi / 9, 1e-15);
  EXPECT_LT((w.first - polar(R, 260)).norm(), 1e-15);
  EXPECT_LT((w.last - polar(R, 280)).norm(), 1e-15);
  expectGeodesic(w, a, b);
  // Reversed travel: the same path backwards.
  const SurfaceWrap r = wrapSphere(b, a, R);
  EXPECT_NEAR(r.length, w.length, 1e-16);
  EXPECT_LT((r.first - w.last).norm(), 1e-15);
}

TEST(WrappingSphere, RotationInvariant) {
  std::mt19937 rng(5);
  const Vec3 a = polar(2 * R, 200), b = polar(3 * R, 350);
  const double reference = wrapSphere(a, b, R).length;
  for (int i = 0; i < 50; ++i) {
    const Mat3 Q = rotationMatrix(test::randomUnitQuaternion(rng));
    const SurfaceWrap w = wrapSphere(Q * a, Q * b, R);
    EXPECT_NEAR(w.length, reference, 1e-15);
    expectGeodesic(w, Q * a, Q * b);
  }
}

TEST(WrappingSphere, CollinearThroughTheCentreIsFinite) {
  // Any plane will do: half a turn minus the two visible arcs of 60°.
  const Vec3 a(-2 * R, 0, 0), b(2 * R, 0, 0);
  const SurfaceWrap w = wrapSphere(a, b, R);
  EXPECT_EQ(w.status, ObstacleStatus::kWrapped);
  EXPECT_NEAR(w.length, 2 * std::sqrt(3.0) * R + R * kPi / 3, 1e-15);
  EXPECT_TRUE(w.grad_a.allFinite() && w.grad_b.allFinite());
  // Next to the collinear case the length is continuous, with a kink (the plane flips):
  // moving b by ε off the line shortens the path by ε/2 whichever way b moves.
  EXPECT_NEAR(wrapSphere(a, Vec3(2 * R, 1e-9, 0), R).length, w.length - 0.5e-9, 1e-15);
  EXPECT_NEAR(wrapSphere(a, Vec3(2 * R, -1e-9, 0), R).length, w.length - 0.5e-9, 1e-15);
  // Radial segment outside the sphere.
  const SurfaceWrap radial = wrapSphere(Vec3(0, 2 * R, 0), Vec3(0, 5 * R, 0), R);
  EXPECT_EQ(radial.status, ObstacleStatus::kNoContact);
  EXPECT_NEAR(radial.length, 3 * R, 1e-16);
}

TEST(WrappingSphere, ClearingPathIsStraightAndSignIsIgnored) {
  const Vec3 a(-3 * R, 1.2 * R, 0.5 * R), b(3 * R, 1.1 * R, -0.5 * R);
  const SurfaceWrap w = wrapSphere(a, b, R);
  EXPECT_EQ(w.status, ObstacleStatus::kNoContact);
  EXPECT_NEAR(w.length, (b - a).norm(), 1e-16);
  // Through evaluatePath a negative diameter gives the same path as a positive one.
  std::mt19937 rng(1);
  const std::vector<BodyFrame> frames = test::randomFrames(rng, 2);
  const Vec3 c(0.05, 0.1, -0.02);
  for (const Vec3& off : {Vec3(0.0, 0.5 * R, 0.0), Vec3(0.0, 2 * R, 0.0)}) {
    PathDefinition p;
    p.elements = {test::fixedAt(frames, 0, c + polar(2 * R, 200) + off), test::sphereAt(frames, 1, c, 2 * R),
                  test::fixedAt(frames, 1, c + polar(2 * R, 340) + off)};
    PathDefinition m = p;
    m.elements[1] = test::sphereAt(frames, 1, c, -2 * R);
    EXPECT_NEAR(evaluatePath(p, frames).length, evaluatePath(m, frames).length, 1e-16);
  }
}

TEST(WrappingSphere, EndPointInsideIsReportedAndFinite) {
  const Vec3 a(0.5 * R, 0, 0), b = polar(2 * R, 120);
  const SurfaceWrap w = wrapSphere(a, b, R);
  EXPECT_EQ(w.status, ObstacleStatus::kEndPointInside);
  EXPECT_NEAR(w.length, 0.5 * R + R * kPi / 3 + std::sqrt(3.0) * R, 1e-15);
  const SurfaceWrap centre = wrapSphere(Vec3::Zero(), b, R);
  EXPECT_TRUE(std::isfinite(centre.length) && centre.grad_a.allFinite());
  const Vec3 dir = Vec3(0.3, -0.8, 0.2).normalized();
  EXPECT_NEAR(wrapSphere(R * (1 + 1e-10) * dir, b, R).length, wrapSphere(R * (1 - 1e-10) * dir, b, R).length, 1e-11);
}

TEST(WrappingSphere, RandomWrapsAreGeodesicsAndShorterThanDetours) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> rho(1.05 * R, 5 * R);
  int wrapped = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec3 a = rho(rng) * test::randomVec3(rng).normalized(), b = rho(rng) * test::randomVec3(rng).normalized();
    const SurfaceWrap w = wrapSphere(a, b, R);
    ASSERT_TRUE(std::isfinite(w.length));
    if (w.status != ObstacleStatus::kWrapped) {
      EXPECT_NEAR(w.length, (b - a).norm(), 1e-15);
      continue;
    }
    ++wrapped;
    expectGeodesic(w, a, b);
    // Any other path through a point of the sphere's surface is not shorter.
    for (int k = 0; k < 5; ++k) {
      const Vec3 p = R * test::randomVec3(rng).normalized();
      const double via = wrapSphere(a, p, R).length + wrapSphere(p, b, R).length;
      EXPECT_GE(via, w.length - 1e-14);
    }
  }
  EXPECT_GT(wrapped, 300);
}

}  // namespace
