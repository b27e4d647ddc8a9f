#include "muscles/working_range.hpp"

#include <algorithm>
#include <cmath>

namespace girdle {

double rigidTendonFibreLength(double L, double L0, double LTs, double alpha) {
  const double x = L - LTs;
  if (x <= 0.0) return 0.0;
  return std::hypot(x, L0 * std::sin(alpha)) / L0;
}

namespace {
constexpr int kMaxSteps = 60;
constexpr double kStep = 0.02;
constexpr double kSlack = 1e-9;
}  // namespace

WorkingRangeChange applyWorkingRange(MuscleParameters& p, double L_min, double L_max, const WorkingRange& w) {
  const double alpha = p.pennation_at_optimal;
  const auto range = [&](double L0, double LTs) {
    const double a = rigidTendonFibreLength(L_min, L0, LTs, alpha), b = rigidTendonFibreLength(L_max, L0, LTs, alpha);
    return std::pair<double, double>(std::min(a, b), std::max(a, b));
  };
  const auto inside = [&](const std::pair<double, double>& r) {
    return r.first >= w.low - kSlack && r.second <= w.high + kSlack;
  };
  // The tendon length that puts l̃ = bound at the path length L (−1: none does).
  const auto tendonFor = [&](double bound, double L, double L0) {
    const double along = (bound * L0) * (bound * L0) - std::pow(L0 * std::sin(alpha), 2);
    return along > 0.0 ? L - std::sqrt(along) : -1.0;
  };
  WorkingRangeChange out;
  double L0 = p.optimal_fibre_length, LTs = p.tendon_slack_length;
  auto r = range(L0, LTs);
  out.lo_before = r.first;
  out.hi_before = r.second;
  while (!inside(r)) {
    // The tendon shift that puts the violated end on its bound.
    const bool too_long = r.second > w.high;
    const double bound = too_long ? w.high : w.low, L = too_long ? L_max : L_min;
    const double shifted = tendonFor(bound, L, L0);
    if (shifted >= 0.0 && inside(range(L0, shifted))) {
      LTs = shifted;
      r = range(L0, LTs);
      break;
    }
    if (out.steps == kMaxSteps) {
      out.reached = false;
      break;
    }
    const double step = kStep * L0;
    LTs = std::max(0.0, LTs - step * std::cos(alpha));
    L0 += step;
    ++out.steps;
    r = range(L0, LTs);
  }
  if (!out.reached) {
    // The range is wider than the rule can fit: keep the muscle able to act over most of it
    // and free of passive force at its long end, i.e. only the upper bound (tendon shift,
    // then L0 steps with LTs at zero if the shift alone cannot do it).
    L0 = p.optimal_fibre_length;
    LTs = p.tendon_slack_length;
    out.steps = 0;
    const auto upper = [&] { return range(L0, LTs).second; };
    if (upper() > w.high) {
      LTs = std::max(0.0, tendonFor(w.high, L_max, L0));  // l̃ = 1.1 > sin α0: always a length
      while (upper() > w.high + kSlack && out.steps < kMaxSteps) {
        L0 += kStep * L0;
        ++out.steps;
      }
    }
    out.upper_only = true;
    r = range(L0, LTs);
  }
  out.lo_after = r.first;
  out.hi_after = r.second;
  out.changed = L0 != p.optimal_fibre_length || LTs != p.tendon_slack_length;
  if (out.changed) {
    if (p.volume > 0.0) p.volume *= L0 / p.optimal_fibre_length;
    p.optimal_fibre_length = L0;
    p.tendon_slack_length = LTs;
  }
  return out;
}

}  // namespace girdle
