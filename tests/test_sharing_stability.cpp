// Joint stability in the sharing problem: the geometry of the glenohumeral stability
// polygon and the glenoid frame; a GH force outside the polygon cut back to its boundary;
// and the signs of the GH and ST reactions checked on free bodies built with the real
// multibody constraints (docs/conventions.md: constraint k applies −Φ_{k,X}ᵀ λ_k to body X;
// λ_ST < 0 is compression).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "multibody/assembly.hpp"
#include "multibody/dynamics.hpp"
#include "multibody/model.hpp"
#include "multibody/workspace.hpp"
#include "optim/sharing_results.hpp"
#include "optim/sharing_solver.hpp"
#include "optim/stability_constraints.hpp"

using namespace girdle;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

SolverOptions tight() {
  SolverOptions o;
  o.ipopt.tol = 1e-10;
  return o;
}

}  // namespace

TEST(GlenohumeralPolygon, VerticesLieOnTheBoundaryAndChordsInterpolate) {
  const StabilityPolygon poly;
  for (int d = 0; d < 8; ++d) {
    const double th = 45.0 * d * kDeg;
    const Eigen::Vector2d v = kLippittMatsenRatios[d] * Eigen::Vector2d(std::cos(th), std::sin(th));
    EXPECT_NEAR(poly.margin(v), 0.0, 1e-14) << d;
    EXPECT_NEAR(poly.limitAt(th), kLippittMatsenRatios[d], 1e-14) << d;
    // The midpoint of a chord is on the boundary, and the limit there is the chord's.
    const double th1 = 45.0 * (d + 1) * kDeg;
    const Eigen::Vector2d w = kLippittMatsenRatios[(d + 1) % 8] * Eigen::Vector2d(std::cos(th1), std::sin(th1));
    const Eigen::Vector2d mid = 0.5 * (v + w);
    EXPECT_NEAR(poly.margin(mid), 0.0, 1e-14);
    EXPECT_NEAR(poly.limitAt(std::atan2(mid.y(), mid.x())), mid.norm(), 1e-12);
    EXPECT_EQ(poly.closestEdge(mid), d);
    EXPECT_GT(poly.edgeDistance(d), 0.0);
    EXPECT_LE(poly.edgeDistance(d), std::min(kLippittMatsenRatios[d], kLippittMatsenRatios[(d + 1) % 8]));
  }
  double closest = 1.0;
  for (int d = 0; d < 8; ++d) closest = std::min(closest, poly.edgeDistance(d));
  EXPECT_NEAR(poly.margin(Eigen::Vector2d::Zero()), closest, 1e-15);
  EXPECT_LT(poly.margin(Eigen::Vector2d(0.52, 0.0)), 0.0);  // beyond the 0° limit of 51 %
  EXPECT_GT(poly.margin(Eigen::Vector2d(0.50, 0.0)), 0.0);
}

TEST(GlenohumeralPolygon, RejectsANonConvexSetOfRatios) {
  std::array<double, 8> r = kLippittMatsenRatios;
  r[2] = 0.05;  // a deep notch at 90°
  EXPECT_THROW(StabilityPolygon{r}, std::invalid_argument);
  r[2] = -0.1;
  EXPECT_THROW(StabilityPolygon{r}, std::invalid_argument);
}

TEST(GlenoidFrame, ZeroDirectionIsProjectedAndTheSenseIsRightHandedAboutTheNormal) {
  GlenoidFrame g;
  g.normal_G = Vec3(0, 0, 2);                // lateral (right shoulder), not unit
  g.zero_direction_G = Vec3(0.1, 1.0, 0.3);  // roughly superior, not in the plane
  const GlenoidFrame o = g.orthonormalised();
  EXPECT_NEAR(o.normal_G.norm(), 1.0, 1e-15);
  EXPECT_NEAR(o.zero_direction_G.dot(o.normal_G), 0.0, 1e-15);
  EXPECT_NEAR(o.zero_direction_G.norm(), 1.0, 1e-15);
  // 90° = n × e0: Z × Y = −X (posterior for a right shoulder in the ISB thorax frame).
  EXPECT_TRUE(g.ninetyDirection_G().isApprox(o.normal_G.cross(o.zero_direction_G), 1e-14));
  EXPECT_LT(g.ninetyDirection_G().x(), -0.99);
  EXPECT_TRUE(g.direction_G(90 * kDeg).isApprox(g.ninetyDirection_G(), 1e-14));
  EXPECT_TRUE(g.direction_G(180 * kDeg).isApprox(-o.zero_direction_G, 1e-14));
  g.sense = -1;
  EXPECT_GT(g.ninetyDirection_G().x(), 0.99);
  g.zero_direction_G = Vec3(0, 0, 1);
  EXPECT_THROW(g.orthonormalised(), std::invalid_argument);
}

