// Multiple linear regression of one output on several inputs by least squares, with the
// standardised coefficients of seed 002's Fig. 5: β*_j = β_j · sd(x_j) / sd(y), the change of
// y in its standard deviations per standard deviation of x_j; their 95 % confidence intervals
// (Student t with n − k − 1 degrees of freedom) and R².
#pragma once

#include <Eigen/Core>
#include <vector>

namespace girdle::study {

struct Regression {
  int n = 0;  ///< observations
  double intercept = 0.0;
  std::vector<double> coefficient;      ///< β_j in the inputs' units
  std::vector<double> standardised;     ///< β*_j
  std::vector<double> ci_low, ci_high;  ///< 95 % interval of β*_j
  double r2 = 0.0, adjusted_r2 = 0.0;
};

/// x: n × k inputs, y: n outputs. Throws std::invalid_argument if n <= k + 1 or an input or
/// the output does not vary.
Regression linearRegression(const Eigen::MatrixXd& x, const Eigen::VectorXd& y);

/// Regularised incomplete beta function I_x(a, b).
double incompleteBeta(double a, double b, double x);
/// Quantile of Student's t with `dof` degrees of freedom at probability p in (0, 1).
double studentTQuantile(double p, double dof);

}  // namespace girdle::study
