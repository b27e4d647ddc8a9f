// SchurKktSolver against dense linear algebra: solutions, inertia, singular and unsuitable
// matrices, duplicate triplets and a change of the primal/dual split between factorisations.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <random>

#include "optim/schur_kkt_solver.hpp"

using girdle::SchurKktSolver;

namespace {

/// A KKT matrix [H Aᵀ; A −D] with H diagonal > 0, as triplets in shuffled order, each
/// off-diagonal value split over two triplets (one per triangle) and the diagonal in two.
struct Kkt {
  int n = 0;
  std::vector<int> rows, cols;
  std::vector<double> values;
  Eigen::MatrixXd dense;

  void add(int r, int c, double v) {
    rows.push_back(r);
    cols.push_back(c);
    values.push_back(v);
    dense(r, c) += v;
    if (r != c) dense(c, r) += v;
  }
};

Kkt randomKkt(int np, int nd, std::uint32_t seed, double dual_diagonal = 0.0) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0), sym(-1.0, 1.0);
  Kkt k;
  k.n = np + nd;
  k.dense = Eigen::MatrixXd::Zero(k.n, k.n);
  // Duals interleaved with primals, as a general solver would see them.
  std::vector<int> index(k.n);
  for (int i = 0; i < k.n; ++i) index[i] = i;
  std::shuffle(index.begin(), index.end(), rng);
  const auto primal = [&](int p) { return index[p]; };
  const auto dual = [&](int d) { return index[np + d]; };
  for (int p = 0; p < np; ++p) {
    const double h = std::pow(10.0, 4.0 * unit(rng) - 2.0);  // 1e-2 … 1e2
    k.add(primal(p), primal(p), 0.25 * h);
    k.add(primal(p), primal(p), 0.75 * h);
  }
  for (int d = 0; d < nd; ++d) {
    k.add(dual(d), dual(d), -dual_diagonal);
    for (int p = 0; p < np; ++p) {
      if (p != d && unit(rng) > 0.3) continue;  // p == d keeps A of full row rank
      const double v = sym(rng) + (p == d ? 2.0 : 0.0);
      k.add(dual(d), primal(p), 0.5 * v);
      k.add(primal(p), dual(d), 0.5 * v);
    }
  }
  return k;
}

int negativeEigenvalues(const Eigen::MatrixXd& K) {
  const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(K).eigenvalues();
  return static_cast<int>((ev.array() < 0.0).count());
}

}  // namespace

TEST(SchurKktSolver, SolvesLikeADenseSolverAndGivesTheInertia) {
  for (const double dual_diagonal : {0.0, 1e-3}) {
    const Kkt k = randomKkt(30, 12, 5, dual_diagonal);
    SchurKktSolver s(k.n, k.rows, k.cols);
    ASSERT_EQ(s.factorize(k.values), SchurKktSolver::Status::kOk) << s.reason();
    EXPECT_EQ(s.primalCount(), 30);
    EXPECT_EQ(s.dualCount(), 12);
    EXPECT_EQ(s.negativeEigenvalues(), negativeEigenvalues(k.dense));
    std::mt19937 rng(3);
    std::normal_distribution<double> g;
    Eigen::VectorXd b(k.n);
    for (int i = 0; i < k.n; ++i) b[i] = g(rng);
    Eigen::VectorXd x = b;
    s.solve({x.data(), static_cast<std::size_t>(k.n)});
    const Eigen::VectorXd reference = k.dense.fullPivLu().solve(b);
    EXPECT_LT((x - reference).lpNorm<Eigen::Infinity>(), 1e-10 * reference.lpNorm<Eigen::Infinity>());
    EXPECT_LT((k.dense * x - b).lpNorm<Eigen::Infinity>(), 1e-10 * b.lpNorm<Eigen::Infinity>());
  }
}

TEST(SchurKktSolver, RefactorisesNewValuesOnTheSamePattern) {
  Kkt k = randomKkt(20, 8, 9);
  SchurKktSolver s(k.n, k.rows, k.cols);
  ASSERT_EQ(s.factorize(k.values), SchurKktSolver::Status::kOk);
  // Scale the primal diagonal (a new barrier term): same split, new numbers.
  for (std::size_t t = 0; t < k.values.size(); ++t)
    if (k.rows[t] == k.cols[t] && k.values[t] > 0.0) {
      k.dense(k.rows[t], k.rows[t]) += 9.0 * k.values[t];
      k.values[t] *= 10.0;
    }
  ASSERT_EQ(s.factorize(k.values), SchurKktSolver::Status::kOk);
  Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(k.n, -1.0, 2.0), x = b;
  s.solve({x.data(), static_cast<std::size_t>(k.n)});
  EXPECT_LT((k.dense * x - b).lpNorm<Eigen::Infinity>(), 1e-10);
}

