// Every constraint type (spherical, revolute, universal, weld, point on ellipsoid,
// scapulothoracic, ligament): the velocity-space Jacobian against central differences taken on
// the manifold (unit and non-unit Euler parameters, body–body and body–ground), and γ
// against the second derivative of Φ along a path of constant velocity (v̇ = 0 ⇒ Φ̈ = −γ).
#include <gtest/gtest.h>

#include <memory>

#include "multibody/ligament_constraint.hpp"
#include "multibody/point_on_ellipsoid.hpp"
#include "multibody/revolute_joint.hpp"
#include "multibody/scapulothoracic_joint.hpp"
#include "multibody/spherical_joint.hpp"
#include "multibody/universal_joint.hpp"
#include "multibody/weld_joint.hpp"
#include "test_support.hpp"

using namespace girdle;

namespace {

std::vector<std::shared_ptr<Constraint>> sampleConstraints(std::mt19937& rng, int a, int b) {
  Ellipsoid e;
  e.centre_A = test::randomVec3(rng, 0.05);
  e.axes_A = rotationMatrix(test::randomUnitQuaternion(rng));
  e.semi_axes = Vec3(0.08, 0.1, 0.2);
  return {
      std::make_shared<SphericalJoint>("sph", a, test::randomVec3(rng, 0.1), b, test::randomVec3(rng, 0.1)),
      std::make_shared<RevoluteJoint>("rev", a, test::randomVec3(rng, 0.1), test::randomVec3(rng), b,
                                      test::randomVec3(rng, 0.1), test::randomVec3(rng)),
      std::make_shared<WeldJoint>("weld", a, test::randomVec3(rng, 0.1), b, test::randomVec3(rng, 0.1),
                                  test::randomUnitQuaternion(rng)),
      std::make_shared<PointOnEllipsoid>("ell", a, e, b, test::randomVec3(rng, 0.1)),
      std::make_shared<LigamentConstraint>("lig", a, test::randomVec3(rng, 0.1), b, test::randomVec3(rng, 0.1), 0.03),
      std::make_shared<UniversalJoint>("uni", a, test::randomVec3(rng, 0.1), test::randomVec3(rng), b,
                                       test::randomVec3(rng, 0.1), test::randomVec3(rng), 0.3),
      std::make_shared<ScapulothoracicJoint>("st", a, e, b, test::randomVec3(rng, 0.1), test::randomVec3(rng)),
  };
}

Eigen::VectorXd residualOf(const Constraint& c, const BodyFrame& a, const BodyFrame& b) {
  Eigen::VectorXd r(c.rows());
  c.residual(a, b, r.data());
  return r;
}

struct Case {
  const char* label;
  double norm;  // scale of the Euler parameters
  bool ground;  // body A is ground
};

void checkJacobianAndGamma(const Case& cs) {
  std::mt19937 rng(42);
  for (int trial = 0; trial < 20; ++trial) {
    const int body_a = cs.ground ? kGround : 0;
    for (const auto& c : sampleConstraints(rng, body_a, 1)) {
      const BodyFrame fa = cs.ground ? BodyFrame{} : test::randomFrame(rng, cs.norm);
      const BodyFrame fb = test::randomFrame(rng, cs.norm);
      const BodyTwist va = cs.ground ? BodyTwist{} : test::randomTwist(rng);
      const BodyTwist vb = test::randomTwist(rng);
      const int m = c->rows();

      RowBlock ja = RowBlock::Zero(m, 6), jb = RowBlock::Zero(m, 6);
      c->jacobian(fa, fb, ja, jb);
      Eigen::Matrix<double, 6, 1> xa, xb;
      xa << va.v_GB_G, va.w_GB_B;
      xb << vb.v_GB_G, vb.w_GB_B;
      const Eigen::VectorXd analytic = ja * xa + jb * xb;

      const double h = 1e-6;
      const Eigen::VectorXd plus = residualOf(*c, test::moved(fa, va, h), test::moved(fb, vb, h));
      const Eigen::VectorXd minus = residualOf(*c, test::moved(fa, va, -h), test::moved(fb, vb, -h));
      const Eigen::VectorXd centre = residualOf(*c, fa, fb);
      const Eigen::VectorXd first = (plus - minus) / (2 * h);
      EXPECT_LT((first - analytic).cwiseAbs().maxCoeff(), 1e-7 * (1 + analytic.cwiseAbs().maxCoeff()))
          << cs.label << " " << c->kind() << " Jacobian";

      // Constant (ṙ, ω') along this path, so v̇ = 0 and Φ̈ = −γ.
      const double h2 = 1e-4;
      const Eigen::VectorXd p2 = residualOf(*c, test::moved(fa, va, h2), test::moved(fb, vb, h2));
      const Eigen::VectorXd m2 = residualOf(*c, test::moved(fa, va, -h2), test::moved(fb, vb, -h2));
      const Eigen::VectorXd second = (p2 - 2 * centre + m2) / (h2 * h2);
      Eigen::VectorXd gamma(m);
      c->gamma(fa, fb, va, vb, gamma.data());
      EXPECT_LT((second + gamma).cwiseAbs().maxCoeff(), 1e-5 * (1 + gamma.cwiseAbs().maxCoeff()))
          << cs.label << " " << c->kind() << " gamma";
    }
  }
}

}  // namespace

