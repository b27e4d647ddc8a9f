#include "muscles/energy_cost.hpp"

namespace girdle {

EnergyCostWeights decidedEnergyCostWeights(double mean_volume, double sigma) {
  return {1.0, sigma / 3.0, 0.01 * sigma * mean_volume};
}

QuadraticInActivation energyCostTerm(const EnergyCostWeights& w, double volume, double pcsa, double k, double f0) {
  const double stress_weight = w.c1 * volume / pcsa;  // J per N of F_CE
  return {stress_weight * f0, stress_weight * k + w.c2 * volume, w.c3};
}

QuadraticInActivation energyCostTerm(const EnergyCostWeights& w, const MuscleParameters& p, const MuscleForce& f) {
  return energyCostTerm(w, p.volume, p.pcsa, f.active_fibre_coefficient, 0.0);
}

}  // namespace girdle
