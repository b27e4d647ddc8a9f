#include "muscles/thelen2003_curves.hpp"

#include <cmath>

namespace girdle {

namespace {
double velocityScale(double activation) { return 0.25 + 0.75 * activation; }  // V(a) / v_max
}  // namespace

double Thelen2003Curves::extrapolationVelocity() const {
  const double f = extrapolationForce();
  return (flen - 1.0) * (f - 1.0) / (eccentricShape() * (flen - f));
}

double Thelen2003Curves::extrapolationSlope() const {
  const double gap = flen - extrapolationForce();
  return (flen - 1.0) * (flen - 1.0) / (eccentricShape() * gap * gap);
}

CurveValue thelenActiveForceLength(const Thelen2003Curves& c, double l) {
  const double x = l - 1.0;
  const double f = std::exp(-x * x / c.active_shape);
  return {f, -2.0 * x / c.active_shape * f};
}

CurveValue thelenPassiveForceLength(const Thelen2003Curves& c, double l) {
  if (!(l > 1.0)) return {0.0, 0.0};
  const double k = c.passive_shape, e0 = c.passive_strain_at_one;
  const double denominator = std::expm1(k);
  return {std::expm1(k * (l - 1.0) / e0) / denominator, k / e0 * std::exp(k * (l - 1.0) / e0) / denominator};
}

CurveValue thelenForceVelocity(const Thelen2003Curves& c, double v, double activation) {
  const double scale = velocityScale(activation);
  const double u = v / scale;
  const double af = c.af, flen = c.flen, ecc = c.eccentricShape(), d = flen - 1.0;
  const double u_star = c.extrapolationVelocity();
  double f = 0.0, df_du = 0.0;
  if (u <= -1.0) {
    f = 0.0;
    df_du = 0.0;
  } else if (u <= 0.0) {
    const double den = 1.0 - u / af;
    f = (1.0 + u) / den;
    df_du = (1.0 + 1.0 / af) / (den * den);
  } else if (u < u_star) {
    const double den = d + ecc * u;
    f = (d + ecc * flen * u) / den;
    df_du = ecc * d * (flen - 1.0) / (den * den);
  } else {
    const double s = c.extrapolationSlope();
    f = c.extrapolationForce() + (u - u_star) / s;
    df_du = 1.0 / s;
  }
  return {f, df_du / scale};
}

CurveValue thelenFibreVelocityFromMultiplier(const Thelen2003Curves& c, double f, double activation) {
  const double scale = velocityScale(activation);
  const double af = c.af, flen = c.flen, ecc = c.eccentricShape(), d = flen - 1.0;
  const double f_star = c.extrapolationForce();
  double u = 0.0, du_df = 0.0;
  if (f <= 0.0) {
    u = -1.0 + (1.0 + 1.0 / af) * f;
    du_df = 1.0 + 1.0 / af;
  } else if (f <= 1.0) {
    const double den = 1.0 + f / af;
    u = (f - 1.0) / den;
    du_df = (1.0 + 1.0 / af) / (den * den);
  } else if (f < f_star) {
    const double gap = flen - f;
    u = d * (f - 1.0) / (ecc * gap);
    du_df = d * (flen - 1.0) / (ecc * gap * gap);
  } else {
    u = c.extrapolationVelocity() + c.extrapolationSlope() * (f - f_star);
    du_df = c.extrapolationSlope();
  }
  return {scale * u, scale * du_df};
}

}  // namespace girdle