TEST(ConstraintDerivatives, BetweenTwoBodiesUnitEulerParameters) { checkJacobianAndGamma({"body-body", 1.0, false}); }
TEST(ConstraintDerivatives, BetweenTwoBodiesNonUnitEulerParameters) { checkJacobianAndGamma({"non-unit", 1.3, false}); }
TEST(ConstraintDerivatives, AgainstGround) { checkJacobianAndGamma({"ground", 1.0, true}); }

TEST(ConstraintResiduals, VanishWhenSatisfiedAndMeasureTheGap) {
  std::mt19937 rng(7);
  const BodyFrame a = test::randomFrame(rng);
  // A child placed exactly by the joint definitions.
  const Vec3 s_A(0.1, 0.02, -0.03);
  const Vec4 c_AB = test::randomUnitQuaternion(rng);
  const Vec4 p_B = quatMultiply(a.p_GB, c_AB);
  const Vec3 s_B(0.0, 0.05, 0.0);
  const BodyFrame b = BodyFrame::fromPose(a.pointToGlobal(s_A) - rotationMatrix(p_B) * s_B, p_B);
  WeldJoint weld("weld", 0, s_A, 1, s_B, c_AB);
  EXPECT_LT(residualOf(weld, a, b).cwiseAbs().maxCoeff(), 1e-14);
  // The orientation rows equal the rotation-vector error for a small twist.
  const Vec3 twist(1e-4, -2e-4, 3e-4);
  const BodyFrame b_twisted = BodyFrame::fromPose(b.r_GB_G, integrateRotation(b.p_GB, twist));
  const Eigen::VectorXd r = residualOf(weld, a, b_twisted);
  EXPECT_LT((r.tail<3>() - twist).norm(), 1e-10);

  // A revolute joint's axis rows vanish for any rotation about the common axis.
  const Vec3 h_A = a.R_GB.transpose() * Vec3(0, 0, 1);
  const BodyFrame hinge_child =
      BodyFrame::fromPose(a.pointToGlobal(s_A), eulerParametersFromRotationVector(Vec3(0, 0, 0.7)));
  RevoluteJoint hinge("hinge", 0, s_A, h_A, 1, Vec3::Zero(), hinge_child.R_GB.transpose() * Vec3(0, 0, 1));
  EXPECT_LT(residualOf(hinge, a, hinge_child).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(ConstraintResiduals, EllipsoidResidualIsAScaledDistance) {
  Ellipsoid e;
  e.semi_axes = Vec3(0.08, 0.1, 0.2);
  PointOnEllipsoid c("st", 0, e, 1, Vec3::Zero());
  // A point 1 mm outside the surface on the first axis.
  const BodyFrame a{};
  const BodyFrame b = BodyFrame::fromPose(Vec3(0.081, 0, 0), Vec4(1, 0, 0, 0));
  const double phi = residualOf(c, a, b)[0];
  const double rho = e.lengthScale();
  EXPECT_NEAR(phi, rho / 0.08 * 1e-3, 2e-5);  // Φ ≈ ρ |Md| · distance
  EXPECT_NEAR(c.outwardNormal_G(a, b).x(), 1.0, 1e-12);
}

TEST(ConstraintResiduals, LigamentMeasuresTheStretchAndPullsAlongItself) {
  // B's point 25 mm straight above A's point on a ligament of 20 mm: Φ ≈ 5 mm of stretch
  // (exactly (25² − 20²)/(2·20) mm), and a positive multiplier pulls B down towards A.
  const LigamentConstraint c("lig", kGround, Vec3(0.01, 0.0, 0.0), 0, Vec3(0.0, -0.005, 0.0), 0.020);
  const BodyFrame b = BodyFrame::fromPose(Vec3(0.01, 0.030, 0.0), Vec4(1, 0, 0, 0));
  double phi = 0.0;
  c.residual(BodyFrame{}, b, &phi);
  EXPECT_NEAR(phi, (0.025 * 0.025 - 0.020 * 0.020) / (2 * 0.020), 1e-15);
  RowBlock ja = RowBlock::Zero(1, 6), jb = RowBlock::Zero(1, 6);
  c.jacobian(BodyFrame{}, b, ja, jb);
  const Eigen::Matrix<double, 6, 1> force_on_b = -jb.row(0).transpose() * 1.0;  // λ = 1 N
  EXPECT_NEAR(force_on_b[1], -0.025 / 0.020, 1e-12);                            // towards A, |d|/L N per unit λ
  EXPECT_NEAR(force_on_b[0], 0.0, 1e-15);
  EXPECT_NEAR(force_on_b.tail<3>().norm(), 0.0, 1e-15);  // B's point is straight below its origin
}