TEST(GlenohumeralStability, StateReportsDirectionRatioAndMargin) {
  GlenohumeralStabilitySpec spec;
  spec.multiplier_offset = 1;
  spec.glenoid.normal_G = Vec3::UnitZ();
  spec.glenoid.zero_direction_G = Vec3::UnitY();
  // The glenoid pushes the humerus with R = 100 n − 20 e90: the head is loaded (L = −R)
  // towards +e90, i.e. 90°, with a ratio of 0.2 against a 0.29 limit.
  const Vec3 e90 = spec.glenoid.ninetyDirection_G();
  Eigen::VectorXd lambda = Eigen::VectorXd::Zero(5);
  lambda.segment<3>(1) = 100.0 * Vec3::UnitZ() - 20.0 * e90;
  const GlenohumeralState s = glenohumeralState(spec, lambda);
  EXPECT_NEAR(s.compression_N, 100.0, 1e-12);
  EXPECT_NEAR(s.shear_N, 20.0, 1e-12);
  EXPECT_NEAR(s.direction_deg, 90.0, 1e-10);
  EXPECT_NEAR(s.ratio_magnitude, 0.2, 1e-14);
  EXPECT_NEAR(s.limit_ratio, 0.29, 1e-14);
  EXPECT_NEAR(s.utilisation, 0.2 / 0.29, 1e-13);
  EXPECT_GT(s.margin, 0.0);
  // A pulling (tensile) GH force has no admissible ratio.
  lambda.segment<3>(1) = -10.0 * Vec3::UnitZ();
  const GlenohumeralState t = glenohumeralState(spec, lambda);
  EXPECT_LT(t.compression_N, 0.0);
  EXPECT_TRUE(std::isinf(t.utilisation));
  EXPECT_LT(t.margin, 0.0);
}

TEST(GlenohumeralStability, RowsAreTheLinearFormOfThePolygon) {
  // For random forces, every row value ≤ 0 ⟺ the force is compressive and inside.
  SharingFrame f;
  f.constraint_jacobian.resize(4, 6);
  GlenohumeralStabilitySpec spec;
  spec.multiplier_offset = 1;
  spec.reaction_sign = -1.0;
  spec.glenoid.normal_G = Vec3(0.2, 0.1, 1.0);
  spec.glenoid.zero_direction_G = Vec3(0.0, 1.0, 0.0);
  const int first = addGlenohumeralStability(f, 2, spec);
  EXPECT_EQ(first, 0);
  ASSERT_EQ(f.inequalities.rows(), 9);
  EXPECT_EQ(f.inequalities.kind(8), InequalityKind::kGlenohumeralCompression);
  ASSERT_EQ(f.glenohumeral.size(), 1u);
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  int inside = 0, outside = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(2 + 4);
    for (int c = 0; c < 3; ++c) x[3 + c] = 100.0 * n(rng);
    x.segment<3>(3) += 150.0 * spec.reaction_sign * spec.glenoid.orthonormalised().normal_G;  // mostly compressive
    double worst = -1e300;
    for (int q = 0; q < 9; ++q) {
      double v = -f.inequalities.upper(q);
      const auto cols = f.inequalities.columns(q);
      const auto vals = f.inequalities.values(q);
      for (std::size_t j = 0; j < cols.size(); ++j) v += vals[j] * x[cols[j]];
      worst = std::max(worst, v);
    }
    const GlenohumeralState s = glenohumeralState(f.glenohumeral[0], x.tail(4));
    const bool admissible = s.compression_N > 0.0 && s.margin > 0.0;
    if (std::abs(s.margin) < 1e-9) continue;
    EXPECT_EQ(worst < 0.0, admissible) << trial;
    (admissible ? inside : outside)++;
  }
  EXPECT_GT(inside, 100);
  EXPECT_GT(outside, 100);
}

