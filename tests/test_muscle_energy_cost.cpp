// Praagman/Quental energy cost terms: value against the formula, gradient and Hessian against
// central differences of a direct evaluation, quadratic in a, the decided default weights.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "muscles/energy_cost.hpp"

using namespace girdle;

namespace {

MuscleParameters muscle(const MuscleCurves& curves) {
  MuscleParameters p;
  p.name = "SUPSP";
  p.max_isometric_force = 869.4;
  p.optimal_fibre_length = 0.0556;
  p.tendon_slack_length = 0.0235;
  p.pennation_at_optimal = 7.0 * std::numbers::pi / 180.0;
  const PcsaAndVolume pv = pcsaAndVolumeFromSpecificTension(p.max_isometric_force, p.optimal_fibre_length);
  p.pcsa = pv.pcsa;
  p.volume = pv.volume;
  p.curves = curves;
  return p;
}

// The cost evaluated from scratch: F_CE(a) computed by the force model, then the formula.
double directCost(const EnergyCostWeights& w, const MuscleParameters& p, const MuscleForce& f, double a) {
  return w.c1 * p.volume * f.contractileForce(a) / p.pcsa + w.c2 * p.volume * a + w.c3 * a * a;
}

}  // namespace

TEST(MuscleEnergyCost, DecidedDefaultWeights) {
  const double vbar = 2.5e-4;  // m³
  const EnergyCostWeights w = decidedEnergyCostWeights(vbar);
  EXPECT_EQ(w.c1, 1.0);
  EXPECT_NEAR(w.c2, 0.11e6, 1e-6);  // σ/3 = 0.33 MPa/3
  EXPECT_NEAR(w.c3, 0.01 * 0.33e6 * vbar, 1e-12);
  // The reason for c2: at a = 1, f_L = f_V = 1 calcium pumping is 25 % of the total.
  const double V = 1e-4, F0 = 330.0, pcsa = F0 / 0.33e6;
  const QuadraticInActivation j = energyCostTerm(w, V, pcsa, F0);
  const double stress_term = w.c1 * V * F0 / pcsa, calcium_term = w.c2 * V;
  EXPECT_NEAR(calcium_term / (stress_term + calcium_term), 0.25, 1e-14);
  EXPECT_NEAR(j.value(1.0), stress_term + calcium_term + w.c3, 1e-12);
}

TEST(MuscleEnergyCost, QuadraticInActivationWithExactGradientAndHessian) {
  const EnergyCostWeights w = decidedEnergyCostWeights(1.7e-4);
  for (const MuscleCurves& curves : {MuscleCurves{}, MuscleCurves::thelen2003()}) {
    const MuscleParameters p = muscle(curves);
    for (double lmt : {0.07, 0.08, 0.09}) {
      for (double vmt : {-0.3, 0.0, 0.2}) {
        const MuscleForce f = muscleForce(p, muscleState(p, lmt, vmt));
        ASSERT_EQ(f.status, MuscleStatus::kOk);
        const QuadraticInActivation j = energyCostTerm(w, p, f);
        EXPECT_EQ(j.constant, 0.0);
        const double h = 1e-5;
        for (double a : {0.0, 0.01, 0.4, 1.0}) {
          const double direct = directCost(w, p, f, a);
          EXPECT_NEAR(j.value(a), direct, 1e-12 * std::max(1.0, std::abs(direct)));
          const double grad_fd = (directCost(w, p, f, a + h) - directCost(w, p, f, a - h)) / (2 * h);
          // A larger step for the second difference: rounding, not truncation, limits it.
          const double hh = 1e-3;
          const double hess_fd =
              (directCost(w, p, f, a + hh) - 2 * directCost(w, p, f, a) + directCost(w, p, f, a - hh)) / (hh * hh);
          EXPECT_NEAR(j.gradient(a), grad_fd, 1e-7 * std::max(1.0, std::abs(grad_fd)));
          EXPECT_NEAR(j.hessian(), hess_fd, 1e-6 * std::max(1.0, std::abs(j.hessian())));
          // Exactly quadratic: the third difference vanishes and the Hessian is 2 c3 everywhere.
          const double third = directCost(w, p, f, a + 0.3) - 3 * directCost(w, p, f, a + 0.1) +
                               3 * directCost(w, p, f, a - 0.1) - directCost(w, p, f, a - 0.3);
          EXPECT_NEAR(third, 0.0, 1e-10 * std::max(1.0, std::abs(direct)));
        }
        EXPECT_DOUBLE_EQ(j.hessian(), 2.0 * w.c3);
        EXPECT_GT(j.hessian(), 0.0);  // strictly convex with c3 > 0
      }
    }
  }
}

TEST(MuscleEnergyCost, ConstantContractileForcePartEntersOnlyTheConstant) {
  const EnergyCostWeights w{2.0, 5e4, 3.0};
  const QuadraticInActivation j0 = energyCostTerm(w, 2e-4, 3e-3, 800.0);
  const QuadraticInActivation j1 = energyCostTerm(w, 2e-4, 3e-3, 800.0, 120.0);
  EXPECT_DOUBLE_EQ(j1.linear, j0.linear);
  EXPECT_DOUBLE_EQ(j1.quadratic, j0.quadratic);
  EXPECT_NEAR(j1.constant, 2.0 * 2e-4 * 120.0 / 3e-3, 1e-12);
  // By hand: linear = c1 V k/PCSA + c2 V = 2·2e-4·800/3e-3 + 5e4·2e-4 = 106.667 + 10.
  EXPECT_NEAR(j0.linear, 2.0 * 2e-4 * 800.0 / 3e-3 + 5e4 * 2e-4, 1e-12);
  EXPECT_NEAR(j0.value(0.5), 0.25 * 3.0 + 0.5 * j0.linear, 1e-12);
}
