#include "muscles/muscle_parameters.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "multibody/model_error.hpp"

namespace girdle {

double MuscleParameters::fibreWidth() const { return optimal_fibre_length * std::sin(pennation_at_optimal); }

namespace {

std::string describe(double x, const char* unit) {
  std::ostringstream s;
  s.precision(10);
  s << "got " << x;
  if (unit[0] != '\0') s << ' ' << unit;
  return s.str();
}

class Checker {
 public:
  explicit Checker(const MuscleParameters& p)
      : element_("muscle " + (p.name.empty() ? std::string("<unnamed>") : p.name)) {}

  void positive(double x, const char* field, const char* symbol, const char* unit) const {
    if (!(std::isfinite(x) && x > 0.0))
      fail(field, std::string(symbol) + " must be positive and finite (" + describe(x, unit) + ")");
  }
  void nonNegative(double x, const char* field, const char* symbol, const char* unit) const {
    if (!(std::isfinite(x) && x >= 0.0))
      fail(field, std::string(symbol) + " must be finite and non-negative (" + describe(x, unit) + ")");
  }
  void finite(double x, const std::string& field) const {
    if (!std::isfinite(x)) fail(field, "must be finite (" + describe(x, "") + ")");
  }
  [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
    throw ModelError(element_, field, problem);
  }

 private:
  std::string element_;
};

void validateCurves(const Checker& check, const MuscleCurves& curves) {
  if (const auto* t = curves.thelen()) {
    check.positive(t->active_shape, "curves.active_shape", "Thelen KshapeActive (gamma)", "");
    check.positive(t->passive_shape, "curves.passive_shape", "Thelen KshapePassive (kPE)", "");
    check.positive(t->passive_strain_at_one, "curves.passive_strain_at_one", "Thelen FmaxMuscleStrain (e0M)", "");
    check.positive(t->af, "curves.af", "Thelen Af", "");
    if (!(std::isfinite(t->flen) && t->flen > 1.0))
      check.fail("curves.flen", "Thelen Flen must be finite and greater than 1 (" + describe(t->flen, "") + ")");
    const double th = t->fv_linear_extrap_threshold;
    if (!(std::isfinite(th) && th > 1.0 / t->flen && th < 1.0))
      check.fail("curves.fv_linear_extrap_threshold",
                 "must lie in (1/Flen, 1) = (" + std::to_string(1.0 / t->flen) + ", 1) (" + describe(th, "") + ")");
    if (!(std::isfinite(t->fv_activation) && t->fv_activation > 0.0 && t->fv_activation <= 1.0))
      check.fail("curves.fv_activation", "must lie in (0, 1] (" + describe(t->fv_activation, "") + ")");
    return;
  }
  if (curves.millard()) return;  // its constructor has checked every parameter
  const auto* d = curves.deGroote();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j)
      check.finite(d->active[i][j], "curves.active[" + std::to_string(i) + "][" + std::to_string(j) + "]");
  for (int j = 0; j < 4; ++j) check.finite(d->force_velocity[j], "curves.force_velocity[" + std::to_string(j) + "]");
  if (!(d->force_velocity[0] * d->force_velocity[1] > 0.0))
    check.fail("curves.force_velocity", "d1·d2 must be positive, or f_V would decrease with velocity");
  check.finite(d->passive_shape, "curves.passive_shape");
  if (d->passive_shape == 0.0) check.fail("curves.passive_shape", "De Groote kPE must be non-zero");
  check.positive(d->passive_strain_at_one, "curves.passive_strain_at_one", "De Groote e0", "");
}

}  // namespace

void validate(const MuscleParameters& p) {
  const Checker check(p);
  check.positive(p.max_isometric_force, "max_isometric_force", "F0", "N");
  check.positive(p.optimal_fibre_length, "optimal_fibre_length", "L0", "m");
  check.nonNegative(p.tendon_slack_length, "tendon_slack_length", "LTs", "m");
  if (!(std::isfinite(p.pennation_at_optimal) && p.pennation_at_optimal >= 0.0 &&
        p.pennation_at_optimal < 0.5 * std::numbers::pi))
    check.fail("pennation_at_optimal",
               "alpha0 must lie in [0, pi/2) rad (" + describe(p.pennation_at_optimal, "rad") + ")");
  check.positive(p.max_contraction_velocity, "max_contraction_velocity", "vmax", "L0/s");
  check.positive(p.pcsa, "pcsa", "PCSA", "m^2");
  check.positive(p.volume, "volume", "volume", "m^3");
  check.positive(p.activation_time_constant, "activation_time_constant", "tau_act", "s");
  check.positive(p.deactivation_time_constant, "deactivation_time_constant", "tau_deact", "s");
  if (!(std::isfinite(p.min_activation) && p.min_activation >= 0.0 && p.min_activation < 1.0))
    check.fail("min_activation", "a_min must lie in [0, 1) (" + describe(p.min_activation, "") + ")");
  if (!(std::isfinite(p.max_activation) && p.max_activation > p.min_activation && p.max_activation <= 1.0))
    check.fail("max_activation", "a_max must lie in (a_min, 1] = (" + std::to_string(p.min_activation) + ", 1] (" +
                                     describe(p.max_activation, "") + ")");
  validateCurves(check, p.curves);
}

PcsaAndVolume pcsaAndVolumeFromSpecificTension(double f0, double l0, double sigma) {
  const double pcsa = f0 / sigma;
  return {pcsa, pcsa * l0};
}

}  // namespace girdle
