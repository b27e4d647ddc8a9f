// Model-wide assembly and kinematic analysis: the sparse Φ_v and γ of a whole model against
// finite differences, projection onto Φ = 0, consistent velocities and accelerations, rank.
#include <gtest/gtest.h>

#include <chrono>
#include <iostream>
#include <string>

#include "chain_model.hpp"
#include "multibody/assembly.hpp"
#include "multibody/kinematic_analysis.hpp"
#include "test_support.hpp"

using namespace girdle;

namespace {
Eigen::VectorXd residualsAt(const Model& m, Workspace& ws, const Eigen::VectorXd& q) {
  Eigen::VectorXd phi;
  setPositions(m, ws, q);
  constraintResiduals(m, ws, phi);
  return phi;
}

Eigen::VectorXd randomVelocity(const Model& m, std::mt19937& rng, double scale = 1.0) {
  Eigen::VectorXd v(m.velocityCoordinateCount());
  std::normal_distribution<double> n(0.0, scale);
  for (int j = 0; j < v.size(); ++j) v[j] = n(rng);
  return v;
}
}  // namespace

TEST(Assembly, CountsOfTheChainModel) {
  const Model m = test::makeChainModel();
  EXPECT_EQ(m.bodyCount(), 3);
  EXPECT_EQ(m.positionCoordinateCount(), 21);
  EXPECT_EQ(m.velocityConstraintCount(), 6 + 3 + 5 + 1);
  EXPECT_EQ(m.positionConstraintCount(), 15 + 3);
  EXPECT_EQ(m.nominalDegreesOfFreedom(), 3);
  Workspace ws(m);
  setPositions(m, ws, m.referencePositions());
  EXPECT_EQ(constraintJacobianRank(m, ws), 15);
  EXPECT_LT(residualsAt(m, ws, m.referencePositions()).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Assembly, SparseJacobianAndGammaMatchFiniteDifferencesOffTheManifold) {
  const Model m = test::makeChainModel();
  Workspace ws(m);
  std::mt19937 rng(11);
  // Away from the reference pose, and with non-unit Euler parameters on one body.
  Eigen::VectorXd q = test::movedPositions(m, m.referencePositions(), randomVelocity(m, rng), 0.2);
  q.segment<4>(7 + 3) *= 1.2;
  const Eigen::VectorXd v = randomVelocity(m, rng);
  setPositions(m, ws, q);
  setVelocities(m, ws, v);
  constraintJacobian(m, ws);
  Eigen::VectorXd gamma;
  constraintGamma(m, ws, gamma);
  const Eigen::VectorXd analytic = ws.jacobian * v;

  const double h = 1e-6;
  const Eigen::VectorXd fd =
      (residualsAt(m, ws, test::movedPositions(m, q, v, h)) - residualsAt(m, ws, test::movedPositions(m, q, v, -h))) /
      (2 * h);
  EXPECT_LT((fd - analytic).cwiseAbs().maxCoeff(), 1e-7);
  const double h2 = 1e-4;
  const Eigen::VectorXd second = (residualsAt(m, ws, test::movedPositions(m, q, v, h2)) - 2 * residualsAt(m, ws, q) +
                                  residualsAt(m, ws, test::movedPositions(m, q, v, -h2))) /
                                 (h2 * h2);
  EXPECT_LT((second + gamma).cwiseAbs().maxCoeff(), 1e-5 * (1 + gamma.cwiseAbs().maxCoeff()));
  // The pattern never changes: same number of stored entries as declared.
  EXPECT_EQ(ws.jacobian.nonZeros(), 6 * (6 + 2 * (3 + 5 + 1)));
}

TEST(KinematicAnalysis, ProjectionAssemblesAPerturbedPose) {
  const Model m = test::makeChainModel();
  Workspace ws(m);
  std::mt19937 rng(12);
  const Eigen::VectorXd q0 = test::movedPositions(m, m.referencePositions(), randomVelocity(m, rng), 0.02);
  const ProjectionResult r = projectPositions(m, ws, q0);
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_LT(r.max_residual, 1e-12);
  EXPECT_LT(r.iterations, 10);
  EXPECT_LT(normalisationResiduals(m, r.q).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT(residualsAt(m, ws, r.q).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(KinematicAnalysis, HeldComponentsDoNotMove) {
  const Model m = test::makeChainModel();
  Workspace ws(m);
  std::mt19937 rng(13);
  Eigen::VectorXd dv = Eigen::VectorXd::Zero(m.velocityCoordinateCount());
  // Turn the forearm about its hinge axis (a free motion) and hold that rotation: the
  // projection may only move the forearm's centre of mass back onto the hinge.
  const Mat3 R_arm = m.body(1).reference.R_GB, R_fore = m.body(2).reference.R_GB;
  dv.segment<3>(12 + 3) = 0.1 * R_fore.transpose() * R_arm * Vec3::UnitZ();
  const Eigen::VectorXd q0 = test::movedPositions(m, m.referencePositions(), dv, 1.0);
  Eigen::VectorXd w = defaultKinematicWeights(m);
  w.segment<3>(12 + 3).setConstant(std::numeric_limits<double>::infinity());
  const ProjectionResult r = projectPositions(m, ws, q0, w);
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_LT((r.q.head<14>() - m.referencePositions().head<14>()).cwiseAbs().maxCoeff(), 1e-10);
  const Vec4 p_in = q0.segment<4>(14 + 3).normalized(), p_out = r.q.segment<4>(14 + 3);
  EXPECT_LT(std::min((p_in - p_out).norm(), (p_in + p_out).norm()), 1e-12);
}

TEST(KinematicAnalysis, UnassemblablePoseIsReportedNotHidden) {
  const Model m = test::makeChainModel();
  Workspace ws(m);
  Eigen::VectorXd q0 = m.referencePositions();
  Eigen::VectorXd w = defaultKinematicWeights(m);
  // Hold the whole arm while it is 5 cm away from the shoulder: nothing can close the gap.
  q0.segment<3>(7) += Vec3(0.05, 0, 0);
  w.segment<6>(6).setConstant(std::numeric_limits<double>::infinity());
  const ProjectionResult r = projectPositions(m, ws, q0, w);
  EXPECT_FALSE(r.converged);
  EXPECT_GT(r.max_residual, 1e-3);
  EXPECT_NE(r.message.find("could not assemble"), std::string::npos);

  Eigen::VectorXd q_nan = m.referencePositions();
  q_nan[2] = std::numeric_limits<double>::quiet_NaN();
  const ProjectionResult rn = projectPositions(m, ws, q_nan);
  EXPECT_FALSE(rn.converged);
  EXPECT_NE(rn.message.find("NaN"), std::string::npos);
}

TEST(KinematicAnalysis, VelocitiesAndAccelerationsAreConsistent) {
  const Model m = test::makeChainModel();
  Workspace ws(m);
  std::mt19937 rng(14);
  const ProjectionResult pose =
      projectPositions(m, ws, test::movedPositions(m, m.referencePositions(), randomVelocity(m, rng), 0.05));
  ASSERT_TRUE(pose.converged);
  setPositions(m, ws, pose.q);
  const Eigen::VectorXd w = defaultKinematicWeights(m);
  const Eigen::VectorXd v = projectVelocities(m, ws, randomVelocity(m, rng), w);
  EXPECT_LT((ws.jacobian * v).cwiseAbs().maxCoeff(), 1e-12);
  setVelocities(m, ws, v);
  const Eigen::VectorXd a = projectAccelerations(m, ws, randomVelocity(m, rng), w);
  Eigen::VectorXd gamma;
  constraintGamma(m, ws, gamma);
  EXPECT_LT((ws.jacobian * a - gamma).cwiseAbs().maxCoeff(), 1e-10);
  // A consistent velocity is its own projection.
  EXPECT_LT((projectVelocities(m, ws, v, w) - v).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(KinematicAnalysis, RedundantConstraintIsDetected) {
  ModelBuilder b("redundant");
  b.addBody("rod", 1.0, Mat3(Vec3(0.1, 0.1, 0.1).asDiagonal()), Vec3(0, -0.5, 0), Mat3::Identity());
  b.addSphericalJoint("pivot", "ground", Vec3::Zero(), "rod", Vec3(0, 0.5, 0));
  b.addRevoluteJoint("hinge", "ground", Vec3::Zero(), Vec3::UnitZ(), "rod", Vec3(0, 0.5, 0), Vec3::UnitZ());
  const Model m = std::move(b).build();
  Workspace ws(m);
  setPositions(m, ws, m.referencePositions());
  EXPECT_EQ(m.velocityConstraintCount(), 8);
  EXPECT_EQ(constraintJacobianRank(m, ws), 5);
  Eigen::VectorXd q0 = m.referencePositions();
  q0[0] += 1e-3;
  const ProjectionResult r = projectPositions(m, ws, q0);
  EXPECT_TRUE(r.rank_deficient);
}

// The rank of a long chain (a thousand bodies, 6000 velocity coordinates) comes from the
// shifted Gram LDLᵀ (issue 18: the dense QR of a 3000-body chain took 4.3 GB and 30 s, Eigen's
// sparse QR 14 s for 1000 bodies), a short one from the dense QR; both see the redundant rows. The time is printed, not
// asserted (bench/ measures).
TEST(Assembly, RankOfLongChainsIsSparse) {
  const auto chain = [](int n, bool redundant) {
    ModelBuilder b("long chain");
    for (int i = 0; i < n; ++i)
      b.addBody("b" + std::to_string(i), 1.0, Mat3(Vec3(0.01, 0.01, 0.01).asDiagonal()), Vec3(0.1 * i, 0, 0),
                Mat3::Identity());
    b.addWeldJoint("fix", "ground", "b0");
    for (int i = 1; i < n; ++i)
      b.addSphericalJoint("j" + std::to_string(i), "b" + std::to_string(i - 1), Vec3(0.05, 0, 0),
                          "b" + std::to_string(i), Vec3(-0.05, 0, 0));
    // A second weld of the last body to the one before it: 3 of its 6 rows repeat the
    // spherical joint's (redundant constraints must not count).
    if (redundant) b.addWeldJoint("extra", "b" + std::to_string(n - 2), "b" + std::to_string(n - 1));
    return std::move(b).build();
  };
  for (const int n : {60, 1000}) {
    const Model m = chain(n, true);
    Workspace ws(m);
    setPositions(m, ws, m.referencePositions());
    const auto t0 = std::chrono::steady_clock::now();
    const int rank = constraintJacobianRank(m, ws);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cout << "[rank] " << n << " bodies, " << m.velocityCoordinateCount() << " columns: rank " << rank << " in "
              << s << " s\n";
    EXPECT_EQ(rank, 6 + 3 * (n - 1) + 3) << n;  // weld, spherical joints, the extra weld's 3 new rows
  }
}
