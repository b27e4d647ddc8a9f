// Terms of the energy-related cost of Praagman et al. (2006) as written by Quental et al.
// (2012), per muscle i and frame t, and their derivatives with respect to the activation.
//
// Theory (reference/cost-function.md; reference/muscle-parameters.md "Decided"):
//   J_it(a) = c1 · V · F_CE(a)/PCSA  +  c2 · V · a  +  c3 · a²
// V the muscle volume (m³), PCSA its cross-section (m²), F_CE the contractile-element force
// (N): the first term is stress × volume (J, cross-bridge cost), the second activation ×
// volume (calcium pumping), the third a small quadratic that makes the optimum unique.
// Units: c1 dimensionless, c2 J/m³ (= Pa), c3 J; J in J.
//
// Linearity in a, checked: for a rigid-tendon Hill muscle F_CE(a) = a · F0 f_L f_V with
// f_L(l̃), f_V(ṽ) fixed by the motion (muscle_force.hpp: f_V never depends on a, including
// Thelen's, which is evaluated at the fixed activation fv_activation). Hence with
// k = F0 f_L f_V (N per unit a) and an optional constant part f0 (N, zero for the pure
// contractile element; set it to the passive force if a user wants the whole fibre force):
//   J(a)   = c3 a² + (c1 V k/PCSA + c2 V) a + c1 V f0/PCSA      — a quadratic in a,
//   ∂J/∂a  = 2 c3 a + c1 V k/PCSA + c2 V,
//   ∂²J/∂a² = 2 c3   (constant; the Hessian over all muscles and frames is diagonal, 2 c3 I).
// With c3 > 0 the cost is strictly convex in a; with c3 = 0 it is linear (not strictly convex).
// If Thelen's V(a) = 0.25 + 0.75 a were evaluated at the current a instead, F_CE would not be
// linear in a and none of this would hold.
//
// Default weights (the project's "Decided" rule, until the published ones are found):
//   c1 = 1,  c2 = σ/3,  c3 = 0.01 σ V̄,  σ = F0/PCSA = 0.33 MPa, V̄ the mean muscle volume.
// Reason for c2: at a = 1, f_L = f_V = 1 the first term is c1 V σ and calcium pumping takes
// 25 % of the total (Nikooyan et al. 2013): c2 V/(c1 V σ + c2 V) = 1/4 → c2 = σ/3.
#pragma once

#include "muscles/muscle_force.hpp"

namespace girdle {

struct EnergyCostWeights {
  double c1 = 1.0;  ///< dimensionless
  double c2 = 0.0;  ///< J/m³
  double c3 = 0.0;  ///< J
};

/// c1 = 1, c2 = σ/3, c3 = 0.01 σ V̄ (σ in Pa, V̄ in m³).
EnergyCostWeights decidedEnergyCostWeights(double mean_volume, double specific_tension_Pa = 0.33e6);

/// J(a) = quadratic a² + linear a + constant, with its derivatives.
struct QuadraticInActivation {
  double constant = 0.0;   ///< J
  double linear = 0.0;     ///< J per unit a
  double quadratic = 0.0;  ///< J per unit a²

  double value(double a) const { return (quadratic * a + linear) * a + constant; }
  double gradient(double a) const { return 2.0 * quadratic * a + linear; }
  double hessian() const { return 2.0 * quadratic; }
};

/// The cost term of one muscle in one frame, with F_CE(a) = k·a + f0 (N).
QuadraticInActivation energyCostTerm(const EnergyCostWeights& w, double volume, double pcsa,
                                     double contractile_force_per_activation,
                                     double contractile_force_at_zero_activation = 0.0);

/// The same for muscle p with force terms f: k = f.active_fibre_coefficient, f0 = 0.
QuadraticInActivation energyCostTerm(const EnergyCostWeights& w, const MuscleParameters& p, const MuscleForce& f);

}  // namespace girdle
