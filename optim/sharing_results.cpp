#include "optim/sharing_results.hpp"

#include <algorithm>
#include <cmath>

#include "optim/sharing_nlp.hpp"

namespace girdle {

MuscleForceSeries muscleForces(const SharingProblem& p, const SharingSolution& s) {
  const int m = p.muscleCount(), n = p.frameCount();
  MuscleForceSeries out;
  out.active_tendon.resize(m, n);
  out.passive_tendon.resize(m, n);
  out.contractile.resize(m, n);
  for (int t = 0; t < n; ++t) {
    const SharingFrame& f = p.frames[t];
    const Eigen::VectorXd& K =
        f.active_fibre_coefficient.size() == m ? f.active_fibre_coefficient : f.active_tendon_coefficient;
    out.active_tendon.col(t) = s.activations.col(t).cwiseProduct(f.active_tendon_coefficient);
    out.passive_tendon.col(t) = f.passive_tendon_force;
    out.contractile.col(t) = s.activations.col(t).cwiseProduct(K);
  }
  out.tendon = out.active_tendon + out.passive_tendon;
  return out;
}

Eigen::MatrixXd equationResiduals(const SharingProblem& p, const SharingSolution& s) {
  Eigen::MatrixXd out(p.coordinateCount(), p.frameCount());
  for (int t = 0; t < p.frameCount(); ++t)
    out.col(t) = equationResidual(p, t, s.activations.col(t), s.multipliers.col(t), s.reserves.col(t));
  return out;
}

Eigen::MatrixXd reserveForces(const SharingProblem& p, const SharingSolution& s) {
  Eigen::MatrixXd out(p.reserveCount(), p.frameCount());
  for (int j = 0; j < p.reserveCount(); ++j) out.row(j) = p.reserves[j].strength * s.reserves.row(j);
  return out;
}

std::vector<std::vector<GlenohumeralState>> glenohumeralStates(const SharingProblem& p, const SharingSolution& s) {
  std::vector<std::vector<GlenohumeralState>> out(p.frameCount());
  for (int t = 0; t < p.frameCount(); ++t)
    for (const GlenohumeralStabilitySpec& spec : p.frames[t].glenohumeral)
      out[t].push_back(glenohumeralState(spec, s.multipliers.col(t)));
  return out;
}

std::vector<std::vector<double>> scapulothoracicCompressions(const SharingProblem& p, const SharingSolution& s) {
  std::vector<std::vector<double>> out(p.frameCount());
  for (int t = 0; t < p.frameCount(); ++t)
    for (const ScapulothoracicContactSpec& spec : p.frames[t].scapulothoracic)
      out[t].push_back(scapulothoracicCompression(spec, s.multipliers(spec.multiplier_row, t)));
  return out;
}

double frameObjective(const SharingProblem& p, const SharingSolution& s, int t) {
  Eigen::VectorXd prev;
  const bool has_prev = t > 0 && p.coupling.smoothness_weight > 0.0;
  if (has_prev) prev = s.activations.col(t - 1);
  const SharingNlp nlp(p, t, 1, false, has_prev ? &prev : nullptr);
  std::vector<double> x(nlp.variableCount(), 0.0);
  const int m = p.muscleCount(), k = p.multiplierCount(), r = p.reserveCount();
  for (int i = 0; i < m; ++i) x[nlp.activationOffset() + i] = s.activations(i, t);
  for (int j = 0; j < k; ++j) x[nlp.multiplierOffset() + j] = s.multipliers(j, t);
  for (int j = 0; j < r; ++j) x[nlp.reserveOffset() + j] = s.reserves(j, t);
  if (nlp.hasBoundVariable())
    x[nlp.boundOffset()] = s.minmax_bound.size() ? s.minmax_bound[t] : s.activations.col(t).maxCoeff();
  return nlp.frameObjective(x.data(), 0);
}

SharingSummary summarise(const SharingProblem& p, const SharingSolution& s) {
  SharingSummary out;
  const Eigen::MatrixXd res = equationResiduals(p, s);
  out.max_equation_residual = res.size() ? res.lpNorm<Eigen::Infinity>() : 0.0;
  for (const auto& frame : glenohumeralStates(p, s))
    for (const GlenohumeralState& g : frame) {
      out.min_gh_stability_margin = std::min(out.min_gh_stability_margin, g.margin);
      out.max_gh_utilisation = std::max(out.max_gh_utilisation, g.utilisation);
    }
  for (const auto& frame : scapulothoracicCompressions(p, s))
    for (double c : frame) out.min_st_compression_N = std::min(out.min_st_compression_N, c);
  out.max_reserve = s.reserves.size() ? s.reserves.lpNorm<Eigen::Infinity>() : 0.0;
  const MuscleForceSeries f = muscleForces(p, s);
  out.peak_tendon_force_N =
      f.tendon.size() ? Eigen::VectorXd(f.tendon.rowwise().maxCoeff()) : Eigen::VectorXd::Zero(p.muscleCount());
  return out;
}

}  // namespace girdle
