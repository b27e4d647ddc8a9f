#include "muscles/muscle_force.hpp"

namespace girdle {

MuscleForce muscleForce(const MuscleParameters& p, const MuscleState& s) {
  MuscleForce f;
  f.status = s.status;
  if (!s.ok()) return f;
  const double f0 = p.max_isometric_force;
  f.active_force_length = p.curves.activeForceLength(s.norm_fibre_length).value;
  const double fv = p.curves.forceVelocity(s.norm_fibre_velocity).value;
  f.velocity_beyond_vmax = fv < 0.0;
  f.force_velocity = f.velocity_beyond_vmax ? 0.0 : fv;
  f.passive_force_length = p.curves.passiveForceLength(s.norm_fibre_length).value;
  f.cos_pennation = s.cos_pennation;
  f.active_fibre_coefficient = f0 * f.active_force_length * f.force_velocity;
  f.passive_fibre_force = f0 * f.passive_force_length;
  f.active_tendon_coefficient = f.active_fibre_coefficient * s.cos_pennation;
  f.passive_tendon_force = f.passive_fibre_force * s.cos_pennation;
  return f;
}

}  // namespace girdle
