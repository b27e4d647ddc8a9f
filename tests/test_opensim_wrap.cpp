// OpenSim's wrap objects (geometry/opensim_wrap.hpp) on single segments against closed-form
// lengths, their quadrant and finite-length rules, and the arm26 paths along OpenSim's test
// motion: length continuity and moment arm = −dL/dq (finite differences).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "geometry/opensim_wrap.hpp"
#include "geometry/path_evaluation.hpp"
#include "io/osim_muscle_reader.hpp"
#include "io/storage.hpp"
#include "motion/opensim_motion.hpp"
#include "multibody/assembly.hpp"

using namespace girdle;

namespace {

OsimWrapObject cylinder(double radius, double length, const std::string& quadrant = "all") {
  OsimWrapObject o;
  o.shape = OsimWrapShape::kCylinder;
  o.radius = radius;
  o.length = length;
  EXPECT_TRUE(parseOsimQuadrant(quadrant, o.quadrant_axis, o.quadrant_sign));
  return o;
}

// The cylinder geodesic from (d, 0, z1) to (d cos γ, d sin γ, z2), the short way.
double cylinderGeodesic(double R, double d, double gamma, double dz) {
  const double t = std::sqrt(d * d - R * R), wrap = gamma - 2.0 * std::acos(R / d);
  return std::hypot(2.0 * t + R * wrap, dz);
}

}  // namespace

TEST(OsimWrap, QuadrantNames) {
  int axis = 0, sign = 0;
  ASSERT_TRUE(parseOsimQuadrant("-y", axis, sign));
  EXPECT_EQ(axis, 1);
  EXPECT_EQ(sign, -1);
  ASSERT_TRUE(parseOsimQuadrant("x", axis, sign));
  EXPECT_EQ(axis, 0);
  EXPECT_EQ(sign, 1);
  ASSERT_TRUE(parseOsimQuadrant(" all ", axis, sign));
  EXPECT_EQ(axis, -1);
  EXPECT_FALSE(parseOsimQuadrant("w", axis, sign));
  EXPECT_FALSE(parseOsimQuadrant("+xy", axis, sign));
}

TEST(OsimWrap, CylinderGeodesicLength) {
  const double R = 0.02, d = 0.05;
  for (double gamma : {2.5, 2.8, 3.1}) {  // chords pass within R of the axis
    for (double dz : {0.0, 0.01, -0.03}) {
      const Vec3 p1(d, 0.0, -0.5 * dz), p2(d * std::cos(gamma), d * std::sin(gamma), 0.5 * dz);
      const OsimSegmentWrap w = wrapOsimSegment(cylinder(R, 0.2), p1, p2);
      ASSERT_EQ(w.action, OsimWrapAction::kMandatory) << gamma;
      EXPECT_NEAR(w.length(p1, p2), cylinderGeodesic(R, d, gamma, dz), 1e-12);
      // Tangent points on the surface; the straight parts tangent to it (perpendicular to
      // the radius in the cross-section).
      for (const auto& [r, p] : {std::pair{w.r1, p1}, std::pair{w.r2, p2}}) {
        EXPECT_NEAR(std::hypot(r.x(), r.y()), R, 1e-12);
        EXPECT_NEAR((p - r).head<2>().dot(r.head<2>()), 0.0, 1e-12);
      }
    }
  }
}

TEST(OsimWrap, CylinderWrapsOnlyWhenPenetratedUnlessAQuadrantSaysSo) {
  const double R = 0.02;
  // A segment passing 3 cm from the axis on the −x side.
  const Vec3 p1(-0.03, -0.08, 0.0), p2(-0.03, 0.08, 0.0);
  EXPECT_EQ(wrapOsimSegment(cylinder(R, 0.2), p1, p2).action, OsimWrapAction::kNoWrap);
  EXPECT_EQ(wrapOsimSegment(cylinder(R, 0.2, "-x"), p1, p2).action, OsimWrapAction::kNoWrap);
  // Both end points on the inactive side of "+x": the path goes round the +x side.
  const OsimSegmentWrap w = wrapOsimSegment(cylinder(R, 0.2, "+x"), p1, p2);
  ASSERT_EQ(w.action, OsimWrapAction::kWrapped);
  EXPECT_GT(w.r1.x(), 0.0);
  EXPECT_GT(w.r2.x(), 0.0);
  const double d = p1.norm(), t = std::sqrt(d * d - R * R);
  const double gamma = 2.0 * std::atan2(0.08, -0.03);  // angle from p1 to p2 round +x
  EXPECT_NEAR(w.length(p1, p2), 2.0 * t + R * (gamma - 2.0 * std::acos(R / d)), 1e-12);
  // Penetrating segments wrap whatever the quadrant; "-x" takes the −x side, "+x" the +x side.
  const Vec3 q1(-0.01, -0.08, 0.0), q2(-0.01, 0.08, 0.0);
  const OsimSegmentWrap minus = wrapOsimSegment(cylinder(R, 0.2, "-x"), q1, q2);
  const OsimSegmentWrap plus = wrapOsimSegment(cylinder(R, 0.2, "+x"), q1, q2);
  ASSERT_EQ(minus.action, OsimWrapAction::kMandatory);
  ASSERT_EQ(plus.action, OsimWrapAction::kWrapped);  // both ends on the inactive side
  EXPECT_LT(minus.length(q1, q2), plus.length(q1, q2));
  // An end point inside the radius: no wrap.
  EXPECT_EQ(wrapOsimSegment(cylinder(R, 0.2), Vec3(0.01, 0.0, 0.0), p2).action, OsimWrapAction::kInside);
}

