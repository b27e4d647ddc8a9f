// The sharing solver on problems whose optimum is known in closed form: a 1-DOF joint
// with agonists and an antagonist (Σa², OpenSim's static optimisation; the energy cost; the
// stress cost; Σa³; min–max), and a pinned planar segment whose pin multipliers follow
// from the muscle forces. Both formulations (λ as variables; λ eliminated) are checked.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "optim/sharing_results.hpp"
#include "optim/sharing_solver.hpp"
#include "sharing_fixtures.hpp"

using namespace girdle;

namespace {

/// One frame (or several) of the 1-DOF joint of sharing_fixtures.hpp, uncoupled.
SharingProblem oneDof(const std::vector<double>& C, const std::vector<double>& r, const std::vector<double>& e,
                      double dt = 0.01) {
  SharingProblem p = test::oneDofProblem(C, r, e, dt);
  p.coupling.activation_dynamics = false;
  return p;
}

SolverOptions tight(SharingFormulation form = SharingFormulation::kAuto) {
  SolverOptions o;
  o.ipopt.tol = 1e-10;
  o.formulation = form;
  return o;
}

}  // namespace

TEST(SharingKnownAnswers, SumOfSquaredActivationsClosedForm) {
  // Agonists b_i = C_i r_i > 0 and one antagonist; demand τ = 15 N·m.
  const std::vector<double> C = {500, 800, 300, 600}, r = {0.02, 0.03, 0.01, -0.02};
  SharingProblem p = oneDof(C, r, {-15.0});
  p.objective.kind = ObjectiveKind::kActivationPower;
  p.objective.exponent = 2.0;
  const SharingSolution s = solveSharing(p, tight());
  ASSERT_TRUE(s.success()) << toString(s.status);
  // min Σa² s.t. Σ b a = τ, a ≥ 0: a_i = τ b_i / Σ_agonists b², the antagonist off.
  double sb2 = 0.0;
  for (int i = 0; i < 3; ++i) sb2 += (C[i] * r[i]) * (C[i] * r[i]);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(s.activations(i, 0), 15.0 * C[i] * r[i] / sb2, 1e-8) << i;
  EXPECT_NEAR(s.activations(3, 0), 0.0, 1e-8);
  EXPECT_NEAR(s.objective, 15.0 * 15.0 / sb2, 1e-9);
  EXPECT_LT(s.frames[0].max_equation_residual, 1e-9);
  EXPECT_EQ(s.solves.size(), 1u);
  EXPECT_EQ(s.solves[0].status, SolveStatus::kOptimal);
  EXPECT_GT(s.solves[0].iterations, 0);
}

TEST(SharingKnownAnswers, EnergyCostClosedForm) {
  const std::vector<double> C = {500, 800, 300}, r = {0.02, 0.03, 0.025};
  SharingProblem p = oneDof(C, r, {-12.0});
  p.objective.kind = ObjectiveKind::kEnergy;
  p.objective.energy_weights = EnergyCostWeights{1.0, 1.0e5, 200.0};
  p.frames[0].active_fibre_coefficient = Eigen::Vector3d(520, 830, 310);  // K ≠ C (pennation)
  const EnergyCostWeights w = *p.objective.energy_weights;
  // J = Σ q a² + l_i a, q = c3, l_i = c1 V K/PCSA + c2 V; KKT: 2 q a_i + l_i = μ b_i.
  std::vector<double> l(3), b(3);
  for (int i = 0; i < 3; ++i) {
    l[i] = w.c1 * p.muscles[i].volume * p.frames[0].active_fibre_coefficient[i] / p.muscles[i].pcsa +
           w.c2 * p.muscles[i].volume;
    b[i] = C[i] * r[i];
  }
  const double q = w.c3, tau = 12.0;
  double sbl = 0, sbb = 0;
  for (int i = 0; i < 3; ++i) sbl += b[i] * l[i], sbb += b[i] * b[i];
  const double mu = (2 * q * tau + sbl) / sbb;
  for (int i = 0; i < 3; ++i) {
    const double a = (mu * b[i] - l[i]) / (2 * q);
    ASSERT_GT(a, 0.01) << "the closed form needs every muscle active";
    ASSERT_LT(a, 0.99);
  }
  for (const SharingFormulation form : {SharingFormulation::kFull, SharingFormulation::kReduced}) {
    const SharingSolution s = solveSharing(p, tight(form));
    ASSERT_TRUE(s.success()) << toString(form);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(s.activations(i, 0), (mu * b[i] - l[i]) / (2 * q), 1e-8) << toString(form);
  }
}

