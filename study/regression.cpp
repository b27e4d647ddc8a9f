#include "study/regression.hpp"

#include <Eigen/LU>
#include <Eigen/QR>
#include <cmath>
#include <stdexcept>
#include <string>

namespace girdle::study {

namespace {

/// Continued fraction of I_x(a, b) (modified Lentz), valid for x < (a + 1) / (a + b + 2).
double betaFraction(double a, double b, double x) {
  const double tiny = 1e-300;
  double c = 1.0, d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::abs(d) < tiny) d = tiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 300; ++m) {
    const double m2 = 2.0 * m;
    double num = m * (b - m) * x / ((a + m2 - 1.0) * (a + m2));
    d = 1.0 + num * d, c = 1.0 + num / c;
    if (std::abs(d) < tiny) d = tiny;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    h *= d * c;
    num = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1.0));
    d = 1.0 + num * d, c = 1.0 + num / c;
    if (std::abs(d) < tiny) d = tiny;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double step = d * c;
    h *= step;
    if (std::abs(step - 1.0) < 1e-15) break;
  }
  return h;
}

double studentTCdf(double t, double dof) {
  // P(|T| > |t|) = I_{ν/(ν+t²)}(ν/2, 1/2) = 1 − I_{t²/(ν+t²)}(1/2, ν/2); the second form keeps
  // its precision near t = 0, where ν/(ν+t²) rounds to 1.
  const double t2 = t * t;
  const double beyond = t2 < dof ? 1.0 - incompleteBeta(0.5, dof / 2.0, t2 / (dof + t2))
                                 : incompleteBeta(dof / 2.0, 0.5, dof / (dof + t2));
  return t > 0 ? 1.0 - 0.5 * beyond : 0.5 * beyond;
}

double sd(const Eigen::VectorXd& v) {
  const double mean = v.mean();
  return std::sqrt((v.array() - mean).square().sum() / (v.size() - 1.0));
}

}  // namespace

double incompleteBeta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double front =
      std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x));
  if (x < (a + 1.0) / (a + b + 2.0)) return front * betaFraction(a, b, x) / a;
  return 1.0 - front * betaFraction(b, a, 1.0 - x) / b;
}

double studentTQuantile(double p, double dof) {
  if (!(p > 0.0 && p < 1.0) || !(dof > 0.0)) return NAN;
  double lo = -1e3, hi = 1e3;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (mid == lo || mid == hi) break;
    (studentTCdf(mid, dof) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

Regression linearRegression(const Eigen::MatrixXd& x, const Eigen::VectorXd& y) {
  const int n = static_cast<int>(x.rows()), k = static_cast<int>(x.cols());
  if (y.size() != n) throw std::invalid_argument("regression: inputs and output differ in length");
  if (n <= k + 1)
    throw std::invalid_argument("regression: " + std::to_string(n) + " observations for " + std::to_string(k) +
                                " inputs (need more than " + std::to_string(k + 1) + ")");
  const double sd_y = sd(y);
  if (!(sd_y > 0.0)) throw std::invalid_argument("regression: the output does not vary");
  Eigen::MatrixXd a(n, k + 1);
  a.col(0).setOnes();
  a.rightCols(k) = x;
  std::vector<double> sd_x(k);
  for (int j = 0; j < k; ++j) {
    sd_x[j] = sd(x.col(j));
    if (!(sd_x[j] > 0.0)) throw std::invalid_argument("regression: input " + std::to_string(j + 1) + " does not vary");
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  if (qr.rank() < k + 1) throw std::invalid_argument("regression: the inputs are linearly dependent");
  const Eigen::VectorXd beta = qr.solve(y);
  const Eigen::VectorXd residual = y - a * beta;
  const double sse = residual.squaredNorm(), sst = (y.array() - y.mean()).square().sum();
  const double dof = n - k - 1.0;
  const double sigma2 = sse / dof;
  // Covariance of β: σ² (AᵀA)⁻¹, through the QR factors.
  const Eigen::MatrixXd cov = sigma2 * (a.transpose() * a).inverse();
  const double t = studentTQuantile(0.975, dof);
  Regression r;
  r.n = n;
  r.intercept = beta[0];
  r.r2 = 1.0 - sse / sst;
  r.adjusted_r2 = 1.0 - (1.0 - r.r2) * (n - 1.0) / dof;
  for (int j = 0; j < k; ++j) {
    const double scale = sd_x[j] / sd_y;
    const double se = std::sqrt(cov(j + 1, j + 1)) * scale;
    r.coefficient.push_back(beta[j + 1]);
    r.standardised.push_back(beta[j + 1] * scale);
    r.ci_low.push_back(beta[j + 1] * scale - t * se);
    r.ci_high.push_back(beta[j + 1] * scale + t * se);
  }
  return r;
}

}  // namespace girdle::study
