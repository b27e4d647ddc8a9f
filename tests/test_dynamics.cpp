// Dynamics and reactions: a pendulum against its closed form (free-body diagram), Newton–
// Euler balance of every body with its reactions, action = −reaction, the multiplier fit,
// and energy conservation of a passive swing (which checks M, g, Φ_v and γ together).
#include <gtest/gtest.h>

#include "chain_model.hpp"
#include "multibody/assembly.hpp"
#include "multibody/dynamics.hpp"
#include "multibody/kinematic_analysis.hpp"
#include "multibody/reactions.hpp"
#include "test_support.hpp"

using namespace girdle;

namespace {

constexpr double kMass = 0.75, kInertia = 0.025, kArm = 0.5, kG = 9.80665;

Model makePendulum() {
  ModelBuilder b("pendulum");
  b.addBody("rod", kMass, Mat3(Vec3(kInertia, kInertia, kInertia).asDiagonal()), Vec3(0, -kArm, 0), Mat3::Identity());
  b.addRevoluteJoint("pin", "ground", Vec3::Zero(), Vec3::UnitZ(), "rod", Vec3(0, kArm, 0), Vec3::UnitZ());
  return std::move(b).build();
}

// Rod at angle theta about z (0 = hanging), angular rate omega.
void setPendulumState(const Model& m, Workspace& ws, double theta, double omega) {
  const Vec4 p = eulerParametersFromRotationVector(Vec3(0, 0, theta));
  const Vec3 r = rotationMatrix(p) * Vec3(0, -kArm, 0);
  Eigen::VectorXd q(7), v(6);
  q << r, p;
  v << Vec3(0, 0, omega).cross(r), 0, 0, omega;
  setPositions(m, ws, q);
  setVelocities(m, ws, v);
}

Vec3 sumOfReactionsOnBody(const Model& m, const Workspace& ws, int body, const Eigen::VectorXd& lambda,
                          Vec3& moment_about_com_G) {
  Vec3 force = Vec3::Zero();
  moment_about_com_G.setZero();
  for (int k = 0; k < static_cast<int>(m.constraints().size()); ++k) {
    const Constraint& c = m.constraint(k);
    if (c.bodyA() != body && c.bodyB() != body) continue;
    const ReactionWrench w = reactionOnBody(m, ws, k, body, lambda).about(ws.frames[body].r_GB_G);
    force += w.force_G;
    moment_about_com_G += w.moment_G;
  }
  return force;
}

}  // namespace

TEST(Dynamics, PendulumMatchesItsFreeBodyDiagram) {
  const Model m = makePendulum();
  Workspace ws(m);
  for (const double theta : {1.0, -0.4, 2.5}) {
    for (const double omega : {0.0, 1.7}) {
      setPendulumState(m, ws, theta, omega);
      const ForwardDynamicsResult fd = forwardDynamics(m, ws, {});
      const double alpha = -kMass * kG * kArm * std::sin(theta) / (kInertia + kMass * kArm * kArm);
      EXPECT_NEAR(fd.acceleration[5], alpha, 1e-12);
      // Reaction on the rod = m (a_COM − g); a_COM from the rigid rotation about the pivot.
      const Vec3 r = ws.frames[0].r_GB_G;
      const Vec3 w(0, 0, omega), dw(0, 0, alpha);
      const Vec3 a_com = dw.cross(r) + w.cross(w.cross(r));
      const ReactionWrench on_rod = reactionOnBody(m, ws, 0, 0, fd.multipliers);
      EXPECT_LT((on_rod.force_G - kMass * (a_com - m.gravity_G())).norm(), 1e-12);
      EXPECT_LT(on_rod.point_G.norm(), 1e-15);   // reported at the pivot
      EXPECT_LT(on_rod.moment_G.norm(), 1e-12);  // a frictionless pin carries no moment about z
      EXPECT_NEAR(on_rod.moment_G.z(), 0.0, 1e-12);
      // Expressed in the rod frame it is the same vector rotated.
      const ReactionWrench in_rod = on_rod.expressedIn(ws.frames[0]);
      EXPECT_LT((ws.frames[0].R_GB * in_rod.force_G - on_rod.force_G).norm(), 1e-12);
      EXPECT_LT((in_rod.point_G - Vec3(0, kArm, 0)).norm(), 1e-12);
    }
  }
}