namespace {

/// A humeral head on a fixed glenoid, 3 translational coordinates, Φ_v = −I (the humerus
/// is body B of a spherical joint, so the glenoid's force on it is +λ), with a "shear"
/// muscle pulling the head along the glenoid plane at angle θ and a "compressor" pulling
/// it into the glenoid. A joint moment needs both (rotational row: 3 cm and 1 cm moment
/// arms); Σa² alone would load the head beyond its stability limit.
SharingProblem headOnGlenoid(double theta_rad, bool stability) {
  const GlenoidFrame g{Vec3(0.3, 0.2, 1.0), Vec3(0.0, 1.0, 0.0), +1};
  const GlenoidFrame o = g.orthonormalised();
  const Vec3 shear_dir = o.zero_direction_G * std::cos(theta_rad) + o.ninetyDirection_G() * std::sin(theta_rad);
  SharingProblem p;
  for (const char* name : {"shear", "compressor"}) {
    SharingMuscle mu;
    mu.name = name;
    p.muscles.push_back(mu);
  }
  SharingFrame f;
  f.constraint_jacobian.resize(3, 4);  // λ (3) on (head x, y, z, joint rotation)
  for (int c = 0; c < 3; ++c) f.constraint_jacobian.insert(c, c) = -1.0;
  f.inertial_force = Eigen::VectorXd::Zero(4);
  f.applied_force = Eigen::Vector4d(0, 0, 0, -12.0);  // the moment to balance: 12 N·m
  f.unit_tension_force.resize(4, 2);
  for (int c = 0; c < 3; ++c) {
    f.unit_tension_force.insert(c, 0) = shear_dir[c];    // the shear muscle pulls the head along θ
    f.unit_tension_force.insert(c, 1) = -o.normal_G[c];  // the compressor pulls it into the glenoid
  }
  f.unit_tension_force.insert(3, 0) = 0.03;
  f.unit_tension_force.insert(3, 1) = 0.01;
  f.active_tendon_coefficient = Eigen::Vector2d(1000.0, 1000.0);
  f.passive_tendon_force = Eigen::Vector2d::Zero();
  if (stability) {
    GlenohumeralStabilitySpec spec;
    spec.multiplier_offset = 0;
    spec.reaction_sign = glenohumeralReactionSign(true);
    spec.glenoid = g;
    addGlenohumeralStability(f, 2, spec);
  } else {
    GlenohumeralStabilitySpec spec;  // recorded for the report only
    spec.multiplier_offset = 0;
    spec.glenoid = g;
    f.glenohumeral.push_back(spec);
  }
  p.frames.push_back(f);
  p.objective.kind = ObjectiveKind::kActivationPower;
  p.coupling.activation_dynamics = false;
  return p;
}

}  // namespace

TEST(GlenohumeralStability, ForceOutsideThePolygonIsCutBackToItsBoundary) {
  const StabilityPolygon poly;
  for (const double theta_deg : {0.0, 22.5, 100.0, 200.0, 300.0}) {
    const double th = theta_deg * kDeg;
    // Without the rows: a_shear = 3 a_comp (Σa² with moment arms 3:1), ratio 3 ≫ limit.
    const SharingProblem free = headOnGlenoid(th, false);
    const SharingSolution s0 = solveSharing(free, tight());
    ASSERT_TRUE(s0.success());
    const GlenohumeralState g0 = glenohumeralStates(free, s0)[0][0];
    EXPECT_NEAR(g0.ratio_magnitude, 3.0, 1e-7) << theta_deg;
    EXPECT_NEAR(std::remainder(g0.direction_deg - theta_deg, 360.0), 0.0, 1e-6);
    EXPECT_LT(g0.margin, 0.0);
    // With them: the ratio a_shear/a_comp is cut back to the polygon's limit at θ, which
    // fixes the activations: a_comp (0.03 ρ + 0.01) C = 12.
    const SharingProblem held = headOnGlenoid(th, true);
    const SharingSolution s = solveSharing(held, tight());
    ASSERT_TRUE(s.success()) << theta_deg << " " << s.solves[0].message << " " << s.iterations();
    const GlenohumeralState g = glenohumeralStates(held, s)[0][0];
    const double rho = poly.limitAt(th);
    EXPECT_NEAR(g.ratio_magnitude, rho, 1e-7) << theta_deg;
    EXPECT_NEAR(g.margin, 0.0, 1e-7) << theta_deg;
    EXPECT_NEAR(g.utilisation, 1.0, 1e-6);
    EXPECT_NEAR(std::remainder(g.direction_deg - theta_deg, 360.0), 0.0, 1e-6);
    const double a_comp = 12.0 / (1000.0 * (0.03 * rho + 0.01));
    EXPECT_NEAR(s.activations(1, 0), a_comp, 1e-7);
    EXPECT_NEAR(s.activations(0, 0), rho * a_comp, 1e-7);
    EXPECT_GE(summarise(held, s).min_gh_stability_margin, -1e-9);
  }
}

