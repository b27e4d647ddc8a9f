#include "muscles/millard2012_muscle.hpp"

#include <cmath>
#include <sstream>

#include "multibody/model_error.hpp"

namespace girdle {

namespace {

std::string number(double x) {
  std::ostringstream s;
  s.precision(10);
  s << x;
  return s.str();
}

// Sets `value` to `to` and records the change under `name`.
void change(double& value, double to, const std::string& name, std::vector<std::string>& changes) {
  changes.push_back(name + " " + number(value) + " -> " + number(to));
  value = to;
}

}  // namespace

Millard2012MuscleInUse millard2012MuscleInUse(const Millard2012MuscleProperties& in) {
  const std::string element = "Millard2012EquilibriumMuscle";
  Millard2012MuscleInUse out;
  out.curves = in.curves;
  out.minimum_activation = in.minimum_activation;
  if (!std::isfinite(in.fiber_damping) || in.fiber_damping < 0.0)
    throw ModelError(element, "fiber_damping",
                     "must be finite and non-negative (got " + number(in.fiber_damping) + ")");
  const bool damping = in.fiber_damping >= kMillardMinNonzeroDamping;
  out.damped = damping || in.ignore_tendon_compliance;
  auto& fal = out.curves.active_force_length;
  auto& fv = out.curves.force_velocity;
  if (!out.damped) {
    if (!(in.minimum_activation >= 0.01))
      throw ModelError(element, "minimum_activation",
                       "must be at least 0.01 for the classic (undamped, elastic-tendon) model, whose fibre velocity "
                       "is singular at zero activation (got " +
                           number(in.minimum_activation) + ")");
    if (fal.minimum_value < 0.1) change(fal.minimum_value, 0.1, "ActiveForceLengthCurve minimum_value", out.changes);
    if (fv.concentric_slope_at_vmax < 0.5 * fv.concentric_slope_near_vmax)
      change(fv.concentric_slope_at_vmax, 0.5 * fv.concentric_slope_near_vmax,
             "ForceVelocityCurve concentric_slope_at_vmax", out.changes);
    if (fv.eccentric_slope_at_vmax < 0.5 * fv.eccentric_slope_near_vmax)
      change(fv.eccentric_slope_at_vmax, 0.5 * fv.eccentric_slope_near_vmax,
             "ForceVelocityCurve eccentric_slope_at_vmax", out.changes);
  } else {
    if (!(in.minimum_activation >= 0.0))
      throw ModelError(element, "minimum_activation",
                       "must not be negative (got " + number(in.minimum_activation) + ")");
    if (in.minimum_activation > 1.0) change(out.minimum_activation, 1.0, "minimum_activation", out.changes);
    if (fal.minimum_value > 0.0) change(fal.minimum_value, 0.0, "ActiveForceLengthCurve minimum_value", out.changes);
    if (fv.concentric_slope_at_vmax > 0.0)
      change(fv.concentric_slope_at_vmax, 0.0, "ForceVelocityCurve concentric_slope_at_vmax", out.changes);
    if (fv.eccentric_slope_at_vmax > 0.0)
      change(fv.eccentric_slope_at_vmax, 0.0, "ForceVelocityCurve eccentric_slope_at_vmax", out.changes);
  }
  if (!(in.min_control >= out.minimum_activation))
    throw ModelError(element, "min_control",
                     "must not be below minimum_activation " + number(out.minimum_activation) + " (got " +
                         number(in.min_control) + "; OpenSim refuses such a muscle)");
  return out;
}

}  // namespace girdle
