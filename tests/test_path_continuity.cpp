// Continuity of the length and of its derivative along smooth motions, sampled every 0.1°,
// through lift-off and regime changes, for every obstacle type. Between consecutive samples
// the length must change as its analytic derivative says (trapezoid rule), and the
// derivative (the moment arm about the sweep axis, m/rad) must not jump. A jump is allowed
// only where a reported status changes to or from kWrongSide / kNoSolution.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>
#include <string>

#include "test_path_support.hpp"

using namespace girdle;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kStep = 0.1 * kPi / 180.0;

std::string regime(const PathState& s) {
  std::string r;
  for (const ObstacleState& o : s.obstacles) {
    r += std::string(toString(o.part_status[0]));
    if (o.kind == ObstacleKind::kDoubleCylinder) r += "+" + std::string(toString(o.part_status[1]));
    if (o.kind == ObstacleKind::kStub) r += ":" + std::string(toString(o.stub_contact));
  }
  return r;
}

bool jumpAllowed(const PathState& a, const PathState& b) {
  auto irregular = [](const PathState& s) {
    for (const ObstacleState& o : s.obstacles)
      for (ObstacleStatus p : o.part_status)
        if (p == ObstacleStatus::kWrongSide || p == ObstacleStatus::kNoSolution) return true;
    return false;
  };
  return (irregular(a) || irregular(b)) && regime(a) != regime(b);
}

struct SweepReport {
  double max_trapezoid_error = 0.0;   // m
  double max_rate_change = 0.0;       // m/rad per step
  double max_rate_spike = 0.0;        // a step's rate change above both neighbours' (m/rad): kinks
  std::vector<std::string> sequence;  // regimes in order of appearance
  int reported_jumps = 0;
};

SweepReport analyse(const std::vector<test::SweepSample>& s) {
  SweepReport r;
  r.sequence.push_back(regime(s[0].state));
  std::vector<double> change(s.size(), 0.0);
  std::vector<bool> skip(s.size(), false);
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    const std::string next = regime(s[i + 1].state);
    if (next != r.sequence.back()) r.sequence.push_back(next);
    if (jumpAllowed(s[i].state, s[i + 1].state)) {
      ++r.reported_jumps;
      skip[i] = true;
      continue;
    }
    const double trapezoid = s[i + 1].length - s[i].length - 0.5 * (s[i].rate + s[i + 1].rate) * kStep;
    r.max_trapezoid_error = std::max(r.max_trapezoid_error, std::abs(trapezoid));
    change[i] = std::abs(s[i + 1].rate - s[i].rate);
    r.max_rate_change = std::max(r.max_rate_change, change[i]);
  }
  for (std::size_t i = 1; i + 2 < s.size(); ++i)
    if (!skip[i - 1] && !skip[i] && !skip[i + 1])
      r.max_rate_spike = std::max(r.max_rate_spike, change[i] - std::max(change[i - 1], change[i + 1]));
  return r;
}

void print(const char* name, const SweepReport& r) {
  std::printf("%-22s trapezoid error ≤ %.1e m, |Δ(dL/dθ)| per 0.1° ≤ %.1e m/rad (spike ≤ %.1e), regimes:", name,
              r.max_trapezoid_error, r.max_rate_change, r.max_rate_spike);
  for (const std::string& s : r.sequence) std::printf(" [%s]", s.c_str());
  std::printf("\n");
}

bool contains(const SweepReport& r, const std::string& regime_name) {
  for (const std::string& s : r.sequence)
    if (s == regime_name) return true;
  return false;
}

// Two bodies: 0 fixed (identity), 1 rotating about `axis` through `centre`.
std::vector<BodyFrame> twoBodies() { return {BodyFrame{}, BodyFrame{}}; }

void expectContinuous(const SweepReport& r) {
  EXPECT_LT(r.max_trapezoid_error, 2e-8);
  // A kink changes the moment arm by a finite amount (~mm) in one step; smooth wrapping
  // changes it by less than 2e-3 m/rad per 0.1°, and never in an isolated spike.
  EXPECT_LT(r.max_rate_change, 2e-3);
  EXPECT_LT(r.max_rate_spike, 1e-4);
}

