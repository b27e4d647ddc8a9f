#include "muscles/muscle_work.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace girdle {

namespace {

[[noreturn]] void fail(std::string_view muscle, const std::string& problem) {
  std::string msg = muscle.empty() ? std::string("muscle work") : "muscle " + std::string(muscle) + ", work";
  throw std::invalid_argument(msg + ": " + problem);
}

void checkTime(std::span<const double> t, std::string_view muscle) {
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (!std::isfinite(t[k])) fail(muscle, "time sample " + std::to_string(k) + " is not finite");
    if (k > 0 && !(t[k] > t[k - 1])) fail(muscle, "time must increase strictly (sample " + std::to_string(k) + ")");
  }
}

}  // namespace

WorkSummary integrateWork(std::span<const double> t, std::span<const double> power, std::string_view muscle) {
  if (t.size() != power.size())
    fail(muscle, "time has " + std::to_string(t.size()) + " samples but power has " + std::to_string(power.size()));
  checkTime(t, muscle);
  for (std::size_t k = 0; k < power.size(); ++k)
    if (!std::isfinite(power[k])) fail(muscle, "power sample " + std::to_string(k) + " is not finite");
  WorkSummary w;
  for (std::size_t k = 0; k + 1 < t.size(); ++k) {
    const double h = t[k + 1] - t[k];
    const double p0 = power[k], p1 = power[k + 1];
    w.net += 0.5 * h * (p0 + p1);
    if (p0 >= 0.0 && p1 >= 0.0) {
      w.positive += 0.5 * h * (p0 + p1);
    } else if (p0 <= 0.0 && p1 <= 0.0) {
      w.negative += 0.5 * h * (p0 + p1);
    } else {
      // Opposite signs: the linear interpolant vanishes at τ = h·p0/(p0 − p1) from t_k.
      const double tau = h * p0 / (p0 - p1);
      const double first = 0.5 * tau * p0, second = 0.5 * (h - tau) * p1;
      if (p0 > 0.0) {
        w.positive += first;
        w.negative += second;
      } else {
        w.negative += first;
        w.positive += second;
      }
    }
  }
  return w;
}

WorkSummary muscleWork(std::span<const double> t, std::span<const double> force, std::span<const double> v_mt,
                       std::string_view muscle) {
  if (force.size() != t.size() || v_mt.size() != t.size())
    fail(muscle, "time, force and velocity must have the same number of samples (" + std::to_string(t.size()) + ", " +
                     std::to_string(force.size()) + ", " + std::to_string(v_mt.size()) + ")");
  std::vector<double> power(t.size());
  for (std::size_t k = 0; k < t.size(); ++k) power[k] = musclePower(force[k], v_mt[k]);
  return integrateWork(t, power, muscle);
}

}  // namespace girdle