TEST(OsimWrap, FiniteCylinderLetsPathsPastItsEnds) {
  const double R = 0.02;
  const Vec3 p1(0.05, 0.0, 0.10), p2(-0.05, 0.01, 0.12);  // crosses the axis line at z ≈ 0.11
  EXPECT_EQ(wrapOsimSegment(cylinder(R, 0.1), p1, p2).action, OsimWrapAction::kNoWrap);
  EXPECT_EQ(wrapOsimSegment(cylinder(R, 0.3), p1, p2).action, OsimWrapAction::kMandatory);
}

TEST(OsimWrap, SphereGreatCircle) {
  OsimWrapObject o;
  o.shape = OsimWrapShape::kSphere;
  o.radius = 0.03;
  const Vec3 p1(0.06, -0.05, 0.01), p2(-0.05, 0.06, -0.02);
  const OsimSegmentWrap w = wrapOsimSegment(o, p1, p2);
  ASSERT_EQ(w.action, OsimWrapAction::kMandatory);
  const double R = o.radius, gamma = std::acos(p1.normalized().dot(p2.normalized()));
  const double expected = std::sqrt(p1.squaredNorm() - R * R) + std::sqrt(p2.squaredNorm() - R * R) +
                          R * (gamma - std::acos(R / p1.norm()) - std::acos(R / p2.norm()));
  EXPECT_NEAR(w.length(p1, p2), expected, 1e-12);
  EXPECT_NEAR(w.r1.norm(), R, 1e-12);
  EXPECT_NEAR(w.r2.norm(), R, 1e-12);
}

TEST(OsimWrap, EllipsoidWithEqualRadiiIsTheSphere) {
  OsimWrapObject e;
  e.shape = OsimWrapShape::kEllipsoid;
  e.radii = Vec3::Constant(0.03);
  OsimWrapObject s;
  s.shape = OsimWrapShape::kSphere;
  s.radius = 0.03;
  const Vec3 p1(0.06, -0.05, 0.01), p2(-0.05, 0.06, -0.02);
  const OsimSegmentWrap we = wrapOsimSegment(e, p1, p2), ws = wrapOsimSegment(s, p1, p2);
  ASSERT_EQ(we.action, OsimWrapAction::kMandatory);
  EXPECT_NEAR(we.length(p1, p2), ws.length(p1, p2), 1e-9);
  EXPECT_LT((we.r1 - ws.r1).norm(), 1e-7);
  EXPECT_LT((we.r2 - ws.r2).norm(), 1e-7);
}

TEST(OsimWrap, EllipsoidWrapsOnlyWhenPenetratedAndOnTheQuadrantSide) {
  OsimWrapObject e;
  e.shape = OsimWrapShape::kEllipsoid;
  e.radii = Vec3(0.04, 0.02, 0.03);
  const Vec3 p1(-0.08, 0.005, 0.0), p2(0.08, 0.005, 0.0);  // through the ellipsoid, just above the centre
  EXPECT_EQ(wrapOsimSegment(e, p1 + Vec3(0, 0.03, 0), p2 + Vec3(0, 0.03, 0)).action, OsimWrapAction::kNoWrap);
  const OsimSegmentWrap free = wrapOsimSegment(e, p1, p2);
  ASSERT_EQ(free.action, OsimWrapAction::kMandatory);
  EXPECT_GT(free.r1.y() + free.r2.y(), 0.0);  // the near (+y) side
  ASSERT_TRUE(parseOsimQuadrant("-y", e.quadrant_axis, e.quadrant_sign));
  const OsimSegmentWrap forced = wrapOsimSegment(e, p1, p2);
  ASSERT_EQ(forced.action, OsimWrapAction::kMandatory);
  EXPECT_GT(forced.length(p1, p2), free.length(p1, p2));
  // The planar section here is the ellipse x²/a² + y²/b² = 1 (z = 0); tangent points on it.
  for (const Vec3& r : {free.r1, free.r2, forced.r1, forced.r2}) {
    EXPECT_NEAR(r.z(), 0.0, 1e-12);
    EXPECT_NEAR(std::pow(r.x() / 0.04, 2) + std::pow(r.y() / 0.02, 2), 1.0, 1e-9);
  }
}