TEST(SharingKnownAnswers, DefaultEnergyWeightsAreTheDecidedOnes) {
  SharingProblem p = oneDof({500, 800}, {0.02, 0.03}, {-5.0});
  const EnergyCostWeights w = effectiveEnergyWeights(p);
  const double vbar = 0.5 * (p.muscles[0].volume + p.muscles[1].volume);
  EXPECT_EQ(w.c1, 1.0);
  EXPECT_NEAR(w.c2, 0.33e6 / 3.0, 1e-6);
  EXPECT_NEAR(w.c3, 0.01 * 0.33e6 * vbar, 1e-12);
  const SharingSolution s = solveSharing(p, tight());
  ASSERT_TRUE(s.success());
  // The energy per frame as the muscles module defines it.
  double J = 0;
  for (int i = 0; i < 2; ++i)
    J += energyCostTerm(w, p.muscles[i].volume, p.muscles[i].pcsa, p.frames[0].active_tendon_coefficient[i])
             .value(s.activations(i, 0));
  EXPECT_NEAR(s.objective, J, 1e-9 * J);
  EXPECT_NEAR(frameObjective(p, s, 0), J, 1e-9 * J);
}

TEST(SharingKnownAnswers, StressSquaredClosedForm) {
  const std::vector<double> C = {500, 800, 300}, r = {0.02, 0.03, 0.01};
  SharingProblem p = oneDof(C, r, {-10.0});
  p.objective.kind = ObjectiveKind::kStressPower;
  p.objective.exponent = 2.0;
  p.muscles[1].pcsa *= 2.0;  // a larger cross-section makes a muscle cheaper
  // min Σ w_i a_i², w_i = (K_i/PCSA_i)², s.t. Σ b_i a_i = τ: a_i = τ (b_i/w_i) / Σ b_j²/w_j.
  double den = 0;
  std::vector<double> w(3), b(3);
  for (int i = 0; i < 3; ++i) {
    w[i] = std::pow(C[i] / p.muscles[i].pcsa, 2);
    b[i] = C[i] * r[i];
    den += b[i] * b[i] / w[i];
  }
  const SharingSolution s = solveSharing(p, tight());
  ASSERT_TRUE(s.success()) << toString(s.status) << " " << s.solves[0].message << " residual "
                           << s.frames[0].max_equation_residual << " within " << s.frames[0].within_tolerance;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(s.activations(i, 0), 10.0 * (b[i] / w[i]) / den, 1e-8);
  EXPECT_NEAR(s.objective, 10.0 * 10.0 / den, 1e-9 * s.objective);
}

TEST(SharingKnownAnswers, CubedActivationsClosedForm) {
  // General p with exact second derivatives: 3 a_i² = μ b_i ⇒ a_i = τ √b_i / Σ b_j^{3/2}.
  const std::vector<double> C = {500, 800, 300}, r = {0.02, 0.03, 0.01};
  SharingProblem p = oneDof(C, r, {-15.0});
  p.objective.kind = ObjectiveKind::kActivationPower;
  p.objective.exponent = 3.0;
  double den = 0;
  for (int i = 0; i < 3; ++i) den += std::pow(C[i] * r[i], 1.5);
  const SharingSolution s = solveSharing(p, tight());
  ASSERT_TRUE(s.success());
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(s.activations(i, 0), 15.0 * std::sqrt(C[i] * r[i]) / den, 1e-7);
  EXPECT_EQ(s.solves[0].message, "Solve_Succeeded");
}