namespace {

struct FreeBody {
  Model model;
  SharingProblem problem;
};

/// One frame of a static model (v = v̇ = 0) under gravity, no muscles, a reserve on every
/// coordinate (strength 1, weight 1): the reserves take what the joints cannot.
SharingProblem staticProblem(const Model& model) {
  Workspace ws(model);
  setPositions(model, ws, model.referencePositions());
  setVelocities(model, ws, Eigen::VectorXd::Zero(model.velocityCoordinateCount()));
  constraintJacobian(model, ws);
  SharingProblem p;
  SharingFrame f;
  f.constraint_jacobian = ws.jacobian;
  f.inertial_force = Eigen::VectorXd::Zero(model.velocityCoordinateCount());
  appliedForces(model, ws, {}, f.applied_force);
  f.unit_tension_force.resize(model.velocityCoordinateCount(), 0);
  f.active_tendon_coefficient.resize(0);
  f.passive_tendon_force.resize(0);
  p.frames.push_back(f);
  p.objective.kind = ObjectiveKind::kActivationPower;
  p.coupling.activation_dynamics = false;
  addCoordinateReserves(p, 1.0, 1.0);
  return p;
}

/// Scapula welded to the ground; the humerus hangs at the GH joint, its centre of mass at
/// the joint centre (no moment). humerus_child: the humerus is the joint's body B.
Model glenohumeralModel(bool humerus_child) {
  ModelBuilder b("gh-free-body");
  b.addBody("Scapula", 1.0, Mat3::Identity() * 0.01, Vec3(0.0, 0.1, 0.0), Mat3::Identity());
  b.addBody("Humerus", 2.0, Mat3::Identity() * 0.02, Vec3(0.0, 0.0, 0.0), Mat3::Identity());
  b.addWeldJoint("fix", "ground", "Scapula");
  if (humerus_child)
    b.addSphericalJoint("GH", "Scapula", Vec3(0.0, -0.1, 0.0), "Humerus", Vec3::Zero());
  else
    b.addSphericalJoint("GH", "Humerus", Vec3::Zero(), "Scapula", Vec3(0.0, -0.1, 0.0));
  return std::move(b).build();
}

}  // namespace

TEST(GlenohumeralStability, FreeBodySignWithTheMultibodyConstraint) {
  const double weight = 2.0 * 9.80665;
  for (const bool humerus_child : {true, false}) {
    const Model model = glenohumeralModel(humerus_child);
    const int gh = *model.findConstraint("GH");
    const int humerus = *model.findBody("Humerus");
    for (const double normal_y : {+1.0, -1.0}) {
      // n from the glenoid towards the head: +Y means the head rests on the glenoid (its
      // weight compresses the joint); −Y means it hangs from it (the joint would pull).
      SharingProblem p = staticProblem(model);
      GlenohumeralStabilitySpec spec;
      spec.multiplier_offset = model.rowOffset(gh);
      spec.reaction_sign = glenohumeralReactionSign(humerus_child);
      spec.glenoid.normal_G = Vec3(0.0, normal_y, 0.0);
      spec.glenoid.zero_direction_G = Vec3(1.0, 0.0, 0.0);
      addGlenohumeralStability(p.frames[0], 0, spec);
      const SharingSolution s = solveSharing(p, tight());
      ASSERT_TRUE(s.success()) << humerus_child << normal_y;
      const GlenohumeralState g = glenohumeralStates(p, s)[0][0];
      const Eigen::MatrixXd R = reserveForces(p, s);
      const int y_reserve = 6 * humerus + 1;
      if (normal_y > 0) {
        EXPECT_NEAR(g.compression_N, weight, 1e-6) << humerus_child;
        EXPECT_TRUE(g.force_on_humerus_G.isApprox(Vec3(0.0, weight, 0.0), 1e-9));
        EXPECT_LT(R.lpNorm<Eigen::Infinity>(), 1e-6);
      } else {
        EXPECT_NEAR(g.compression_N, 0.0, 1e-6) << humerus_child;
        EXPECT_NEAR(R(y_reserve, 0), weight, 1e-6) << humerus_child;
      }
    }
    // Without the stability rows the joint holds the head either way, pulling for −Y.
    SharingProblem p = staticProblem(model);
    const SharingSolution s = solveSharing(p, tight());
    ASSERT_TRUE(s.success());
    GlenohumeralStabilitySpec spec;
    spec.multiplier_offset = model.rowOffset(gh);
    spec.reaction_sign = glenohumeralReactionSign(humerus_child);
    spec.glenoid.normal_G = Vec3(0.0, -1.0, 0.0);
    spec.glenoid.zero_direction_G = Vec3(1.0, 0.0, 0.0);
    EXPECT_NEAR(glenohumeralState(spec, s.multipliers.col(0)).compression_N, -weight, 1e-6);
  }
}