namespace {

const std::string kDir = std::string(GIRDLE_TEST_DATA) + "/opensim-arm26/";

struct Arm26Paths {
  OsimModel osim = readOsimFile(kDir + "arm26.osim");
  std::vector<MuscleSegment> segments = [this] {
    std::vector<std::string> w;
    return readOsimMusclesFile(kDir + "arm26.osim", osim, {}, w);
  }();
  Workspace ws{osim.model};

  std::vector<PathState> at(const Eigen::VectorXd& q) {
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(q.size());
    setPositions(osim.model, ws, composeState(osim.model, osim.joints, q, zero, zero).q);
    std::vector<PathState> out;
    for (const MuscleSegment& s : segments) out.push_back(evaluatePath(s.path, ws));
    return out;
  }
  // Moment arm −dL/dq_c from the unit-tension generalised force: Q · J_c, J_c the motion of
  // a unit rate of coordinate c.
  double momentArm(const Eigen::VectorXd& q, const PathState& s, int c) {
    Eigen::VectorXd rate = Eigen::VectorXd::Zero(q.size());
    rate[c] = 1.0;
    const CartesianState st = composeState(osim.model, osim.joints, q, rate, Eigen::VectorXd::Zero(q.size()));
    return -lengthGradient(s, osim.model.bodyCount()).dot(st.v);
  }
};

}  // namespace

TEST(OsimWrap, Arm26PathsImportWithTheirWraps) {
  Arm26Paths a;
  ASSERT_EQ(a.segments.size(), 6u);
  EXPECT_EQ(a.segments[0].path.opensim_wraps.size(), 3u);  // TRIlong: TRI, TRIlonghh, TRIlongglen
  EXPECT_EQ(a.segments[0].path.opensim_wraps[2].object.body, kGround);
  EXPECT_EQ(a.segments[0].path.opensim_wraps[1].object.shape, OsimWrapShape::kEllipsoid);
  const OsimPathWrap& bic = a.segments[3].path.opensim_wraps.at(0);  // BIClong over BIClonghh, range 2 3
  EXPECT_EQ(bic.range_first, 1);
  EXPECT_EQ(bic.range_last, 2);
  EXPECT_EQ(bic.object.quadrant_axis, 1);
  EXPECT_EQ(bic.object.quadrant_sign, -1);
  EXPECT_TRUE(a.segments[4].path.opensim_wraps.empty());  // BICshort
  EXPECT_NO_THROW(MusculoskeletalModel(a.osim.model, a.segments));
}

TEST(OsimWrap, Arm26LengthsContinuousAndMomentArmsAreMinusDLdq) {
  // The elbow swept over its range at three shoulder angles; the TRI cylinder engages the
  // triceps with flexion.
  Arm26Paths a;
  const double h = 1e-6, step = 0.01;
  std::vector<int> wrapped(a.segments.size(), 0);
  for (double shoulder : {-0.3, 0.0, 0.5}) {
    std::vector<double> last(a.segments.size(), std::nan("")), last_arm(a.segments.size(), 0.0);
    for (double elbow = 0.0; elbow <= 2.2; elbow += step) {
      const Eigen::Vector2d q(shoulder, elbow);
      const std::vector<PathState> s = a.at(q);
      for (std::size_t m = 0; m < s.size(); ++m) {
        const double arm = a.momentArm(q, s[m], 1);
        // Continuity: the step's change is what the moment arms predict, to second order.
        if (!std::isnan(last[m]))
          EXPECT_NEAR(s[m].length - last[m], -0.5 * (arm + last_arm[m]) * step, 2e-5)
              << a.segments[m].name << " at shoulder " << shoulder << ", elbow " << elbow;
        last[m] = s[m].length;
        last_arm[m] = arm;
        int bent = 0;
        bool ellipsoid = false;
        for (const ObstacleState& o : s[m].obstacles) {
          if (o.status != ObstacleStatus::kWrapped) continue;
          ++bent;
          ellipsoid = ellipsoid || o.kind == ObstacleKind::kWrapEllipsoid;
        }
        wrapped[m] += bent > 0;
        for (int c = 0; c < 2; ++c) {
          Eigen::Vector2d qp = q, qm = q;
          qp[c] += h;
          qm[c] -= h;
          const std::vector<PathState> sp = a.at(qp), sm = a.at(qm);
          // Skip the rare step where a wrap switches on between q − h and q + h.
          bool same = true;
          for (std::size_t k = 0; k < s[m].obstacles.size(); ++k)
            same = same && sp[m].obstacles[k].status == sm[m].obstacles[k].status;
          if (!same) continue;
          const double fd = -(sp[m].length - sm[m].length) / (2.0 * h);
          // One geodesic wrap (a cylinder) satisfies the envelope theorem exactly. The
          // ellipsoid's planar section, and several wraps iterated only to OpenSim's 0.5 mm,
          // are not exact minimisers: there only closeness is asked (OpenSim applies the
          // same forces).
          const double tol = bent <= 1 && !ellipsoid ? 1e-7 : 5e-4;  // BIClonghh: 2.6e-4 at worst
          EXPECT_NEAR(a.momentArm(q, s[m], c), fd, tol)
              << a.segments[m].name << " coordinate " << c << " at shoulder " << shoulder << ", elbow " << elbow;
        }
      }
    }
  }
  // The triceps wrap the TRI cylinder over part of the sweep.
  for (int m : {1, 2})
    EXPECT_GT(wrapped[static_cast<std::size_t>(m)], 0) << a.segments[static_cast<std::size_t>(m)].name;
}