TEST(SharingKnownAnswers, MinMaxGivesEqualActivations) {
  const std::vector<double> C = {500, 800, 300}, r = {0.02, 0.03, 0.01};
  SharingProblem p = oneDof(C, r, {-15.0});
  p.objective.kind = ObjectiveKind::kMinMaxActivation;
  p.objective.minmax_regularisation = 1e-6;
  const SharingSolution s = solveSharing(p, tight());
  ASSERT_TRUE(s.success());
  const double a = 15.0 / (C[0] * r[0] + C[1] * r[1] + C[2] * r[2]);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(s.activations(i, 0), a, 1e-7);
  ASSERT_EQ(s.minmax_bound.size(), 1);
  EXPECT_NEAR(s.minmax_bound[0], a, 1e-7);
}

TEST(SharingKnownAnswers, PinnedPlanarSegmentMultipliers) {
  // A planar segment pinned at its centre of mass: coordinates (x, y, θ), Φ_v = [I₂ 0]
  // (the pin), gravity −m g on y. Muscle i pulls along d_i with moment arm r_i:
  // Q_i = (d_i, r_i). The θ row decides a (Σa² closed form); the pin rows give
  // λ = e_xy + Σ a_i C_i d_i (the pin force on the segment is −λ).
  const double mg = 2.0 * 9.81;
  const std::vector<Eigen::Vector2d> d = {{0.6, 0.8}, {-0.8, 0.6}, {0.0, 1.0}};
  const std::vector<double> C = {400, 600, 500}, r = {0.03, 0.04, -0.02};
  SharingProblem p;
  for (int i = 0; i < 3; ++i) {
    SharingMuscle mu;
    mu.name = "M" + std::to_string(i);
    p.muscles.push_back(mu);
  }
  SharingFrame f;
  f.constraint_jacobian.resize(2, 3);
  f.constraint_jacobian.insert(0, 0) = 1.0;
  f.constraint_jacobian.insert(1, 1) = 1.0;
  f.inertial_force = Eigen::VectorXd::Zero(3);
  f.applied_force = Eigen::Vector3d(0.0, -mg, -6.0);  // an external moment of −6 N·m
  f.unit_tension_force.resize(3, 3);
  for (int i = 0; i < 3; ++i) {
    f.unit_tension_force.insert(0, i) = d[i].x();
    f.unit_tension_force.insert(1, i) = d[i].y();
    f.unit_tension_force.insert(2, i) = r[i];
  }
  f.active_tendon_coefficient = Eigen::Map<const Eigen::VectorXd>(C.data(), 3);
  f.passive_tendon_force = Eigen::Vector3d(1.0, 0.0, 2.0);  // passive forces enter e
  p.frames.push_back(f);
  p.objective.kind = ObjectiveKind::kActivationPower;
  p.coupling.activation_dynamics = false;
  // θ row: −Σ a C r = e_θ = −6 + Σ P r  ⇒  Σ a C r = 6 − Σ P r.
  const double tau = 6.0 - (1.0 * r[0] + 2.0 * r[2]);
  const double sb2 = std::pow(C[0] * r[0], 2) + std::pow(C[1] * r[1], 2);
  for (const SharingFormulation form : {SharingFormulation::kFull, SharingFormulation::kReduced}) {
    const SharingSolution s = solveSharing(p, tight(form));
    ASSERT_TRUE(s.success()) << toString(form);
    EXPECT_EQ(s.solves[0].formulation, form);
    Eigen::Vector3d a_expected(tau * C[0] * r[0] / sb2, tau * C[1] * r[1] / sb2, 0.0);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(s.activations(i, 0), a_expected[i], 1e-8) << toString(form);
    Eigen::Vector2d lam = Eigen::Vector2d(0.0, -mg) + 1.0 * d[0] + 2.0 * d[2];
    for (int i = 0; i < 3; ++i) lam += a_expected[i] * C[i] * d[i];
    EXPECT_NEAR(s.multipliers(0, 0), lam.x(), 1e-6) << toString(form);
    EXPECT_NEAR(s.multipliers(1, 0), lam.y(), 1e-6) << toString(form);
    const MuscleForceSeries F = muscleForces(p, s);
    EXPECT_NEAR(F.tendon(0, 0), a_expected[0] * C[0] + 1.0, 1e-5);
    EXPECT_NEAR(F.passive_tendon(2, 0), 2.0, 0.0);
    EXPECT_LT(equationResiduals(p, s).lpNorm<Eigen::Infinity>(), 1e-9);
  }
}