TEST(PathContinuity, SphereLiftOff) {
  const double R = 0.0242;
  PathDefinition p;
  p.elements = {FixedPoint{0, Vec3(-3 * R, 0.0, 1.0 * R)}, SphereObstacle{0, Vec3::Zero(), 2 * R},
                FixedPoint{1, Vec3(3 * R, 0.0, -0.8 * R)}};
  test::RotatingBody m{1, Vec3::UnitZ(), Vec3::Zero(), BodyFrame{}};
  const SweepReport r = analyse(test::sweep(p, twoBodies(), m, -1.2, 1.2, kStep));
  print("sphere", r);
  expectContinuous(r);
  EXPECT_TRUE(contains(r, "no_contact") && contains(r, "wrapped"));
  EXPECT_EQ(r.reported_jumps, 0);
}

TEST(PathContinuity, CylinderLiftOffHelical) {
  const double R = 0.025;
  for (double sense : {+1.0, -1.0}) {
    PathDefinition p;
    p.elements = {FixedPoint{0, Vec3(-3 * R, 0.0, -0.03)},
                  CylinderObstacle{0, Vec3::Zero(), Mat3::Identity(), sense * 2 * R},
                  FixedPoint{1, Vec3(3 * R, 0.0, 0.05)}};
    test::RotatingBody m{1, Vec3::UnitZ(), Vec3::Zero(), BodyFrame{}};
    // For + the allowed side is θ < 0 (the axis left of the path): lift-off near −39°.
    const SweepReport r =
        analyse(test::sweep(p, twoBodies(), m, sense > 0 ? -1.2 : -0.3, sense > 0 ? 0.3 : 1.2, kStep));
    print(sense > 0 ? "cylinder +" : "cylinder −", r);
    expectContinuous(r);
    EXPECT_TRUE(contains(r, "no_contact") && contains(r, "wrapped"));
    EXPECT_EQ(r.reported_jumps, 0);
  }
}

TEST(PathContinuity, CylinderHalfTurnJumpIsReported) {
  // The insertion swings round the cylinder until the prescribed wrap exceeds half a turn.
  const double R = 0.025;
  PathDefinition p;
  p.elements = {FixedPoint{0, Vec3(-2 * R, 0.0, 0.0)}, CylinderObstacle{0, Vec3::Zero(), Mat3::Identity(), 2 * R},
                FixedPoint{1, Vec3(2 * R, 0.0, 0.01)}};
  test::RotatingBody m{1, Vec3::UnitZ(), Vec3::Zero(), BodyFrame{}};
  const std::vector<test::SweepSample> s = test::sweep(p, twoBodies(), m, 0.0, 2.8, kStep);
  const SweepReport r = analyse(s);
  print("cylinder half turn", r);
  expectContinuous(r);
  EXPECT_TRUE(contains(r, "wrong_side"));
  EXPECT_EQ(r.reported_jumps, 1);
  // The jump really is a jump (so the rule is needed), and it happens at the status change.
  for (std::size_t i = 0; i + 1 < s.size(); ++i)
    if (jumpAllowed(s[i].state, s[i + 1].state)) EXPECT_GT(std::abs(s[i + 1].length - s[i].length), 1e-3);
}

PathDefinition deltoidLikeStub(double R, double sense, double origin_y, double insertion_y) {
  PathDefinition p;
  p.elements = {FixedPoint{1, Vec3(0.0, origin_y, 2.2 * R)},
                StubObstacle{0, Vec3::Zero(), Mat3::Identity(), sense * 2 * R},
                FixedPoint{0, Vec3(1.3 * R, insertion_y, -3.0 * R)}};
  return p;
}

TEST(PathContinuity, StubThroughAllRegimes) {
  // Cap centre at the origin, cylinder along −z, insertion on the cylinder side (body 0);
  // the origin's body swings about the y axis through the cap centre, from the −x side,
  // over the top, down the +x side: like a deltoid over the humeral head. The path goes
  // cylinder → cylinder + cap → cap → off, with no jump. (Mirroring y flips the sense.)
  const double R = 0.0463;
  for (double sense : {+1.0, -1.0}) {
    const PathDefinition p = deltoidLikeStub(R, sense, -0.3 * R * sense, -0.2 * R * sense);
    test::RotatingBody m{1, Vec3::UnitY(), Vec3::Zero(), BodyFrame{}};
    const SweepReport r = analyse(test::sweep(p, twoBodies(), m, -2.0, 1.0, kStep));
    print(sense > 0 ? "stub +" : "stub −", r);
    expectContinuous(r);
    EXPECT_TRUE(contains(r, "wrapped:cylinder")) << sense;
    EXPECT_TRUE(contains(r, "wrapped:cylinder_and_cap")) << sense;
    EXPECT_TRUE(contains(r, "wrapped:cap")) << sense;
    EXPECT_TRUE(contains(r, "no_contact:none")) << sense;
    EXPECT_EQ(r.reported_jumps, 0) << sense;
  }
}

