// Euler-parameter identities: A = G Lᵀ, kinematic relations, conversions, integration.
#include <gtest/gtest.h>

#include "multibody/euler_parameters.hpp"
#include "test_support.hpp"

using namespace girdle;

TEST(EulerParameters, RotationMatrixIsGLTransposeAndOrthonormal) {
  std::mt19937 rng(1);
  for (int k = 0; k < 50; ++k) {
    const Vec4 p = test::randomUnitQuaternion(rng);
    const Mat3 A = rotationMatrix(p);
    EXPECT_LT((A - matrixG(p) * matrixL(p).transpose()).norm(), 1e-14);
    EXPECT_TRUE(isRotationMatrix(A, 1e-12));
    // A s equals the quaternion sandwich p ⊗ s ⊗ p*.
    const Vec3 s = test::randomVec3(rng);
    const Vec4 sandwich = quatMultiply(quatTimesPure(p, s), quatConjugate(p));
    EXPECT_LT((A * s - sandwich.tail<3>()).norm(), 1e-14);
    EXPECT_NEAR(sandwich[0], 0.0, 1e-14);
  }
}

TEST(EulerParameters, BodyAndGlobalAngularVelocityFromRates) {
  std::mt19937 rng(2);
  const double h = 1e-6;
  for (int k = 0; k < 20; ++k) {
    const Vec4 p = test::randomUnitQuaternion(rng);
    const Vec3 w_body = test::randomVec3(rng);
    // ṗ = ½ Lᵀ ω' and the rate of A is A ω̃'.
    const Vec4 p_rate = 0.5 * matrixL(p).transpose() * w_body;
    const Mat3 A_rate =
        (rotationMatrix(integrateRotation(p, h * w_body)) - rotationMatrix(integrateRotation(p, -h * w_body))) /
        (2 * h);
    EXPECT_LT((A_rate - rotationMatrix(p) * skew(w_body)).norm(), 1e-8);
    EXPECT_LT((2.0 * matrixL(p) * p_rate - w_body).norm(), 1e-12);
    EXPECT_LT((2.0 * matrixG(p) * p_rate - rotationMatrix(p) * w_body).norm(), 1e-12);
    EXPECT_LT((p_rate - 0.5 * quatTimesPure(p, w_body)).norm(), 1e-14);
  }
}

TEST(EulerParameters, MatrixConversionRoundTripsIncludingHalfTurns) {
  std::mt19937 rng(3);
  std::vector<Vec4> cases;
  for (int k = 0; k < 100; ++k) cases.push_back(test::randomUnitQuaternion(rng));
  cases.push_back(Vec4(0, 1, 0, 0));
  cases.push_back(Vec4(0, 0, 1, 0));
  cases.push_back(Vec4(0, 0, 0, 1));
  cases.push_back(Vec4(1, 0, 0, 0));
  for (const Vec4& p : cases) {
    const Vec4 back = eulerParametersFromMatrix(rotationMatrix(p));
    EXPECT_LT(std::min((back - p).norm(), (back + p).norm()), 1e-12);
    EXPECT_GE(back[0], 0.0);
  }
}

TEST(EulerParameters, RotationVectorRoundTripAndSmallAngles) {
  std::mt19937 rng(4);
  for (double scale : {1e-10, 1e-6, 0.3, 2.5}) {
    const Vec3 phi = test::randomVec3(rng).normalized() * scale;
    EXPECT_LT((rotationVectorFromEulerParameters(eulerParametersFromRotationVector(phi)) - phi).norm(),
              1e-12 * std::max(1.0, scale));
  }
  // A rotation of π/2 about z maps x to y.
  const Mat3 A = rotationMatrix(eulerParametersFromRotationVector(Vec3(0, 0, M_PI / 2)));
  EXPECT_LT((A * Vec3::UnitX() - Vec3::UnitY()).norm(), 1e-15);
}

TEST(EulerParameters, IntegrationKeepsTheNorm) {
  std::mt19937 rng(5);
  Vec4 p = 1.7 * test::randomUnitQuaternion(rng);
  for (int k = 0; k < 1000; ++k) p = integrateRotation(p, test::randomVec3(rng, 0.3));
  EXPECT_NEAR(p.norm(), 1.7, 1e-12);
}
