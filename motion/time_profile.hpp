// Smooth time profiles for prescribed motions.
//
// Minimum jerk (Flash & Hogan 1985): the quintic that moves from 0 to 1 over τ ∈ [0, 1]
// with zero velocity and acceleration at both ends,
//     s(τ) = 10τ³ − 15τ⁴ + 6τ⁵,   s' = 30τ²(1 − τ)²,   s'' = 60τ(1 − τ)(1 − 2τ),
// so a joint angle θ(t) = θ₀ + (θ₁ − θ₀) s(t/T) starts and ends at rest, without a jump in
// acceleration (no infinite jerk). Peak speed 1.875 (θ₁ − θ₀)/T at mid-motion; peak
// acceleration ±5.774 (θ₁ − θ₀)/T² at τ = 0.5 ∓ √3/6.
//
// A piecewise profile strings such ramps together (rise, hold, return: a shrug); it keeps
// zero velocity and acceleration at every segment boundary, so it is C² throughout.
#pragma once

#include <vector>

namespace girdle::motion {

struct ProfileValue {
  double value = 0.0;         // s
  double rate = 0.0;          // ds/dt (1/s)
  double acceleration = 0.0;  // d²s/dt² (1/s²)
};

/// s, ds/dτ, d²s/dτ² of the minimum-jerk ramp at τ (clamped to [0, 1]).
ProfileValue minimumJerk(double tau);

/// A value that moves between levels with minimum-jerk ramps.
class SmoothProfile {
 public:
  /// Starts at `level` at time `t0`.
  explicit SmoothProfile(double level = 0.0, double t0 = 0.0);
  /// Ramps to `level` over `duration` s (> 0) after the end of the previous segment.
  SmoothProfile& rampTo(double level, double duration);
  /// Holds the current level for `duration` s.
  SmoothProfile& hold(double duration);

  ProfileValue at(double t) const;
  double endTime() const { return end_time_; }

 private:
  struct Segment {
    double t0, duration, from, to;
  };
  std::vector<Segment> segments_;
  double start_level_, start_time_, end_time_, end_level_;
};

}  // namespace girdle::motion