TEST(PathContinuity, StubSenseConflictIsReported) {
  // The same swing with the origin on the other side of the plane: over the cap the path
  // would have to turn round the cylinder against the prescribed sense. The length jumps
  // there, and only where the status says kWrongSide.
  const double R = 0.0463;
  const PathDefinition p = deltoidLikeStub(R, +1.0, 0.3 * R, -0.2 * R);
  test::RotatingBody m{1, Vec3::UnitY(), Vec3::Zero(), BodyFrame{}};
  const SweepReport r = analyse(test::sweep(p, twoBodies(), m, -2.0, 1.0, kStep));
  print("stub sense conflict", r);
  // Near the fold where the cylinder + cap minimum disappears, dΔ*/dθ grows without bound:
  // L' stays continuous but L'' is large, so the trapezoid bound is looser here.
  EXPECT_LT(r.max_trapezoid_error, 1e-6);
  EXPECT_LT(r.max_rate_spike, 1e-4);
  EXPECT_TRUE(contains(r, "wrong_side:none"));
  EXPECT_GE(r.reported_jumps, 2);
}

TEST(PathContinuity, StubAboutTheAxis) {
  // The insertion circles the axis just above the seam: the path goes from clear, over the
  // cap, onto the cylinder, until the prescribed sense would need more than half a turn.
  const double R = 0.0463;
  PathDefinition p;
  p.elements = {FixedPoint{0, Vec3(2.2 * R, 0.0, -1.0 * R)}, StubObstacle{0, Vec3::Zero(), Mat3::Identity(), 2 * R},
                FixedPoint{1, Vec3(1.5 * R, 0.2 * R, 0.9 * R)}};
  test::RotatingBody m{1, Vec3::UnitZ(), Vec3::Zero(), BodyFrame{}};
  const SweepReport r = analyse(test::sweep(p, twoBodies(), m, -3.0, 3.0, kStep));
  print("stub about the axis", r);
  expectContinuous(r);
  EXPECT_GE(r.sequence.size(), 3u);
  EXPECT_TRUE(contains(r, "wrapped:cap"));
}

TEST(PathContinuity, DoubleCylinderBeltTransitions) {
  const double R = 0.03;
  DoubleCylinderObstacle dc;
  dc.first = CylinderObstacle{0, Vec3(-3 * R, 0, 0), Mat3::Identity(), -2 * R};
  {
    // Body 1 (cylinder V and the insertion) swings about an axis through U's centre until
    // U lifts off.
    dc.second = CylinderObstacle{1, Vec3(3 * R, 0, 0), Mat3::Identity(), -2 * R};
    PathDefinition p;
    p.elements = {FixedPoint{0, Vec3(-4 * R, -3 * R, 0.0)}, dc, FixedPoint{1, Vec3(4 * R, -3 * R, 0.04)}};
    test::RotatingBody m{1, Vec3(0.1, 0.0, 1.0), Vec3(-3 * R, 0.0, 0.0), BodyFrame{}};
    const SweepReport r = analyse(test::sweep(p, twoBodies(), m, -1.4, 2.2, kStep));
    print("double cylinder, U off", r);
    expectContinuous(r);
    EXPECT_TRUE(contains(r, "wrapped+wrapped"));
    EXPECT_TRUE(contains(r, "no_contact+wrapped"));
    EXPECT_EQ(r.reported_jumps, 0);
  }
  {
    // V fixed; the insertion swings about V's axis until V lifts off.
    dc.second = CylinderObstacle{0, Vec3(3 * R, 0, 0), Mat3::Identity(), -2 * R};
    PathDefinition p;
    p.elements = {FixedPoint{0, Vec3(-4 * R, -3 * R, 0.0)}, dc, FixedPoint{1, Vec3(4 * R, -3 * R, 0.04)}};
    test::RotatingBody m{1, Vec3::UnitZ(), Vec3(3 * R, 0.0, 0.0), BodyFrame{}};
    const SweepReport r = analyse(test::sweep(p, twoBodies(), m, -1.4, 2.2, kStep));
    print("double cylinder, V off", r);
    expectContinuous(r);
    EXPECT_TRUE(contains(r, "wrapped+wrapped"));
    EXPECT_TRUE(contains(r, "wrapped+no_contact"));
    EXPECT_EQ(r.reported_jumps, 0);
  }
}

}  // namespace
