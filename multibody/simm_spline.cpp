#include "multibody/simm_spline.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace girdle {

namespace {
constexpr double kTinySpacing = 1e-7;  // OpenSim's TINY_NUMBER
constexpr double kAtKnot = 2e-13;      // OpenSim's ROUNDOFF_ERROR (EQUAL_WITHIN_ERROR)
}  // namespace

SimmSpline::SimmSpline(std::vector<double> x, std::vector<double> y) : x_(std::move(x)), y_(std::move(y)) {
  const std::size_t n = x_.size();
  if (n != y_.size())
    throw std::invalid_argument("SimmSpline: " + std::to_string(n) + " knots but " + std::to_string(y_.size()) +
                                " values");
  if (n < 2) throw std::invalid_argument("SimmSpline: needs at least 2 points, has " + std::to_string(n));
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(x_[i]) || !std::isfinite(y_[i]))
      throw std::invalid_argument("SimmSpline: a knot or value is not finite");
    if (i > 0 && !(x_[i] > x_[i - 1]))
      throw std::invalid_argument("SimmSpline: the knots must increase strictly (x[" + std::to_string(i) +
                                  "] = " + std::to_string(x_[i]) + " after " + std::to_string(x_[i - 1]) + ")");
  }
  b_.assign(n, 0.0);
  c_.assign(n, 0.0);
  d_.assign(n, 0.0);
  std::vector<double> h(n - 1), slope(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    h[i] = std::max(kTinySpacing, x_[i + 1] - x_[i]);
    slope[i] = (y_[i + 1] - y_[i]) / h[i];
  }
  if (n == 2) {
    b_[0] = b_[1] = slope[0];
    return;
  }
  // Tridiagonal system in σ = s''/6: diagonal `diag`, off-diagonals h, right-hand side `rhs`.
  std::vector<double> diag(n), rhs(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    diag[i] = 2.0 * (h[i - 1] + h[i]);
    rhs[i] = slope[i] - slope[i - 1];
  }
  // End rows: σ_1 − σ_0 (and σ_{n−2} − σ_{n−1}) from the third derivative of the cubic
  // through the four end points; zero with three points (one parabola).
  diag[0] = -h[0];
  diag[n - 1] = -h[n - 2];
  if (n > 3) {
    const auto span = [&](std::size_t a, std::size_t b) { return std::max(kTinySpacing, x_[b] - x_[a]); };
    const double first = ((slope[2] - slope[1]) / span(1, 3) - (slope[1] - slope[0]) / span(0, 2)) / span(0, 3);
    const double last =
        ((slope[n - 2] - slope[n - 3]) / span(n - 3, n - 1) - (slope[n - 3] - slope[n - 4]) / span(n - 4, n - 2)) /
        span(n - 4, n - 1);
    rhs[0] = first * h[0] * h[0];
    rhs[n - 1] = -last * h[n - 2] * h[n - 2];
  }
  // Thomas algorithm (no pivoting, as FMM and OpenSim).
  for (std::size_t i = 1; i < n; ++i) {
    const double f = h[i - 1] / diag[i - 1];
    diag[i] -= f * h[i - 1];
    rhs[i] -= f * rhs[i - 1];
  }
  std::vector<double> sigma(n);
  sigma[n - 1] = rhs[n - 1] / diag[n - 1];
  for (std::size_t j = n - 1; j-- > 0;) sigma[j] = (rhs[j] - h[j] * sigma[j + 1]) / diag[j];
  for (std::size_t i = 0; i + 1 < n; ++i) {
    b_[i] = slope[i] - h[i] * (sigma[i + 1] + 2.0 * sigma[i]);
    c_[i] = 3.0 * sigma[i];
    d_[i] = (sigma[i + 1] - sigma[i]) / h[i];
  }
  b_[n - 1] = slope[n - 2] + h[n - 2] * (sigma[n - 2] + 2.0 * sigma[n - 1]);
  c_[n - 1] = 3.0 * sigma[n - 1];
  d_[n - 1] = d_[n - 2];
}

std::size_t SimmSpline::interval(double x) const {
  const auto above = std::upper_bound(x_.begin(), x_.end(), x);
  const std::size_t k = above == x_.begin() ? 0 : static_cast<std::size_t>(above - x_.begin()) - 1;
  return std::min(k, x_.size() - 2);
}

double SimmSpline::value(double x) const {
  const std::size_t n = x_.size();
  if (x < x_[0]) return y_[0] + (x - x_[0]) * b_[0];
  if (x > x_[n - 1]) return y_[n - 1] + (x - x_[n - 1]) * b_[n - 1];
  if (std::abs(x - x_[0]) <= kAtKnot) return y_[0];
  if (std::abs(x - x_[n - 1]) <= kAtKnot) return y_[n - 1];
  const std::size_t k = interval(x);
  const double dx = x - x_[k];
  return y_[k] + dx * (b_[k] + dx * (c_[k] + dx * d_[k]));
}

double SimmSpline::derivative(double x) const {
  const std::size_t n = x_.size();
  if (x < x_[0] || std::abs(x - x_[0]) <= kAtKnot) return b_[0];
  if (x > x_[n - 1] || std::abs(x - x_[n - 1]) <= kAtKnot) return b_[n - 1];
  const std::size_t k = interval(x);
  const double dx = x - x_[k];
  return b_[k] + dx * (2.0 * c_[k] + 3.0 * dx * d_[k]);
}

double SimmSpline::secondDerivative(double x) const {
  const std::size_t n = x_.size();
  if (x < x_[0] || x > x_[n - 1]) return 0.0;
  if (std::abs(x - x_[0]) <= kAtKnot) return 2.0 * c_[0];
  if (std::abs(x - x_[n - 1]) <= kAtKnot) return 2.0 * c_[n - 1];
  const std::size_t k = interval(x);
  const double dx = x - x_[k];
  return 2.0 * c_[k] + 6.0 * dx * d_[k];
}

}  // namespace girdle
