// Fibre state of a rigid-tendon muscle from its path: musculotendon length and velocity →
// fibre length, fibre velocity, pennation, normalised quantities.
//
// Theory (constant-thickness pennation, Zajac 1989; OpenSim's MuscleFixedWidthPennationModel):
// the fibre width w = L0 sin α0 is constant, the tendon is rigid (length LTs), so with the
// fibre length along the tendon x = l_MT − LTs:
//   l_M = sqrt(x² + w²),   cos α = x/l_M,   sin α = w/l_M   (α = α0 at l_M = L0).
// Differentiating l_M² = x² + w² in time (ẇ = 0, ẋ = v_MT):
//   v_M = (x/l_M) v_MT = cos α · v_MT,   α̇ = −tan α · v_M/l_M.
// Normalised: l̃ = l_M/L0, ṽ = v_M/(vmax·L0), vmax in L0/s (default 10).
// Signs: v_MT > 0 lengthening (eccentric), < 0 shortening (concentric); v_M likewise.
// Units: m, m/s, rad; l̃, ṽ dimensionless.
//
// Status:
//   Ok         x > 0 and finite inputs.
//   Slack      x ≤ 0: the path is no longer than the tendon, which cannot push; the muscle
//              transmits no force. The geometry members then hold placeholders (l_M = w,
//              cos α = 0 for a pennated muscle; l_M = 0, cos α = 1 for a parallel one;
//              velocities 0), never NaN; muscleForce() gives zero force.
//   NonFinite  l_MT or v_MT is NaN or infinite; every member is 0.
// Differences from OpenSim: OpenSim clamps the fibre at a minimum length (pennation at most
// acos(0.1) = 84.3°, or 0.01 L0 for a parallel fibre) instead of reporting a status, and gives
// a path shorter than LTs that minimum length; girdle reports Slack instead.
// The range in which a fibre can work as a muscle (reference/muscle-parameters.md, "Decided" 3)
// is kWorkingRangeMin ≤ l̃ ≤ kWorkingRangeMax; isInWorkingRange tells.
#pragma once

#include <string_view>

#include "muscles/muscle_parameters.hpp"

namespace girdle {

enum class MuscleStatus { kOk, kSlack, kNonFinite };
std::string_view muscleStatusName(MuscleStatus status);

inline constexpr double kWorkingRangeMin = 0.5;
inline constexpr double kWorkingRangeMax = 1.6;

struct MuscleState {
  MuscleStatus status = MuscleStatus::kNonFinite;
  double musculotendon_length = 0.0;       ///< l_MT (m)
  double musculotendon_velocity = 0.0;     ///< v_MT (m/s), lengthening positive
  double fibre_length_along_tendon = 0.0;  ///< x = l_MT − LTs = l_M cos α (m) (Slack: the actual x ≤ 0)
  double fibre_length = 0.0;               ///< l_M (m)
  double fibre_velocity = 0.0;             ///< v_M (m/s), lengthening positive
  double norm_fibre_length = 0.0;          ///< l̃ = l_M/L0
  double norm_fibre_velocity = 0.0;        ///< ṽ = v_M/(vmax L0)
  double cos_pennation = 0.0;              ///< cos α
  double sin_pennation = 0.0;              ///< sin α
  double pennation = 0.0;                  ///< α (rad)
  double pennation_rate = 0.0;             ///< α̇ (rad/s)

  bool ok() const { return status == MuscleStatus::kOk; }
  bool isInWorkingRange() const {
    return ok() && norm_fibre_length >= kWorkingRangeMin && norm_fibre_length <= kWorkingRangeMax;
  }
};

/// The fibre state at musculotendon length l_MT (m) and lengthening velocity v_MT (m/s).
MuscleState muscleState(const MuscleParameters& p, double musculotendon_length, double musculotendon_velocity);

}  // namespace girdle