TEST(Dynamics, EveryBodyBalancesAndJointsActAndReactEqually) {
  const Model m = test::makeChainModel();
  Workspace ws(m);
  std::mt19937 rng(21);
  Eigen::VectorXd dv(m.velocityCoordinateCount());
  for (int j = 0; j < dv.size(); ++j) dv[j] = std::normal_distribution<double>(0, 1)(rng);
  const ProjectionResult pose = projectPositions(m, ws, test::movedPositions(m, m.referencePositions(), dv, 0.05));
  ASSERT_TRUE(pose.converged);
  setPositions(m, ws, pose.q);
  const Eigen::VectorXd v = projectVelocities(m, ws, dv, defaultKinematicWeights(m));
  setVelocities(m, ws, v);
  PointLoad hand{2, Vec3(0.0, -0.2, 0.01), Vec3(1.0, -19.6, 0.5)};
  const ForwardDynamicsResult fd = forwardDynamics(m, ws, {hand});

  for (int i = 0; i < m.bodyCount(); ++i) {
    const Body& b = m.body(i);
    const BodyFrame& f = ws.frames[i];
    Vec3 moment_G;
    const Vec3 force = sumOfReactionsOnBody(m, ws, i, fd.multipliers, moment_G);
    Vec3 applied_force = b.mass_kg * m.gravity_G();
    Vec3 applied_moment_G = Vec3::Zero();
    if (i == hand.body) {
      applied_force += hand.force_G;
      applied_moment_G += (f.R_GB * hand.p_BP_B).cross(hand.force_G);
    }
    const Vec3 a = fd.acceleration.segment<3>(6 * i);
    const Vec3 w = v.segment<3>(6 * i + 3), dw = fd.acceleration.segment<3>(6 * i + 3);
    EXPECT_LT((b.mass_kg * a - applied_force - force).norm(), 1e-10) << b.name;
    const Vec3 euler = b.inertia_B * dw + w.cross(b.inertia_B * w);
    EXPECT_LT((euler - f.R_GB.transpose() * (applied_moment_G + moment_G)).norm(), 1e-10) << b.name;
  }
  for (int k = 0; k < static_cast<int>(m.constraints().size()); ++k) {
    const Constraint& c = m.constraint(k);
    const ReactionWrench on_a = reactionOnBody(m, ws, k, c.bodyA(), fd.multipliers);
    const ReactionWrench on_b = reactionOnBody(m, ws, k, c.bodyB(), fd.multipliers);
    EXPECT_LT((on_a.force_G + on_b.force_G).norm(), 1e-10) << c.name();
    EXPECT_LT((on_a.moment_G + on_b.moment_G).norm(), 1e-10) << c.name();
  }
  // The least-squares fit recovers the same multipliers with no unexplained force.
  const MultiplierFit fit = fitMultipliers(m, ws, fd.acceleration, {hand});
  EXPECT_LT((fit.multipliers - fd.multipliers).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(fit.residual.cwiseAbs().maxCoeff(), 1e-9);
  // An acceleration the joints alone cannot produce leaves a residual.
  const Eigen::VectorXd forced = projectAccelerations(m, ws, fd.acceleration + dv, defaultKinematicWeights(m));
  EXPECT_GT(fitMultipliers(m, ws, forced, {hand}).residual.norm(), 1e-3);
}

TEST(Dynamics, PassiveSwingConservesEnergy) {
  const Model m = test::makeChainModel();
  Workspace ws(m);
  Eigen::VectorXd q = m.referencePositions();
  Eigen::VectorXd v = Eigen::VectorXd::Zero(m.velocityCoordinateCount());
  v.segment<3>(6 + 3) = Vec3(0.5, 1.0, -0.3);
  setPositions(m, ws, q);
  const Eigen::VectorXd w = defaultKinematicWeights(m);
  v = projectVelocities(m, ws, v, w);
  const Eigen::SparseMatrix<double> M = massMatrix(m);
  const auto energy = [&](const Eigen::VectorXd& qq, const Eigen::VectorXd& vv) {
    double e = 0.5 * vv.dot(M * vv);
    for (int i = 0; i < m.bodyCount(); ++i) e -= m.body(i).mass_kg * m.gravity_G().dot(qq.segment<3>(7 * i));
    return e;
  };
  const auto accel = [&](const Eigen::VectorXd& qq, const Eigen::VectorXd& vv) {
    setPositions(m, ws, qq);
    setVelocities(m, ws, vv);
    return forwardDynamics(m, ws, {}).acceleration;
  };
  const double e0 = energy(q, v), dt = 1e-3;
  for (int step = 0; step < 300; ++step) {  // RK4 on (q, v), then back onto the manifold
    const Eigen::VectorXd k1 = accel(q, v);
    const Eigen::VectorXd q2 = test::movedPositions(m, q, v, dt / 2), v2 = v + dt / 2 * k1;
    const Eigen::VectorXd k2 = accel(q2, v2);
    const Eigen::VectorXd q3 = test::movedPositions(m, q, v2, dt / 2), v3 = v + dt / 2 * k2;
    const Eigen::VectorXd k3 = accel(q3, v3);
    const Eigen::VectorXd q4 = test::movedPositions(m, q, v3, dt), v4 = v + dt * k3;
    const Eigen::VectorXd k4 = accel(q4, v4);
    q = test::movedPositions(m, q, (v + 2 * v2 + 2 * v3 + v4) / 6, dt);
    v += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    const ProjectionResult p = projectPositions(m, ws, q);
    ASSERT_TRUE(p.converged);
    q = p.q;
    setPositions(m, ws, q);
    v = projectVelocities(m, ws, v, w);
  }
  EXPECT_NEAR(energy(q, v), e0, 2e-5 * std::abs(e0) + 1e-6);
}

TEST(Dynamics, MasslessBodyIsRefusedByForwardDynamics) {
  ModelBuilder b("massless");
  b.addBody("frame", 0.0, Mat3::Zero(), Vec3::Zero(), Mat3::Identity());
  b.addWeldJoint("fix", "ground", "frame");
  const Model m = std::move(b).build();
  Workspace ws(m);
  setPositions(m, ws, m.referencePositions());
  setVelocities(m, ws, Eigen::VectorXd::Zero(6));
  EXPECT_THROW(forwardDynamics(m, ws, {}), std::invalid_argument);
  // The multiplier fit still works: the weld carries nothing for a massless body at rest.
  const MultiplierFit fit = fitMultipliers(m, ws, Eigen::VectorXd::Zero(6), {});
  EXPECT_LT(fit.multipliers.norm(), 1e-15);
}
