#include "motion/time_profile.hpp"

#include <algorithm>
#include <stdexcept>

namespace girdle::motion {

ProfileValue minimumJerk(double tau) {
  const double t = std::clamp(tau, 0.0, 1.0);
  const double t2 = t * t;
  const double u = 1.0 - t;
  return {t2 * t * (10.0 - 15.0 * t + 6.0 * t2), 30.0 * t2 * u * u, 60.0 * t * u * (1.0 - 2.0 * t)};
}

SmoothProfile::SmoothProfile(double level, double t0)
    : start_level_(level), start_time_(t0), end_time_(t0), end_level_(level) {}

SmoothProfile& SmoothProfile::rampTo(double level, double duration) {
  if (!(duration > 0.0)) throw std::invalid_argument("SmoothProfile: a ramp needs a positive duration");
  segments_.push_back({end_time_, duration, end_level_, level});
  end_time_ += duration;
  end_level_ = level;
  return *this;
}

SmoothProfile& SmoothProfile::hold(double duration) {
  if (duration < 0.0) throw std::invalid_argument("SmoothProfile: a hold needs a non-negative duration");
  if (duration > 0.0) segments_.push_back({end_time_, duration, end_level_, end_level_});
  end_time_ += duration;
  return *this;
}

ProfileValue SmoothProfile::at(double t) const {
  if (segments_.empty() || t <= start_time_) return {segments_.empty() ? end_level_ : start_level_, 0.0, 0.0};
  for (const Segment& s : segments_) {
    if (t > s.t0 + s.duration) continue;
    const ProfileValue m = minimumJerk((t - s.t0) / s.duration);
    const double d = s.to - s.from;
    return {s.from + d * m.value, d * m.rate / s.duration, d * m.acceleration / (s.duration * s.duration)};
  }
  return {end_level_, 0.0, 0.0};
}

}  // namespace girdle::motion
