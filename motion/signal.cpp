#include "motion/signal.hpp"

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>

namespace girdle::motion {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Biquad {
  double b0, b1, b2, a1, a2;
};

/// Winter's correction for a second-order section run twice: C = (2^{1/2} − 1)^{1/4}.
const double kTwoPassCorrection = std::pow(std::sqrt(2.0) - 1.0, 0.25);

Biquad lowPassSection(double fs, double fc) {
  // Pre-warped analogue cut-off, corrected so that the two passes are −3 dB at fc.
  const double K = std::tan(kPi * fc / fs) / kTwoPassCorrection;
  const double norm = 1.0 / (1.0 + std::sqrt(2.0) * K + K * K);
  const double b0 = K * K * norm;
  return {b0, 2.0 * b0, b0, 2.0 * (K * K - 1.0) * norm, (1.0 - std::sqrt(2.0) * K + K * K) * norm};
}

/// Direct form II transposed, starting in the steady state of x[0].
std::vector<double> runSection(const Biquad& s, const std::vector<double>& x) {
  std::vector<double> y(x.size());
  if (x.empty()) return y;
  double z2 = (s.b2 - s.a2) * x[0];
  double z1 = (s.b1 - s.a1) * x[0] + z2;
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double yk = s.b0 * x[k] + z1;
    z1 = s.b1 * x[k] - s.a1 * yk + z2;
    z2 = s.b2 * x[k] - s.a2 * yk;
    y[k] = yk;
  }
  return y;
}

}  // namespace

Eigen::VectorXd butterworthLowPass(const Eigen::VectorXd& x, double fs, double fc) {
  if (!(fs > 0.0) || !(fc > 0.0) || !(fc < 0.5 * fs))
    throw std::invalid_argument("butterworthLowPass: the cut-off " + std::to_string(fc) +
                                " Hz must be positive and below half the sampling rate (" + std::to_string(0.5 * fs) +
                                " Hz)");
  const int n = static_cast<int>(x.size());
  if (n < 2) return x;
  const int pad = std::min(n - 1, std::max(9, static_cast<int>(std::ceil(6.0 * fs / fc))));
  std::vector<double> ext;
  ext.reserve(static_cast<std::size_t>(n + 2 * pad));
  for (int k = pad; k >= 1; --k) ext.push_back(2.0 * x[0] - x[k]);
  for (int k = 0; k < n; ++k) ext.push_back(x[k]);
  for (int k = 1; k <= pad; ++k) ext.push_back(2.0 * x[n - 1] - x[n - 1 - k]);
  const Biquad s = lowPassSection(fs, fc);
  std::vector<double> y = runSection(s, ext);
  std::reverse(y.begin(), y.end());
  y = runSection(s, y);
  std::reverse(y.begin(), y.end());
  Eigen::VectorXd out(n);
  for (int k = 0; k < n; ++k) out[k] = y[static_cast<std::size_t>(k + pad)];
  return out;
}

double butterworthGain(double f, double fs, double fc) {
  const Biquad s = lowPassSection(fs, fc);
  const std::complex<double> z = std::polar(1.0, -2.0 * kPi * f / fs);  // z⁻¹
  const std::complex<double> h = (s.b0 + s.b1 * z + s.b2 * z * z) / (1.0 + s.a1 * z + s.a2 * z * z);
  return std::norm(h);  // |H|² : the forward-backward pass
}

Eigen::VectorXd fillGapsLinear(const Eigen::VectorXd& t, const Eigen::VectorXd& x, const std::vector<bool>& valid) {
  const int n = static_cast<int>(x.size());
  Eigen::VectorXd out = x;
  int prev = -1;
  for (int k = 0; k < n; ++k) {
    if (!valid[static_cast<std::size_t>(k)]) continue;
    if (prev < 0) {
      for (int j = 0; j < k; ++j) out[j] = x[k];
    } else {
      for (int j = prev + 1; j < k; ++j) {
        const double w = (t[j] - t[prev]) / (t[k] - t[prev]);
        out[j] = (1.0 - w) * x[prev] + w * x[k];
      }
    }
    prev = k;
  }
  if (prev < 0) throw std::invalid_argument("fillGapsLinear: no valid sample");
  for (int j = prev + 1; j < n; ++j) out[j] = x[prev];
  return out;
}

CubicSpline::CubicSpline(const Eigen::VectorXd& t, const Eigen::VectorXd& y) : t_(t), y_(y) {
  const int n = static_cast<int>(t.size());
  if (n == 0 || y.size() != n) throw std::invalid_argument("CubicSpline: needs as many values as knots (at least 1)");
  for (int i = 1; i < n; ++i)
    if (!(t[i] > t[i - 1])) throw std::invalid_argument("CubicSpline: knots must increase strictly");
  m_ = Eigen::VectorXd::Zero(n);
  if (n < 3) return;  // constant or straight line: M = 0
  if (n == 3) {
    // The parabola through the three points: constant second derivative.
    const double d0 = (y[1] - y[0]) / (t[1] - t[0]), d1 = (y[2] - y[1]) / (t[2] - t[1]);
    m_.setConstant(2.0 * (d1 - d0) / (t[2] - t[0]));
    return;
  }
  std::vector<Eigen::Triplet<double>> trip;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
  const auto h = [&](int i) { return t[i + 1] - t[i]; };
  // Not-a-knot: M is linear across the first two and the last two intervals.
  trip.emplace_back(0, 0, h(1));
  trip.emplace_back(0, 1, -(h(0) + h(1)));
  trip.emplace_back(0, 2, h(0));
  for (int i = 1; i < n - 1; ++i) {
    trip.emplace_back(i, i - 1, h(i - 1));
    trip.emplace_back(i, i, 2.0 * (h(i - 1) + h(i)));
    trip.emplace_back(i, i + 1, h(i));
    rhs[i] = 6.0 * ((y[i + 1] - y[i]) / h(i) - (y[i] - y[i - 1]) / h(i - 1));
  }
  trip.emplace_back(n - 1, n - 3, h(n - 2));
  trip.emplace_back(n - 1, n - 2, -(h(n - 3) + h(n - 2)));
  trip.emplace_back(n - 1, n - 1, h(n - 3));
  Eigen::SparseMatrix<double> A(n, n);
  A.setFromTriplets(trip.begin(), trip.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.compute(A);
  if (lu.info() != Eigen::Success) throw std::runtime_error("CubicSpline: singular not-a-knot system");
  m_ = lu.solve(rhs);
}

void CubicSpline::evaluate(double t, double& y, double& dy, double& ddy) const {
  const int n = static_cast<int>(t_.size());
  if (n == 1) {
    y = y_[0];
    dy = ddy = 0.0;
    return;
  }
  int i = static_cast<int>(std::upper_bound(t_.data(), t_.data() + n, t) - t_.data()) - 1;
  i = std::clamp(i, 0, n - 2);
  const double h = t_[i + 1] - t_[i];
  const double a = (t_[i + 1] - t) / h, b = (t - t_[i]) / h;
  const double m0 = m_[i], m1 = m_[i + 1];
  y = a * y_[i] + b * y_[i + 1] + ((a * a * a - a) * m0 + (b * b * b - b) * m1) * h * h / 6.0;
  dy = (y_[i + 1] - y_[i]) / h + ((1.0 - 3.0 * a * a) * m0 + (3.0 * b * b - 1.0) * m1) * h / 6.0;
  ddy = a * m0 + b * m1;
}

double CubicSpline::value(double t) const {
  double y, dy, ddy;
  evaluate(t, y, dy, ddy);
  return y;
}

}  // namespace girdle::motion
