// The problem description of optim/ without the optimiser: inequality rows, activation
// steps, the synthetic problem's reference solution, the reduced formulation's algebra,
// the NLP's derivatives against central differences.
#include <gtest/gtest.h>

#include <cmath>

#include "optim/sharing_nlp.hpp"
#include "optim/sharing_problem.hpp"
#include "optim/sharing_results.hpp"
#include "tests/fixtures/synthetic_problem.hpp"

using namespace girdle;

TEST(OptimProblem, InequalityRowsSumRepeatedColumnsAndKeepTheirOrder) {
  FrameInequalities q;
  const std::vector<int> cols = {4, 1, 4};
  const std::vector<double> vals = {1.0, 2.0, 0.5};
  EXPECT_EQ(q.addRow(cols, vals, 3.0, InequalityKind::kUser, "a"), 0);
  EXPECT_EQ(q.addRow(std::vector<int>{0}, std::vector<double>{-1.0}, 0.0, InequalityKind::kUser, "b"), 1);
  ASSERT_EQ(q.rows(), 2);
  ASSERT_EQ(q.columns(0).size(), 2u);
  EXPECT_EQ(q.columns(0)[0], 1);
  EXPECT_EQ(q.columns(0)[1], 4);
  EXPECT_DOUBLE_EQ(q.values(0)[1], 1.5);
  EXPECT_EQ(q.label(1), "b");
  EXPECT_EQ(q.nonZeros(), 3);
  EXPECT_THROW(q.addRow(std::vector<int>{-1}, std::vector<double>{1.0}, 0.0, InequalityKind::kUser, "c"),
               SharingProblemError);
  EXPECT_THROW(q.addRow(std::vector<int>{1}, std::vector<double>{NAN}, 0.0, InequalityKind::kUser, "d"),
               SharingProblemError);
}

TEST(OptimProblem, ActivationStepsOfBothDiscretisations) {
  SharingMuscle mu;
  mu.activation_time_constant = 0.015;
  mu.deactivation_time_constant = 0.05;
  const ActivationStep e = activationStep(mu, 0.01, ActivationDiscretisation::kForwardEuler);
  EXPECT_DOUBLE_EQ(e.activation, 0.01 / 0.015);
  EXPECT_DOUBLE_EQ(e.deactivation, 0.2);
  const ActivationStep x = activationStep(mu, 0.01, ActivationDiscretisation::kExponential);
  EXPECT_NEAR(x.activation, 1.0 - std::exp(-0.01 / 0.015), 1e-15);
  EXPECT_NEAR(x.deactivation, 1.0 - std::exp(-0.2), 1e-15);
  // Exponential ≤ Euler (e^{-x} ≥ 1 − x), and they agree to first order for small Δt.
  EXPECT_LT(x.activation, e.activation);
  const ActivationStep small = activationStep(mu, 1e-5, ActivationDiscretisation::kExponential);
  const double dx = 1e-5 / 0.05;
  EXPECT_NEAR(small.deactivation, dx - dx * dx / 2, 1e-11);
  EXPECT_FALSE(
      SharingNlp::couplingRowNeeded(activationStep(mu, 0.05, ActivationDiscretisation::kForwardEuler).deactivation));
  EXPECT_TRUE(
      SharingNlp::couplingRowNeeded(activationStep(mu, 0.05, ActivationDiscretisation::kExponential).deactivation));
}

TEST(OptimProblem, SyntheticReferenceSolutionIsFeasible) {
  SyntheticSharingSpec spec;
  spec.frames = 5;
  const SyntheticSharingProblem sp = makeSyntheticSharingProblem(spec);
  const SharingProblem& p = sp.problem;
  validate(p);
  EXPECT_EQ(p.coordinateCount(), 42);
  EXPECT_EQ(p.multiplierCount(), 33);
  EXPECT_EQ(p.muscleCount(), 37);
  SharingSolution ref =
      startingPoint(sp.reference_activations, sp.reference_multipliers, Eigen::MatrixXd::Zero(0, p.frameCount()));
  ref.reserves.resize(0, p.frameCount());
  EXPECT_LT(equationResiduals(p, ref).lpNorm<Eigen::Infinity>(), 1e-9);
  for (const auto& frame : glenohumeralStates(p, ref)) {
    ASSERT_EQ(frame.size(), 1u);
    EXPECT_GT(frame[0].margin, 0.05);
  }
  for (const auto& frame : scapulothoracicCompressions(p, ref)) {
    ASSERT_EQ(frame.size(), 2u);
    EXPECT_GE(frame[0], 10.0);
    EXPECT_GE(frame[1], 10.0);
  }
  EXPECT_TRUE(reducedFormulationApplies(p, 0, p.frameCount()));
}

