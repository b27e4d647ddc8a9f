// The regression of study outputs on inputs: known coefficients, standardisation, R² and the
// Student t quantile behind the 95 % intervals.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "study/regression.hpp"

using namespace girdle::study;

TEST(StudyRegression, StudentTQuantileMatchesTables) {
  EXPECT_NEAR(studentTQuantile(0.975, 10), 2.228138851986, 1e-9);
  EXPECT_NEAR(studentTQuantile(0.975, 1), 12.706204736175, 1e-7);
  EXPECT_NEAR(studentTQuantile(0.975, 1000), 1.962339, 1e-6);
  EXPECT_NEAR(studentTQuantile(0.5, 7), 0.0, 1e-12);
  EXPECT_NEAR(studentTQuantile(0.05, 5), -2.015048373, 1e-8);
  EXPECT_NEAR(incompleteBeta(2, 3, 0.4), 0.5248, 1e-12);  // 1 − Σ_{k<2} C(4,k) 0.4^k 0.6^(4−k)
}

TEST(StudyRegression, RecoversKnownCoefficients) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> h(1.4, 2.0), r(20, 37);
  std::normal_distribution<double> noise(0.0, 2.0);
  const int n = 400;
  Eigen::MatrixXd x(n, 2);
  Eigen::VectorXd y(n);
  for (int i = 0; i < n; ++i) {
    x(i, 0) = h(rng), x(i, 1) = r(rng);
    y[i] = 100.0 + 300.0 * x(i, 0) - 4.0 * x(i, 1) + noise(rng);
  }
  const Regression g = linearRegression(x, y);
  EXPECT_EQ(g.n, n);
  EXPECT_NEAR(g.coefficient[0], 300.0, 3.0);
  EXPECT_NEAR(g.coefficient[1], -4.0, 0.1);
  EXPECT_NEAR(g.intercept, 100.0, 6.0);
  // Standardised: β sd(x)/sd(y), computed by hand here.
  const auto sd = [](const Eigen::VectorXd& v) {
    return std::sqrt((v.array() - v.mean()).square().sum() / (v.size() - 1));
  };
  EXPECT_NEAR(g.standardised[0], g.coefficient[0] * sd(x.col(0)) / sd(y), 1e-12);
  EXPECT_NEAR(g.standardised[1], g.coefficient[1] * sd(x.col(1)) / sd(y), 1e-12);
  EXPECT_GT(g.standardised[0], 0.0);
  EXPECT_LT(g.standardised[1], 0.0);
  for (int j = 0; j < 2; ++j) {
    EXPECT_LT(g.ci_low[j], g.standardised[j]);
    EXPECT_GT(g.ci_high[j], g.standardised[j]);
  }
  // Noise sd 2 against a signal sd of about sqrt(300² 0.03 + 16 · 24): R² near 1 but below it.
  EXPECT_GT(g.r2, 0.9);
  EXPECT_LT(g.r2, 1.0);
  EXPECT_LT(g.adjusted_r2, g.r2);
}

TEST(StudyRegression, ExactFitAndUnrelatedInput) {
  const int n = 30;
  Eigen::MatrixXd x(n, 2);
  Eigen::VectorXd y(n);
  for (int i = 0; i < n; ++i) {
    x(i, 0) = i, x(i, 1) = std::sin(1.7 * i);
    y[i] = 2.0 * i + 1.0;
  }
  const Regression g = linearRegression(x, y);
  EXPECT_NEAR(g.r2, 1.0, 1e-12);
  EXPECT_NEAR(g.standardised[0], 1.0, 1e-9);  // y is a linear function of x0 alone
  EXPECT_NEAR(g.standardised[1], 0.0, 1e-9);
  EXPECT_THROW(linearRegression(x.topRows(3), y.head(3)), std::invalid_argument);
  Eigen::MatrixXd constant = x;
  constant.col(1).setConstant(3.0);
  EXPECT_THROW(linearRegression(constant, y), std::invalid_argument);
}
