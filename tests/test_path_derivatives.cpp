// The generalised force of a unit tension, −(∂L/∂v)ᵀ, against central differences of the
// path length along random directions on the pose manifold (r + h δr, p ⊗ exp(h δω'/2)),
// for every obstacle type and every contact regime, at many random poses, at unit and
// non-unit Euler parameters; the lengthening velocity; and the balance of the tension's
// wrenches (a muscle is an internal force).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <random>

#include "test_path_support.hpp"

using namespace girdle;

namespace {

constexpr double kPi = 3.14159265358979323846;

enum class Kind { kVia, kSphere, kCylinder, kStub, kDoubleCylinder };

const char* kindName(Kind k) {
  switch (k) {
    case Kind::kVia: return "via points";
    case Kind::kSphere: return "sphere";
    case Kind::kCylinder: return "cylinder";
    case Kind::kStub: return "stub";
    case Kind::kDoubleCylinder: return "double cylinder";
  }
  return "?";
}

struct Scenario {
  PathDefinition path;
  std::vector<BodyFrame> frames;
};

// A random path of the given kind whose end points lie in the region where the obstacle
// matters, on random bodies in random poses. Geometry is built in a canonical obstacle frame
// (radius R) and placed by a random rigid motion.
Scenario makeScenario(Kind kind, std::mt19937& rng, double quaternion_norm) {
  std::uniform_real_distribution<double> uni(-1.0, 1.0), pos(0.0, 1.0);
  Scenario sc;
  const int n = 4;
  sc.frames = test::randomFrames(rng, n, quaternion_norm);
  const double R = 0.015 + 0.03 * pos(rng);
  const Mat3 Q = rotationMatrix(test::randomUnitQuaternion(rng));
  const Vec3 c = test::randomVec3(rng, 0.1);
  auto G = [&](const Vec3& p_O) { return Vec3(c + Q * p_O); };
  auto polar = [&](double rho, double ang, double z) { return Vec3(rho * std::cos(ang), rho * std::sin(ang), z); };
  // Bodies: origin, obstacle, insertion (sometimes shared), ground sometimes.
  std::uniform_int_distribution<int> pick(-1, n - 1);
  const int body_o = std::uniform_int_distribution<int>(0, n - 1)(rng);
  const int body_a = pos(rng) < 0.3 ? body_o : pick(rng);
  const int body_b = pos(rng) < 0.3 ? body_o : pick(rng);
  const int sense = pos(rng) < 0.5 ? 1 : -1;
  Vec3 a_O, b_O;
  PathElement obstacle;
  switch (kind) {
    case Kind::kVia:
    case Kind::kSphere: {
      // b roughly opposite a, so that about half of the segments cross the sphere.
      const Vec3 dir = test::randomVec3(rng).normalized();
      a_O = (1.1 + 2.5 * pos(rng)) * R * dir;
      b_O = (1.1 + 2.5 * pos(rng)) * R * (-dir + 0.9 * test::randomVec3(rng).normalized()).normalized();
      obstacle = test::sphereAt(sc.frames, body_o, c, sense * 2 * R);
      break;
    }
    case Kind::kCylinder:
    case Kind::kStub: {
      auto point = [&](bool above_allowed) {
        for (;;) {
          const Vec3 p = polar((0.3 + 3.0 * pos(rng)) * R, kPi * uni(rng), 3 * R * uni(rng));
          const bool outside_cyl = std::hypot(p.x(), p.y()) > 1.05 * R;
          const bool outside_cap = p.norm() > 1.05 * R;
          if (kind == Kind::kCylinder ? outside_cyl : (p.z() <= 0 ? outside_cyl : (above_allowed && outside_cap)))
            return p;
        }
      };
      a_O = point(true);
      b_O = point(true);
      // The stub's interesting case is one end below the seam and one above.
      if (kind == Kind::kStub && pos(rng) < 0.6) {
        while (a_O.z() > -0.1 * R) a_O = point(true);
        while (b_O.z() < 0.1 * R) b_O = point(true);
        if (pos(rng) < 0.5) std::swap(a_O, b_O);
      }
      if (kind == Kind::kCylinder)
        obstacle = test::cylinderAt(sc.frames, body_o, c, Q, sense * 2 * R);
      else
        obstacle = test::stubAt(sc.frames, body_o, c, Q, sense * 2 * R);
      break;
    }
    case Kind::kDoubleCylinder: {
      const Mat3 tilt = Eigen::AngleAxisd(0.5 * uni(rng), Vec3(uni(rng), uni(rng), 0).normalized()).toRotationMatrix();
      const int body_v = pos(rng) < 0.5 ? body_o : std::uniform_int_distribution<int>(0, n - 1)(rng);
      DoubleCylinderObstacle dc;
      dc.first = test::cylinderAt(sc.frames, body_o, c, Q, sense * 2 * R);
      const double Rv = R * (0.6 + 0.3 * uni(rng));
      dc.second = test::cylinderAt(sc.frames, body_v, G(Vec3(4 * R + R * uni(rng), R * uni(rng), R * uni(rng))),
                                   Q * tilt, (pos(rng) < 0.5 ? 1 : -1) * 2 * Rv);
      a_O = Vec3(-1.5 * R + 0.5 * R * uni(rng), -2.5 * R + R * uni(rng), R * uni(rng));
      b_O = Vec3(5.5 * R + 0.5 * R * uni(rng), -2.5 * R + R * uni(rng), R * uni(rng));
      obstacle = dc;
      break;
    }
  }
  sc.path.name = kindName(kind);
  sc.path.elements.push_back(test::fixedAt(sc.frames, body_a, G(a_O + test::randomVec3(rng, 0.3 * R))));
  if (kind == Kind::kVia) {
    sc.path.elements.push_back(test::fixedAt(sc.frames, body_o, G(a_O)));
    sc.path.elements.push_back(test::fixedAt(sc.frames, body_b, G(b_O)));
  } else {
    sc.path.elements.push_back(test::fixedAt(sc.frames, body_a, G(a_O)));
    sc.path.elements.push_back(obstacle);
    sc.path.elements.push_back(test::fixedAt(sc.frames, body_b, G(b_O)));
  }
  sc.path.elements.push_back(test::fixedAt(sc.frames, body_b, G(b_O + test::randomVec3(rng, 0.3 * R))));
  validatePath(sc.path, n);
  return sc;
}

std::string regimeOf(const PathState& s) {
  if (s.obstacles.empty()) return "none";
  const ObstacleState& o = s.obstacles[0];
  std::string r(toString(o.part_status[0]));
  if (o.kind == ObstacleKind::kDoubleCylinder) r += "/" + std::string(toString(o.part_status[1]));
  if (o.kind == ObstacleKind::kStub) r += "/" + std::string(toString(o.stub_contact));
  return r;
}

void checkKind(Kind kind, double quaternion_norm, int poses, int min_wrapped) {
  std::mt19937 rng(1000 + static_cast<int>(kind) + static_cast<int>(100 * quaternion_norm));
  double worst = 0.0, worst_rel = 0.0;
  int compared = 0, wrapped = 0;
  std::map<std::string, int> regimes;
  for (int i = 0; i < poses; ++i) {
    const Scenario sc = makeScenario(kind, rng, quaternion_norm);
    const PathState s = evaluatePath(sc.path, sc.frames);
    ASSERT_TRUE(std::isfinite(s.length));
    EXPECT_NE(s.worstStatus(), ObstacleStatus::kNoSolution) << kindName(kind) << " pose " << i;
    ++regimes[regimeOf(s)];
    if (!s.obstacles.empty() && touchesSurface(s.obstacles[0].status)) ++wrapped;
    for (int d = 0; d < 3; ++d) {
      const Eigen::VectorXd dv = test::randomDirection(rng, static_cast<int>(sc.frames.size()));
      const test::FdResult r = test::lengthDerivativeCheck(sc.path, sc.frames, dv);
      if (!r.comparable) continue;
      ++compared;
      const double err = std::abs(r.analytic - r.numeric);
      worst = std::max(worst, err);
      worst_rel = std::max(worst_rel, err / std::max(1.0, std::abs(r.analytic)));
      EXPECT_LT(err, 1e-6 * std::max(1.0, std::abs(r.analytic)))
          << kindName(kind) << " pose " << i << " regime " << regimeOf(s) << " analytic " << r.analytic << " numeric "
          << r.numeric;
    }
  }
  std::printf(
      "%-16s |p|=%.1f: %d directions compared, max |analytic − central difference| = %.2e (rel %.2e);"
      " regimes:",
      kindName(kind), quaternion_norm, compared, worst, worst_rel);
  for (const auto& [name, count] : regimes) std::printf(" %s %d,", name.c_str(), count);
  std::printf("\n");
  EXPECT_GT(compared, 2 * poses);
  EXPECT_GE(wrapped, min_wrapped);
}

TEST(PathDerivatives, ViaPointsOnly) { checkKind(Kind::kVia, 1.0, 200, 0); }
TEST(PathDerivatives, Sphere) { checkKind(Kind::kSphere, 1.0, 400, 150); }
TEST(PathDerivatives, Cylinder) { checkKind(Kind::kCylinder, 1.0, 400, 150); }
TEST(PathDerivatives, Stub) { checkKind(Kind::kStub, 1.0, 600, 150); }
TEST(PathDerivatives, DoubleCylinder) { checkKind(Kind::kDoubleCylinder, 1.0, 400, 150); }
TEST(PathDerivatives, NonUnitEulerParameters) {
  for (Kind k : {Kind::kSphere, Kind::kCylinder, Kind::kStub, Kind::kDoubleCylinder}) {
    checkKind(k, 1.3, 100, 20);
    checkKind(k, 0.7, 100, 20);
  }
}

// The stub's three contact regimes, each compared separately (the regimes are where an
// approximate seam rule would break the envelope theorem).
TEST(PathDerivatives, StubEveryRegime) {
  std::mt19937 rng(77);
  std::map<StubContact, double> worst;
  std::map<StubContact, int> count;
  for (int i = 0; i < 1500; ++i) {
    const Scenario sc = makeScenario(Kind::kStub, rng, 1.0);
    const PathState s = evaluatePath(sc.path, sc.frames);
    if (s.obstacles[0].status != ObstacleStatus::kWrapped) continue;
    const StubContact c = s.obstacles[0].stub_contact;
    const Eigen::VectorXd dv = test::randomDirection(rng, 4);
    const test::FdResult r = test::lengthDerivativeCheck(sc.path, sc.frames, dv);
    if (!r.comparable) continue;
    ++count[c];
    worst[c] = std::max(worst[c], std::abs(r.analytic - r.numeric));
  }
  for (StubContact c : {StubContact::kCylinder, StubContact::kCap, StubContact::kCylinderAndCap}) {
    std::printf("stub %-16s: %4d poses, max |analytic − central difference| = %.2e\n", std::string(toString(c)).c_str(),
                count[c], worst[c]);
    EXPECT_GT(count[c], 40) << toString(c);
    EXPECT_LT(worst[c], 1e-6) << toString(c);
  }
}

TEST(PathDerivatives, EndPointInsideDerivativeIsExactToo) {
  // The projected end point is not an envelope case: its derivative is computed explicitly.
  std::mt19937 rng(5);
  int compared = 0;
  for (Kind kind : {Kind::kSphere, Kind::kCylinder, Kind::kStub}) {
    for (int i = 0; i < 200; ++i) {
      Scenario sc = makeScenario(kind, rng, 1.0);
      // Move the origin-side bounding point (element 1) inside the obstacle.
      const FixedPoint& a = std::get<FixedPoint>(sc.path.elements[1]);
      Vec3 centre_G, axis_G;
      int ob = 0;
      std::visit(
          [&](const auto& o) {
            using T = std::decay_t<decltype(o)>;
            if constexpr (std::is_same_v<T, SphereObstacle>) {
              ob = o.body;
              centre_G = sc.frames[ob].pointToGlobal(o.p_BO_B);
              axis_G = Vec3::UnitZ();
            }
            if constexpr (std::is_same_v<T, CylinderObstacle> || std::is_same_v<T, StubObstacle>) {
              ob = o.body;
              centre_G = sc.frames[ob].pointToGlobal(o.p_BO_B);
              axis_G = sc.frames[ob].R_GB * o.R_BO.col(2);
            }
          },
          sc.path.elements[2]);
      const Vec3 a_G = a.body == kGround ? a.p_BP_B : sc.frames[a.body].pointToGlobal(a.p_BP_B);
      // Halfway towards the centre (for the stub along the axis direction below the cap).
      const Vec3 inside =
          centre_G + 0.4 * (a_G - centre_G) - (kind == Kind::kStub ? Vec3(0.01 * axis_G) : Vec3(Vec3::Zero()));
      sc.path.elements[1] = test::fixedAt(sc.frames, a.body, inside);
      const PathState s = evaluatePath(sc.path, sc.frames);
      if (s.obstacles[0].status != ObstacleStatus::kEndPointInside) continue;
      const Eigen::VectorXd dv = test::randomDirection(rng, 4);
      const test::FdResult r = test::lengthDerivativeCheck(sc.path, sc.frames, dv);
      if (!r.comparable) continue;
      ++compared;
      EXPECT_NEAR(r.analytic, r.numeric, 1e-6 * std::max(1.0, std::abs(r.analytic))) << kindName(kind) << " " << i;
    }
  }
  EXPECT_GT(compared, 200);
}

TEST(PathDerivatives, LengtheningVelocityAndForceBlocksAgree) {
  std::mt19937 rng(9);
  for (Kind kind : {Kind::kSphere, Kind::kCylinder, Kind::kStub, Kind::kDoubleCylinder}) {
    for (int i = 0; i < 50; ++i) {
      const Scenario sc = makeScenario(kind, rng, 1.0);
      const int n = static_cast<int>(sc.frames.size());
      const PathState s = evaluatePath(sc.path, sc.frames);
      std::vector<BodyTwist> twists;
      for (int b = 0; b < n; ++b) twists.push_back(test::randomTwist(rng));
      Eigen::VectorXd v(6 * n);
      for (int b = 0; b < n; ++b) v.segment<6>(6 * b) << twists[b].v_GB_G, twists[b].w_GB_B;
      const Eigen::VectorXd grad = lengthGradient(s, n);
      EXPECT_NEAR(lengtheningVelocity(s, twists), grad.dot(v), 1e-12);
      // L̇ against the central difference along v itself.
      const test::FdResult r = test::lengthDerivativeCheck(sc.path, sc.frames, v);
      if (r.comparable)
        EXPECT_NEAR(lengtheningVelocity(s, twists), r.numeric, 1e-6 * std::max(1.0, std::abs(r.numeric)));
      // Sparse blocks = dense vector; a tension F scales it.
      Eigen::VectorXd dense = Eigen::VectorXd::Zero(6 * n);
      for (const BodyForceBlock& b : unitTensionForce(s)) dense.segment<6>(6 * b.body) += b.force;
      EXPECT_LT((dense + grad).norm(), 1e-14);
      Eigen::VectorXd f = Eigen::VectorXd::Zero(6 * n);
      addUnitTensionForce(s, 250.0, f);
      EXPECT_LT((f - 250.0 * dense).norm(), 1e-10);
    }
  }
}

// A muscle's tension is internal: summed over all bodies it carries no net force and no
// net moment about any point (when nothing is attached to the ground).
TEST(PathDerivatives, TensionIsAnInternalForce) {
  std::mt19937 rng(13);
  int checked = 0;
  for (Kind kind : {Kind::kSphere, Kind::kCylinder, Kind::kStub, Kind::kDoubleCylinder}) {
    for (int i = 0; i < 100; ++i) {
      const Scenario sc = makeScenario(kind, rng, 1.0);
      bool grounded = false;
      for (const PathElement& e : sc.path.elements)
        std::visit(
            [&](const auto& x) {
              using T = std::decay_t<decltype(x)>;
              if constexpr (std::is_same_v<T, DoubleCylinderObstacle>)
                grounded |= x.first.body < 0 || x.second.body < 0;
              else
                grounded |= x.body < 0;
            },
            e);
      if (grounded) continue;
      const PathState s = evaluatePath(sc.path, sc.frames);
      Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
      for (const BodyForceBlock& b : unitTensionForce(s)) {
        const BodyFrame& f = sc.frames[b.body];
        const Mat3 R = f.R_GB / f.p_GB.squaredNorm();
        force += b.force.head<3>();
        moment += f.r_GB_G.cross(Vec3(b.force.head<3>())) + R * b.force.tail<3>();
      }
      EXPECT_LT(force.norm(), 1e-12);
      EXPECT_LT(moment.norm(), 1e-12);
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}

// A path whose points and obstacle all sit on one body exerts nothing on it.
TEST(PathDerivatives, PathOnOneBodyExertsNothing) {
  std::mt19937 rng(21);
  const std::vector<BodyFrame> frames = test::randomFrames(rng, 1);
  PathDefinition p;
  p.elements = {FixedPoint{0, Vec3(0.05, 0.02, -0.1)}, StubObstacle{0, Vec3(0.0, 0.0, 0.0), Mat3::Identity(), 0.06},
                FixedPoint{0, Vec3(-0.05, 0.01, 0.08)}};
  const PathState s = evaluatePath(p, frames);
  EXPECT_EQ(s.obstacles[0].status, ObstacleStatus::kWrapped);
  const std::vector<BodyForceBlock> f = unitTensionForce(s);
  for (const BodyForceBlock& b : f) EXPECT_LT(b.force.norm(), 1e-14);
}

}  // namespace
