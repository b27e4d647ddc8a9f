#include "motion/opensim_filter.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "motion/signal.hpp"

namespace girdle::motion {

namespace {

using Poly = std::vector<double>;  // coefficients of x⁰, x¹, … (x = z⁻¹)

Poly multiply(const Poly& a, const Poly& b) {
  Poly out(a.size() + b.size() - 1, 0.0);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) out[i + j] += a[i] * b[j];
  return out;
}
Poly power(const Poly& a, int n) {
  Poly out{1.0};
  for (int i = 0; i < n; ++i) out = multiply(out, a);
  return out;
}

/// Direct form I over x, the first three outputs copied from x.
Eigen::VectorXd runFilter(const Eigen::VectorXd& x, const Poly& b, const Poly& a) {
  Eigen::VectorXd y = x;
  for (Eigen::Index n = 3; n < x.size(); ++n) {
    double acc = 0.0;
    for (int k = 0; k <= 3; ++k) acc += b[k] * x[n - k];
    for (int k = 1; k <= 3; ++k) acc -= a[k] * y[n - k];
    y[n] = acc;
  }
  return y;
}

}  // namespace

Eigen::VectorXd openSimLowpassIIR(const Eigen::VectorXd& x, double dt_s, double fc_hz) {
  if (!(fc_hz > 0.0) || !(fc_hz * dt_s < 0.5)) throw std::invalid_argument("openSimLowpassIIR: need 0 < fc < fs/2");
  if (x.size() < 4) return x;
  // H(s) = 1 / (s³ + 2s² + 2s + 1) (normalised Butterworth), s = c (1 − x)/(1 + x), c = 1/w_a;
  // numerator and denominator multiplied by (1 + x)³.
  const double c = 1.0 / std::tan(std::numbers::pi * fc_hz * dt_s);
  const Poly minus{1.0, -1.0}, plus{1.0, 1.0};
  Poly b = power(plus, 3), a(4, 0.0);
  const Poly t3 = power(minus, 3), t2 = multiply(power(minus, 2), plus), t1 = multiply(minus, power(plus, 2)),
             t0 = power(plus, 3);
  for (int k = 0; k < 4; ++k) a[k] = c * c * c * t3[k] + 2.0 * c * c * t2[k] + 2.0 * c * t1[k] + t0[k];
  const double a0 = a[0];
  for (int k = 0; k < 4; ++k) {
    a[k] /= a0;
    b[k] /= a0;
  }
  const Eigen::VectorXd forward = runFilter(x, b, a);
  const Eigen::VectorXd backward = runFilter(forward.reverse(), b, a);
  return backward.reverse();
}

OpenSimFiltered openSimFilterCoordinates(const Eigen::VectorXd& time, const Eigen::MatrixXd& data, double fc_hz) {
  const Eigen::Index n = time.size();
  if (n < 4 || data.rows() != n) throw std::invalid_argument("openSimFilterCoordinates: need 4 or more rows");
  const Eigen::Index pad = n / 2;
  const auto padded = [&](const Eigen::VectorXd& s) {
    Eigen::VectorXd p(n + 2 * pad);
    for (Eigen::Index k = 1; k <= pad; ++k) {
      p[pad - k] = 2.0 * s[0] - s[std::min(k, n - 1)];
      p[pad + n - 1 + k] = 2.0 * s[n - 1] - s[std::max<Eigen::Index>(n - 1 - k, 0)];
    }
    p.segment(pad, n) = s;
    return p;
  };
  const Eigen::VectorXd tp = padded(time);
  double dt = tp[1] - tp[0];
  for (Eigen::Index k = 1; k + 1 < tp.size(); ++k) dt = std::min(dt, tp[k + 1] - tp[k]);
  if (!(dt > 0.0)) throw std::invalid_argument("openSimFilterCoordinates: times must increase");
  std::vector<double> grid;
  for (double t = tp[0]; t <= tp[tp.size() - 1]; t += dt) grid.push_back(t);  // repeated addition, as OpenSim
  OpenSimFiltered out;
  out.time = Eigen::Map<const Eigen::VectorXd>(grid.data(), static_cast<Eigen::Index>(grid.size()));
  out.data.resize(out.time.size(), data.cols());
  for (Eigen::Index c = 0; c < data.cols(); ++c) {
    const CubicSpline spline(tp, padded(data.col(c)));
    Eigen::VectorXd resampled(out.time.size());
    for (Eigen::Index k = 0; k < out.time.size(); ++k) resampled[k] = spline.value(out.time[k]);
    out.data.col(c) = openSimLowpassIIR(resampled, dt, fc_hz);
  }
  return out;
}

}  // namespace girdle::motion
