// Cost per frame of the constraint quantities of the Quental 2012 model: Φ, Φ_v, γ, and
// the projection of a perturbed pose. The baseline in the same run is a central-difference
// Φ_v (what one pays without analytic derivatives); report analytic/baseline ratios.
#include <benchmark/benchmark.h>

#include <random>

#include "io/builtin_models.hpp"
#include "multibody/assembly.hpp"
#include "multibody/kinematic_analysis.hpp"

using namespace girdle;

namespace {

struct Fixture {
  Model model = loadModel("quental2012");
  Workspace ws{model};
  Eigen::VectorXd q = model.referencePositions();
  Eigen::VectorXd v = Eigen::VectorXd::Zero(model.velocityCoordinateCount());
  Fixture() {
    std::mt19937 rng(1);
    std::normal_distribution<double> n(0.0, 1.0);
    for (int j = 0; j < v.size(); ++j) v[j] = n(rng);
    setPositions(model, ws, q);
    v = projectVelocities(model, ws, v, defaultKinematicWeights(model));
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void BM_SetPositions(benchmark::State& state) {
  Fixture& f = fixture();
  for (auto _ : state) {
    setPositions(f.model, f.ws, f.q);
    benchmark::DoNotOptimize(f.ws.frames.data());
  }
}

void BM_Residuals(benchmark::State& state) {
  Fixture& f = fixture();
  Eigen::VectorXd phi;
  for (auto _ : state) {
    setPositions(f.model, f.ws, f.q);
    constraintResiduals(f.model, f.ws, phi);
    benchmark::DoNotOptimize(phi.data());
  }
}

void BM_Jacobian(benchmark::State& state) {
  Fixture& f = fixture();
  for (auto _ : state) {
    setPositions(f.model, f.ws, f.q);
    constraintJacobian(f.model, f.ws);
    benchmark::DoNotOptimize(f.ws.jacobian.valuePtr());
  }
}

void BM_Gamma(benchmark::State& state) {
  Fixture& f = fixture();
  Eigen::VectorXd gamma;
  for (auto _ : state) {
    setPositions(f.model, f.ws, f.q);
    setVelocities(f.model, f.ws, f.v);
    constraintGamma(f.model, f.ws, gamma);
    benchmark::DoNotOptimize(gamma.data());
  }
}

void BM_ResidualsJacobianGamma(benchmark::State& state) {
  Fixture& f = fixture();
  Eigen::VectorXd phi, gamma;
  for (auto _ : state) {
    setPositions(f.model, f.ws, f.q);
    setVelocities(f.model, f.ws, f.v);
    constraintResiduals(f.model, f.ws, phi);
    constraintJacobian(f.model, f.ws);
    constraintGamma(f.model, f.ws, gamma);
    benchmark::DoNotOptimize(gamma.data());
  }
}

// Baseline: Φ_v by central differences along each velocity direction (2 × 42 residuals).
void BM_JacobianFiniteDifferenceBaseline(benchmark::State& state) {
  Fixture& f = fixture();
  const int n = f.model.velocityCoordinateCount();
  Eigen::MatrixXd J(f.model.velocityConstraintCount(), n);
  Eigen::VectorXd plus, minus, dv = Eigen::VectorXd::Zero(n);
  const double h = 1e-6;
  for (auto _ : state) {
    for (int j = 0; j < n; ++j) {
      dv.setZero();
      dv[j] = h;
      Eigen::VectorXd qp = f.q, qm = f.q;
      integratePositions(f.model, qp, dv);
      integratePositions(f.model, qm, -dv);
      setPositions(f.model, f.ws, qp);
      constraintResiduals(f.model, f.ws, plus);
      setPositions(f.model, f.ws, qm);
      constraintResiduals(f.model, f.ws, minus);
      J.col(j) = (plus - minus) / (2 * h);
    }
    benchmark::DoNotOptimize(J.data());
  }
}

void BM_ProjectPerturbedPose(benchmark::State& state) {
  Fixture& f = fixture();
  std::mt19937 rng(2);
  std::normal_distribution<double> n(0.0, 0.01);
  Eigen::VectorXd dv(f.model.velocityCoordinateCount());
  for (int j = 0; j < dv.size(); ++j) dv[j] = n(rng);
  Eigen::VectorXd q0 = f.q;
  integratePositions(f.model, q0, dv);
  const Eigen::VectorXd w = defaultKinematicWeights(f.model);
  for (auto _ : state) {
    ProjectionResult r = projectPositions(f.model, f.ws, q0, w);
    benchmark::DoNotOptimize(r.q.data());
  }
}

}  // namespace

BENCHMARK(BM_SetPositions);
BENCHMARK(BM_Residuals);
BENCHMARK(BM_Jacobian);
BENCHMARK(BM_Gamma);
BENCHMARK(BM_ResidualsJacobianGamma);
BENCHMARK(BM_JacobianFiniteDifferenceBaseline);
BENCHMARK(BM_ProjectPerturbedPose);