TEST(OsimWrap, RangeLimitsTheSegmentsAWrapIsTriedOn) {
  // Three ground points: P1 → P2 crosses a cylinder at the origin; P2 → P3 passes far away.
  PathDefinition path;
  path.name = "test";
  path.elements = {FixedPoint{kGround, Vec3(0.05, -0.001, 0.0)}, FixedPoint{kGround, Vec3(-0.05, 0.001, 0.0)},
                   FixedPoint{kGround, Vec3(-0.05, 0.2, 0.0)}};
  OsimPathWrap w;
  w.object = cylinder(0.02, 0.1);
  path.opensim_wraps = {w};
  validatePath(path, 0);
  const std::vector<BodyFrame> none;
  const PathState all = evaluatePath(path, none);
  ASSERT_EQ(all.obstacles.size(), 1u);
  EXPECT_EQ(all.obstacles[0].status, ObstacleStatus::kWrapped);
  ASSERT_EQ(all.points.size(), 5u);  // P1, two tangent points, P2, P3
  EXPECT_EQ(all.points[1].kind, PathPointKind::kContactFirst);
  const double straight = 0.1 + 0.2;
  EXPECT_GT(all.length, straight);
  // The same wrap restricted to points 2 to 3 (OpenSim's range "2 3") leaves P1 → P2 straight.
  path.opensim_wraps[0].range_first = 1;
  path.opensim_wraps[0].range_last = 2;
  const PathState ranged = evaluatePath(path, none);
  EXPECT_EQ(ranged.obstacles[0].status, ObstacleStatus::kNoContact);
  EXPECT_EQ(ranged.points.size(), 3u);
  EXPECT_NEAR(ranged.length, (Vec3(0.05, -0.001, 0) - Vec3(-0.05, 0.001, 0)).norm() + 0.199, 1e-12);
  // A range that names no segment is refused.
  path.opensim_wraps[0].range_first = 2;
  EXPECT_THROW(validatePath(path, 0), ModelError);
}

TEST(OsimWrap, TwoWrapsOnOneSegmentAreIteratedToAConsistentPath) {
  // Two cylinders side by side across one segment: each wraps on the path the other left.
  PathDefinition path;
  path.name = "two";
  path.elements = {FixedPoint{kGround, Vec3(-0.1, 0.0, 0.0)}, FixedPoint{kGround, Vec3(0.1, 0.0, 0.0)}};
  OsimPathWrap a, b;
  a.object = cylinder(0.01, 0.1);
  a.object.name = "a";
  a.object.p_BO_B = Vec3(-0.03, -0.005, 0.0);
  b.object = cylinder(0.01, 0.1);
  b.object.name = "b";
  b.object.p_BO_B = Vec3(0.03, -0.005, 0.0);
  path.opensim_wraps = {a, b};
  validatePath(path, 0);
  const PathState s = evaluatePath(path, std::vector<BodyFrame>{});
  ASSERT_EQ(s.points.size(), 6u);
  EXPECT_EQ(s.obstacles[0].status, ObstacleStatus::kWrapped);
  EXPECT_EQ(s.obstacles[1].status, ObstacleStatus::kWrapped);
  // By symmetry the path is the two-cylinder belt: over both tops, with the straight part
  // between them tangent to both (the common tangent at y = −0.005 + 0.01).
  EXPECT_NEAR(s.points[2].p_GP_G.y(), 0.005, 1e-3);
  EXPECT_NEAR(s.points[3].p_GP_G.y(), 0.005, 1e-3);
  EXPECT_GT(s.length, 0.2);
  // Every point is on or outside both cylinders.
  for (const PathPoint& p : s.points)
    for (const Vec3& c : {a.object.p_BO_B, b.object.p_BO_B}) EXPECT_GT((p.p_GP_G - c).head<2>().norm(), 0.01 - 1e-9);
}
