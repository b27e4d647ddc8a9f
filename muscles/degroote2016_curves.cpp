#include "muscles/degroote2016_curves.hpp"

#include <cmath>

namespace girdle {

DeGroote2016Curves DeGroote2016Curves::openSimAdjusted() {
  DeGroote2016Curves c;
  c.active[0][0] = 0.8150671134243542;
  c.force_velocity = {-0.3211346127989808, -8.149, -0.374, 0.8825327733249912};
  return c;
}

CurveValue deGrooteActiveForceLength(const DeGroote2016Curves& c, double l) {
  CurveValue out;
  for (const auto& b : c.active) {
    const double width = b[2] + b[3] * l;
    const double offset = l - b[1];
    const double exponent = -0.5 * (offset * offset) / (width * width);
    // At a vanishing width the bump is zero (its limit from both sides); exp underflows to
    // zero long before that, and skipping the term avoids 0·∞ in the derivative.
    if (!(exponent > -745.0)) continue;
    const double g = b[0] * std::exp(exponent);
    out.value += g;
    out.derivative += -g * offset * (b[2] + b[1] * b[3]) / (width * width * width);
  }
  return out;
}

CurveValue deGrooteForceVelocity(const DeGroote2016Curves& c, double v) {
  const auto& d = c.force_velocity;
  const double x = d[1] * v + d[2];
  return {d[0] * std::asinh(x) + d[3], d[0] * d[1] / std::sqrt(x * x + 1.0)};
}

CurveValue deGrootePassiveForceLength(const DeGroote2016Curves& c, double l) {
  // The published exponential is negative below optimal length (down to −0.019): a fibre
  // cannot push, so the curve is zero there, as Thelen's is.
  if (l <= 1.0) return {0.0, 0.0};
  const double k = c.passive_shape, e0 = c.passive_strain_at_one;
  const double denominator = std::expm1(k);
  const double e = std::exp(k * (l - 1.0) / e0);
  return {std::expm1(k * (l - 1.0) / e0) / denominator, k / e0 * e / denominator};
}

double deGrooteFibreVelocityFromMultiplier(const DeGroote2016Curves& c, double f) {
  const auto& d = c.force_velocity;
  return (std::sinh((f - d[3]) / d[0]) - d[2]) / d[1];
}

}  // namespace girdle