TEST(ScapulothoracicCompression, FreeBodySignWithTheMultibodyConstraint) {
  const double mass = 0.5, weight = mass * 9.80665;
  for (const double side : {+1.0, -1.0}) {
    // The scapula's centre of mass is the contact point, at the top (+1: it rests on the
    // rib cage) or the bottom (−1: it hangs under it) of the ellipsoid.
    Ellipsoid e;
    e.semi_axes = Vec3(0.1, 0.2, 0.15);
    ModelBuilder b("st-free-body");
    b.addBody("RibCage", 3.0, Mat3::Identity() * 0.05, Vec3::Zero(), Mat3::Identity());
    b.addBody("Scapula", mass, Mat3::Identity() * 0.002, Vec3(0.0, side * 0.2, 0.0), Mat3::Identity());
    b.addWeldJoint("fix", "ground", "RibCage");
    b.addPointOnEllipsoid("TS", "RibCage", e, "Scapula", Vec3::Zero());
    const Model model = std::move(b).build();
    const int ts = *model.findConstraint("TS");
    const int scapula = *model.findBody("Scapula");
    const Vec3 d(0.0, side * 0.2, 0.0);
    const double s_per_lambda = e.lengthScale() * (e.shapeMatrix() * d).norm();  // ρ |M d|

    // Without the bound: the multiplier's sign says which way the rib cage pushes.
    SharingProblem p0 = staticProblem(model);
    const SharingSolution s0 = solveSharing(p0, tight());
    ASSERT_TRUE(s0.success());
    const double lambda0 = s0.multipliers(model.rowOffset(ts), 0);
    EXPECT_NEAR(std::abs(lambda0) * s_per_lambda, weight, 1e-6);
    if (side > 0)
      EXPECT_LT(lambda0, 0.0);  // resting on top: compression, λ < 0
    else
      EXPECT_GT(lambda0, 0.0);  // hanging below: adhesion, λ > 0

    // With the compression bound.
    SharingProblem p = staticProblem(model);
    ScapulothoracicContactSpec spec;
    spec.name = "TS";
    spec.multiplier_row = model.rowOffset(ts);
    spec.force_per_unit_multiplier = s_per_lambda;
    addScapulothoracicCompression(p.frames[0], spec);
    const SharingSolution s = solveSharing(p, tight());
    ASSERT_TRUE(s.success());
    const double N = scapulothoracicCompressions(p, s)[0][0];
    const Eigen::MatrixXd R = reserveForces(p, s);
    if (side > 0) {
      EXPECT_NEAR(N, weight, 1e-6);
      EXPECT_LT(R.lpNorm<Eigen::Infinity>(), 1e-6);
    } else {
      EXPECT_NEAR(N, 0.0, 1e-6);  // the rib cage cannot pull: the reserve holds the scapula up
      EXPECT_NEAR(R(6 * scapula + 1, 0), weight, 1e-6);
    }
    EXPECT_GE(summarise(p, s).min_st_compression_N, -1e-7);
  }
}

TEST(ScapulothoracicCompression, MinimumCompressionTightensTheBound) {
  SharingFrame f;
  f.constraint_jacobian.resize(3, 6);
  ScapulothoracicContactSpec spec;
  spec.multiplier_row = 2;
  spec.force_per_unit_multiplier = 0.5;
  spec.min_compression_N = 10.0;
  addScapulothoracicCompression(f, spec);
  ASSERT_EQ(f.multiplier_upper.size(), 3);
  EXPECT_EQ(f.multiplier_upper[2], -20.0);
  EXPECT_TRUE(std::isinf(f.multiplier_upper[0]));
  EXPECT_TRUE(std::isinf(f.multiplier_lower[2]) && f.multiplier_lower[2] < 0);
  EXPECT_DOUBLE_EQ(scapulothoracicCompression(spec, -20.0), 10.0);
  spec.multiplier_row = 3;
  EXPECT_THROW(addScapulothoracicCompression(f, spec), SharingProblemError);
}
