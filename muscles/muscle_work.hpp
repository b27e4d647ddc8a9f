// Mechanical power and work of a muscle along a motion.
//
// Theory: the power the musculotendon unit delivers to the skeleton is
//   P = −F_T · v_MT   (W),
// F_T ≥ 0 the tendon force (N), v_MT the lengthening velocity of the path (m/s). P > 0 when
// the muscle shortens under load (concentric, positive work), P < 0 when it is stretched
// (eccentric, negative work). With a rigid tendon this is also the fibre power F_M·v_M
// with the sign flipped, since F_T v_MT = F_M cos α · v_M/cos α.
// Work over a sampled motion t_0 < t_1 < … < t_{n−1}: the power is taken as piecewise linear
// between samples (the trapezoidal rule), and each interval on which it changes sign is split
// at the zero of its linear interpolant, so that
//   W_net = Σ ½ (P_k + P_{k+1})(t_{k+1} − t_k)   (the trapezoidal rule, exactly),
//   W_pos = ∫ max(P, 0),  W_neg = ∫ min(P, 0)   (of the same interpolant), W_pos + W_neg = W_net
// to rounding. Units: J.
// Errors: std::invalid_argument when the series differ in length, a time is not strictly
// increasing or a value is not finite; the message names the muscle when given one.
#pragma once

#include <span>
#include <string_view>

namespace girdle {

/// P = −F_T v_MT (W): positive when shortening (concentric).
inline double musclePower(double tendon_force, double musculotendon_velocity) {
  return -tendon_force * musculotendon_velocity;
}

struct WorkSummary {
  double positive = 0.0;  ///< J, ≥ 0 (concentric)
  double negative = 0.0;  ///< J, ≤ 0 (eccentric)
  double net = 0.0;       ///< J, trapezoidal integral of P
};

/// Work of a power series P(t) (W) sampled at times t (s). Fewer than two samples give zero work.
WorkSummary integrateWork(std::span<const double> time, std::span<const double> power,
                          std::string_view muscle_name = {});

/// Work of a muscle with tendon force F_T(t) (N) and lengthening velocity v_MT(t) (m/s).
WorkSummary muscleWork(std::span<const double> time, std::span<const double> tendon_force,
                       std::span<const double> musculotendon_velocity, std::string_view muscle_name = {});

}  // namespace girdle