TEST(OptimProblem, ReducedFormulationRecoversTheMultipliersExactly) {
  SyntheticSharingSpec spec;
  spec.frames = 3;
  spec.reserves = true;
  const SyntheticSharingProblem sp = makeSyntheticSharingProblem(spec);
  const SharingProblem& p = sp.problem;
  const SharingNlp nlp(p, 0, 3, false, nullptr, SharingFormulation::kReduced);
  EXPECT_EQ(nlp.variablesPerFrame(), 37 + 42);
  EXPECT_EQ(nlp.equalityCount(), 3 * 9);
  // At the reference activations (u = 0) the reduced rows hold and λ is recovered.
  std::vector<double> x(nlp.variableCount(), 0.0);
  for (int t = 0; t < 3; ++t)
    nlp.setFrame(x, t, sp.reference_activations.col(t), Eigen::VectorXd(), Eigen::VectorXd::Zero(42));
  std::vector<double> g(nlp.constraintCount());
  nlp.constraints(x.data(), g.data());
  for (int row = 0; row < nlp.constraintCount(); ++row) {
    if (nlp.constraintLower()[row] == nlp.constraintUpper()[row]) {
      EXPECT_NEAR(g[row], nlp.constraintLower()[row], 1e-9 * (1.0 + std::abs(g[row]))) << row;
    } else {
      EXPECT_LE(g[row], nlp.constraintUpper()[row] + 1e-9) << row;
      EXPECT_GE(g[row], nlp.constraintLower()[row] - 1e-9) << row;
    }
  }
  Eigen::VectorXd a(37), lambda(33), u(42);
  for (int t = 0; t < 3; ++t) {
    nlp.recover(x.data(), t, a, lambda, u);
    EXPECT_LT((lambda - sp.reference_multipliers.col(t)).lpNorm<Eigen::Infinity>(),
              1e-8 * sp.reference_multipliers.lpNorm<Eigen::Infinity>());
  }
}

TEST(OptimProblem, NlpGradientAndHessianMatchCentralDifferences) {
  SyntheticSharingSpec spec;
  spec.frames = 3;
  spec.duration_s = 0.02;
  SyntheticSharingProblem sp = makeSyntheticSharingProblem(spec);
  SharingProblem& p = sp.problem;
  p.objective.kind = ObjectiveKind::kStressPower;
  p.objective.exponent = 3.0;
  p.coupling.smoothness_weight = 0.02;
  addCoordinateReserves(p, 2.0, 5.0, {3, 9});
  for (const SharingFormulation form : {SharingFormulation::kFull, SharingFormulation::kReduced}) {
    const SharingNlp nlp(p, 0, 3, true, nullptr, form);
    const int n = nlp.variableCount();
    std::vector<double> x = nlp.startingPoint(nullptr, nullptr, nullptr);
    for (int j = 0; j < n; ++j) x[j] += 0.01 * std::sin(1.0 + j);  // off the symmetric start
    std::vector<double> grad(n), H(nlp.hessianRows().size());
    nlp.gradient(x.data(), grad.data());
    nlp.hessian(x.data(), 1.0, H.data());
    Eigen::MatrixXd Hd = Eigen::MatrixXd::Zero(n, n);
    for (std::size_t e = 0; e < H.size(); ++e) {
      Hd(nlp.hessianRows()[e], nlp.hessianCols()[e]) += H[e];
      EXPECT_GE(nlp.hessianRows()[e], nlp.hessianCols()[e]);  // lower triangle
    }
    const double h = 1e-6;
    double worst_g = 0, worst_h = 0;
    for (int j = 0; j < n; ++j) {
      std::vector<double> xp = x, xm = x;
      xp[j] += h;
      xm[j] -= h;
      const double fd = (nlp.objective(xp.data()) - nlp.objective(xm.data())) / (2 * h);
      worst_g = std::max(worst_g, std::abs(fd - grad[j]) / (1.0 + std::abs(grad[j])));
      std::vector<double> gp(n), gm(n);
      nlp.gradient(xp.data(), gp.data());
      nlp.gradient(xm.data(), gm.data());
      for (int i = j; i < n; ++i) {
        const double hd = (gp[i] - gm[i]) / (2 * h);
        worst_h = std::max(worst_h, std::abs(hd - Hd(i, j)) / (1.0 + std::abs(Hd(i, j))));
      }
    }
    EXPECT_LT(worst_g, 1e-6) << toString(form);
    EXPECT_LT(worst_h, 1e-5) << toString(form);
    EXPECT_FALSE(nlp.hessianConstant());
    // Constraint values are J x with the declared entries.
    std::vector<double> g(nlp.constraintCount()), g2(nlp.constraintCount(), 0.0);
    nlp.constraints(x.data(), g.data());
    for (std::size_t e = 0; e < nlp.jacobianValues().size(); ++e)
      g2[nlp.jacobianRows()[e]] += nlp.jacobianValues()[e] * x[nlp.jacobianCols()[e]];
    for (int r = 0; r < nlp.constraintCount(); ++r) EXPECT_DOUBLE_EQ(g[r], g2[r]);
  }
}
