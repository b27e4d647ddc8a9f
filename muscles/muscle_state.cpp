#include "muscles/muscle_state.hpp"

#include <cmath>
#include <numbers>

namespace girdle {

std::string_view muscleStatusName(MuscleStatus status) {
  switch (status) {
    case MuscleStatus::kOk: return "ok";
    case MuscleStatus::kSlack: return "slack";
    case MuscleStatus::kNonFinite: return "non-finite input";
  }
  return "unknown";
}

MuscleState muscleState(const MuscleParameters& p, double l_mt, double v_mt) {
  MuscleState s;
  if (!std::isfinite(l_mt) || !std::isfinite(v_mt)) return s;  // NonFinite, all zero
  s.musculotendon_length = l_mt;
  s.musculotendon_velocity = v_mt;
  const double x = l_mt - p.tendon_slack_length;
  const double w = p.fibreWidth();
  s.fibre_length_along_tendon = x;
  if (!(x > 0.0)) {
    s.status = MuscleStatus::kSlack;
    s.fibre_length = w;
    s.norm_fibre_length = w / p.optimal_fibre_length;
    if (w > 0.0) {
      s.cos_pennation = 0.0;
      s.sin_pennation = 1.0;
      s.pennation = 0.5 * std::numbers::pi;
    } else {
      s.cos_pennation = 1.0;
    }
    return s;
  }
  s.status = MuscleStatus::kOk;
  const double l_m = std::hypot(x, w);
  s.fibre_length = l_m;
  s.cos_pennation = x / l_m;
  s.sin_pennation = w / l_m;
  s.pennation = std::atan2(w, x);
  s.fibre_velocity = s.cos_pennation * v_mt;
  s.norm_fibre_length = l_m / p.optimal_fibre_length;
  s.norm_fibre_velocity = s.fibre_velocity / p.maxContractionVelocity_m_per_s();
  s.pennation_rate = -w * v_mt / (l_m * l_m);  // = −tan α · v_M/l_M
  return s;
}

}  // namespace girdle