TEST(SchurKktSolver, DependentConstraintRowsAreSingularUntilRegularised) {
  // Two duals with the same row of A: S = A H⁻¹ Aᵀ is singular when D = 0.
  const std::vector<int> rows{0, 1, 2, 2, 3, 3, 2, 3}, cols{0, 1, 0, 1, 0, 1, 2, 3};
  std::vector<double> values{1.0, 2.0, 1.0, -1.0, 1.0, -1.0, 0.0, 0.0};
  SchurKktSolver s(4, rows, cols);
  EXPECT_EQ(s.factorize(values), SchurKktSolver::Status::kSingular);
  values[6] = values[7] = -1e-8;  // Ipopt's δ_c
  EXPECT_EQ(s.factorize(values), SchurKktSolver::Status::kOk);
  EXPECT_EQ(s.negativeEigenvalues(), 2);
  // Rows equal to rounding (1e-15 apart) are dependent too, though the Cholesky runs through.
  values[6] = values[7] = 0.0;
  values[5] = -1.0 + 1e-15;
  EXPECT_EQ(s.factorize(values), SchurKktSolver::Status::kSingular);
}

TEST(SchurKktSolver, SaysNotApplicableForACoupledPrimalBlockOrAFreeVariable) {
  // Entry (0, 1) joins two primal indices (a smoothness term).
  const std::vector<int> rows{0, 1, 1, 2, 2}, cols{0, 1, 0, 0, 1};
  const std::vector<double> values{1.0, 1.0, 0.5, 1.0, 1.0};
  SchurKktSolver s(3, rows, cols);
  EXPECT_EQ(s.factorize(values), SchurKktSolver::Status::kNotApplicable);
  EXPECT_NE(s.reason().find("two primal"), std::string::npos) << s.reason();

  // Index 1 has no curvature (diagonal 0): it looks like a dual joined to dual 2. Once it has
  // curvature (Ipopt's δ_w) the split changes and the matrix is factorised.
  const std::vector<int> r2{0, 1, 2, 2, 2}, c2{0, 1, 0, 1, 2};
  std::vector<double> v2{1.0, 0.0, 1.0, 1.0, 0.0};
  SchurKktSolver t(3, r2, c2);
  EXPECT_EQ(t.factorize(v2), SchurKktSolver::Status::kNotApplicable);
  EXPECT_NE(t.reason().find("two dual"), std::string::npos) << t.reason();
  v2[1] = 1e-4;
  ASSERT_EQ(t.factorize(v2), SchurKktSolver::Status::kOk);
  EXPECT_EQ(t.primalCount(), 2);
  Eigen::Matrix3d K;
  K << 1, 0, 1, 0, 1e-4, 1, 1, 1, 0;
  Eigen::Vector3d b(1.0, 2.0, 3.0), x = b;
  t.solve({x.data(), 3});
  EXPECT_LT((K * x - b).norm(), 1e-10);
}

TEST(SchurKktSolver, BlockTridiagonalPatternGetsANarrowBand) {
  // Frames of 3 primals and 1 dual, each dual also touching the next frame's first primal:
  // the Schur complement is tridiagonal, so the half-bandwidth is 1.
  const int frames = 50;
  std::vector<int> rows, cols;
  std::vector<double> values;
  const int np = 3 * frames;
  for (int p = 0; p < np; ++p) rows.push_back(p), cols.push_back(p), values.push_back(1.0);
  for (int f = 0; f < frames; ++f) {
    const int d = np + f;
    rows.push_back(d), cols.push_back(d), values.push_back(0.0);
    for (int j = 0; j < 3; ++j) rows.push_back(d), cols.push_back(3 * f + j), values.push_back(1.0 + j);
    if (f + 1 < frames) rows.push_back(d), cols.push_back(3 * f + 3), values.push_back(0.5);
  }
  SchurKktSolver s(np + frames, rows, cols);
  ASSERT_EQ(s.factorize(values), SchurKktSolver::Status::kOk);
  EXPECT_EQ(s.bandwidth(), 1);
}

TEST(SchurKktSolver, RejectsAnEntryOutOfRange) {
  const std::vector<int> rows{0, 5}, cols{0, 0};
  EXPECT_THROW(SchurKktSolver(3, rows, cols), std::invalid_argument);
}
