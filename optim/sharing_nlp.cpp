#include "optim/sharing_nlp.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>

namespace girdle {

namespace {
constexpr double kInf = kUnbounded;
constexpr double kPowerFloor = 1e-10;  // |a| floor in the Hessian of |a|^p for 1 < p < 2

Eigen::MatrixXd denseTranspose(const Eigen::SparseMatrix<double>& s) { return Eigen::MatrixXd(s.transpose()); }

/// B = [C∘Q | S∘d] (n_v × (m + r)): Φ_vᵀ λ = e + B [a; u].
Eigen::MatrixXd actuatorMatrix(const SharingProblem& p, const SharingFrame& f) {
  const int nv = p.coordinateCount(), m = p.muscleCount(), r = p.reserveCount();
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(nv, m + r);
  for (int c = 0; c < f.unit_tension_force.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(f.unit_tension_force, c); it; ++it)
      B(it.row(), it.col()) += f.active_tendon_coefficient[it.col()] * it.value();
  for (int j = 0; j < r; ++j) {
    const ReserveActuator& ra = p.reserves[j];
    if (ra.coordinate >= 0) {
      B(ra.coordinate, m + j) += ra.strength;
    } else {
      for (Eigen::SparseMatrix<double>::InnerIterator it(f.reserve_directions, j); it; ++it)
        B(it.row(), m + j) += ra.strength * it.value();
    }
  }
  return B;
}
}  // namespace

const char* toString(SharingFormulation f) {
  switch (f) {
    case SharingFormulation::kAuto: return "auto";
    case SharingFormulation::kFull: return "full";
    case SharingFormulation::kReduced: return "reduced";
  }
  return "unknown";
}

bool reducedFormulationApplies(const SharingProblem& p, int first, int count, std::string* reason, double tol) {
  if (p.objective.multiplier_regularisation > 0.0) {
    if (reason) *reason = "a multiplier regularisation is set";
    return false;
  }
  const int k = p.multiplierCount();
  for (int t = first; t < first + count; ++t) {
    if (k == 0) continue;
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr;
    qr.setThreshold(tol);
    qr.compute(denseTranspose(p.frames[t].constraint_jacobian));
    if (qr.rank() < k) {
      if (reason)
        *reason = "frame " + std::to_string(t) + ": the constraint Jacobian has rank " + std::to_string(qr.rank()) +
                  " < " + std::to_string(k) + " (redundant constraints: the multipliers are not unique)";
      return false;
    }
  }
  return true;
}

SharingNlp::SharingNlp(const SharingProblem& p, int first, int count, bool activation_dynamics,
                       const Eigen::VectorXd* prev, SharingFormulation formulation, const CouplingMask* coupling_mask)
    : p_(p), formulation_(formulation), first_(first), count_(count) {
  if (formulation_ == SharingFormulation::kAuto)
    formulation_ =
        reducedFormulationApplies(p, first, count) ? SharingFormulation::kReduced : SharingFormulation::kFull;
  allocate();
  const EnergyCostWeights w = effectiveEnergyWeights(p);
  int row = 0;
  for (int s = 0; s < count_; ++s) {
    const SharingFrame& f = p.frames[first_ + s];
    setVariableBounds(s, activation_dynamics ? prev : nullptr);  // a⁻ bounds a_0 with activation dynamics only
    if (formulation_ == SharingFormulation::kFull)
      addFrameFull(s, f, row);
    else
      addFrameReduced(s, f, row);
    addMinMaxRows(s, row);
    setObjectiveTerms(s, w);
    setSmoothness(s, prev);
  }
  frame_rows_ = row;
  if (activation_dynamics) addCouplingRows(coupling_mask, row);
  setHessianPattern();
}

void SharingNlp::allocate() {
  const SharingObjective& obj = p_.objective;
  m_ = p_.muscleCount();
  k_ = p_.multiplierCount();
  kv_ = formulation_ == SharingFormulation::kFull ? k_ : 0;
  r_ = p_.reserveCount();
  nv_ = p_.coordinateCount();
  has_z_ = obj.kind == ObjectiveKind::kMinMaxActivation;
  nx_ = m_ + kv_ + r_ + (has_z_ ? 1 : 0);
  const int n = nx_ * count_;
  x_l_.assign(n, -kInf);
  x_u_.assign(n, kInf);
  quad_.assign(n, 0.0);
  lin_.assign(n, 0.0);
  pow_w_.assign(n, 0.0);
  frame_const_.assign(count_, 0.0);
  smooth_.assign(count_, 0.0);
  exponent_ = obj.exponent;
  has_power_ =
      (obj.kind == ObjectiveKind::kActivationPower || obj.kind == ObjectiveKind::kStressPower) && obj.exponent != 2.0;
  hessian_constant_ = !has_power_;
  if (obj.kind == ObjectiveKind::kStressPower) objective_scale_ = std::pow(obj.stress_reference_Pa, -obj.exponent);
  if (formulation_ == SharingFormulation::kReduced) {
    lambda0_.resize(count_);
    lambda1_.resize(count_);
  }
}

void SharingNlp::setVariableBounds(int s, const Eigen::VectorXd* prev) {
  const int t = first_ + s;
  const SharingFrame& f = p_.frames[t];
  const int o = s * nx_;
  for (int i = 0; i < m_; ++i) {
    double lo = p_.muscles[i].min_activation, hi = p_.muscles[i].max_activation;
    if (s == 0 && prev != nullptr && t > 0) {
      const ActivationStep st =
          activationStep(p_.muscles[i], f.time_s - p_.frames[t - 1].time_s, p_.coupling.discretisation);
      const double a0 = (*prev)[i];
      hi = std::min(hi, (1.0 - st.activation) * a0 + st.activation * p_.muscles[i].max_activation);
      lo = std::max(lo, (1.0 - st.deactivation) * a0 + st.deactivation * p_.muscles[i].min_activation);
      if (lo > hi) lo = hi = 0.5 * (lo + hi);  // only through rounding: a0 within its bounds gives lo ≤ a0 ≤ hi
    }
    x_l_[o + i] = lo;
    x_u_[o + i] = hi;
  }
  if (kv_ > 0)
    for (int j = 0; j < k_; ++j) {
      if (f.multiplier_lower.size() == k_) x_l_[o + m_ + j] = f.multiplier_lower[j];
      if (f.multiplier_upper.size() == k_) x_u_[o + m_ + j] = f.multiplier_upper[j];
    }
  for (int j = 0; j < r_; ++j) {
    x_l_[o + reserveOffset() + j] = reserveLower(p_, f, j);
    x_u_[o + reserveOffset() + j] = reserveUpper(p_, f, j);
  }
}

void SharingNlp::addMinMaxRows(int s, int& row) {
  if (!has_z_) return;
  const int o = s * nx_;
  for (int i = 0; i < m_; ++i) {
    addJac(row, o + i, 1.0);
    addJac(row, o + boundOffset(), -1.0);
    g_l_.push_back(-kInf);
    g_u_.push_back(0.0);
    ++row;
  }
}

void SharingNlp::setObjectiveTerms(int s, const EnergyCostWeights& w) {
  const SharingObjective& obj = p_.objective;
  const SharingFrame& f = p_.frames[first_ + s];
  const int o = s * nx_;
  const Eigen::VectorXd& K =
      f.active_fibre_coefficient.size() == m_ ? f.active_fibre_coefficient : f.active_tendon_coefficient;
  for (int i = 0; i < m_; ++i) {
    const SharingMuscle& mu = p_.muscles[i];
    switch (obj.kind) {
      case ObjectiveKind::kEnergy: {
        const QuadraticInActivation term = energyCostTerm(w, mu.volume, mu.pcsa, K[i], 0.0);
        quad_[o + i] = term.quadratic;
        lin_[o + i] = term.linear;
        frame_const_[s] += term.constant;
        break;
      }
      case ObjectiveKind::kActivationPower:
        if (has_power_)
          pow_w_[o + i] = 1.0;
        else
          quad_[o + i] = 1.0;
        break;
      case ObjectiveKind::kStressPower: {
        const double sk = K[i] / mu.pcsa;  // Pa per unit a
        if (has_power_)
          pow_w_[o + i] = std::pow(sk, obj.exponent);
        else
          quad_[o + i] = sk * sk;
        break;
      }
      case ObjectiveKind::kMinMaxActivation: quad_[o + i] = obj.minmax_regularisation; break;
    }
  }
  if (has_z_) lin_[o + boundOffset()] = 1.0;
  for (int j = 0; j < kv_; ++j) quad_[o + m_ + j] = obj.multiplier_regularisation;
  for (int j = 0; j < r_; ++j) {
    const ReserveActuator& ra = p_.reserves[j];
    if (ra.activation_like && obj.kind == ObjectiveKind::kActivationPower && has_power_)
      pow_w_[o + reserveOffset() + j] = ra.weight;
    else
      quad_[o + reserveOffset() + j] = ra.weight;
  }
}

void SharingNlp::setSmoothness(int s, const Eigen::VectorXd* prev) {
  const int t = first_ + s;
  const int o = s * nx_;
  const double ws = p_.coupling.smoothness_weight;
  if (ws > 0.0 && t > 0 && (s > 0 || prev != nullptr))
    smooth_[s] = ws / (p_.frames[t].time_s - p_.frames[t - 1].time_s);
  if (s == 0 && smooth_[0] > 0.0) {
    // w (a − a⁻)² = w a² − 2 w a⁻ a + w a⁻²: folded into the frame's own terms.
    for (int i = 0; i < m_; ++i) {
      const double a0 = (*prev)[i];
      quad_[o + i] += smooth_[0];
      lin_[o + i] += -2.0 * smooth_[0] * a0;
      frame_const_[0] += smooth_[0] * a0 * a0;
    }
    smooth_[0] = 0.0;
  }
}

void SharingNlp::addCouplingRows(const CouplingMask* mask, int& row) {
  coupling_row_of_.assign(CouplingMask::rowCount(m_, count_), -1);
  for (int s = 1; s < count_; ++s) {
    const int t = first_ + s;
    const double dt = p_.frames[t].time_s - p_.frames[t - 1].time_s;
    for (int i = 0; i < m_; ++i) {
      const ActivationStep st = activationStep(p_.muscles[i], dt, p_.coupling.discretisation);
      const int cur = s * nx_ + i, pre = (s - 1) * nx_ + i;
      const bool want_act = mask == nullptr || mask->includes(s, i, ActivationBound::kActivation);
      const bool want_deact = mask == nullptr || mask->includes(s, i, ActivationBound::kDeactivation);
      // Each row implies the simple bound on a_t it points at (a_{t−1} within its own bounds
      // gives a_t ≤ a_max, resp. a_t ≥ a_min), so that bound is left out: the feasible set is
      // the same, and a muscle resting at a_min no longer has two active constraints on one
      // variable (degenerate). Measured on the coupled 100 Hz abduction: 22 → 19 iterations,
      // same optimum. Not for a power objective, whose aᵖ needs a ≥ 0 at every iterate, nor
      // for a fixed activation (a disabled muscle).
      if (want_act && couplingRowNeeded(st.activation)) {
        coupling_row_of_[CouplingMask::position(m_, s, i, ActivationBound::kActivation)] = row;
        addJac(row, cur, 1.0);
        addJac(row, pre, -(1.0 - st.activation));
        g_l_.push_back(-kInf);
        g_u_.push_back(st.activation * p_.muscles[i].max_activation);
        ++row;
        ++coupling_row_count_;
        if (!has_power_ && x_l_[cur] < x_u_[cur]) x_u_[cur] = kInf;
      }
      if (want_deact && couplingRowNeeded(st.deactivation)) {
        coupling_row_of_[CouplingMask::position(m_, s, i, ActivationBound::kDeactivation)] = row;
        addJac(row, cur, 1.0);
        addJac(row, pre, -(1.0 - st.deactivation));
        g_l_.push_back(st.deactivation * p_.muscles[i].min_activation);
        g_u_.push_back(kInf);
        ++row;
        ++coupling_row_count_;
        if (!has_power_ && x_l_[cur] < x_u_[cur]) x_l_[cur] = -kInf;
      }
    }
  }
}

void SharingNlp::setHessianPattern() {
  // Lower triangle: diagonals of a, λ (if regularised), u; smoothness off-diagonals.
  hess_diag_index_.assign(variableCount(), -1);
  hess_off_index_.assign(static_cast<std::size_t>(count_) * m_, -1);
  for (int s = 0; s < count_; ++s) {
    const int o = s * nx_;
    for (int j = 0; j < nx_; ++j) {
      const bool is_a = j < m_;
      const bool is_lambda = j >= m_ && j < m_ + kv_;
      const bool is_u = j >= reserveOffset() && j < reserveOffset() + r_;
      if (is_a || is_u || (is_lambda && p_.objective.multiplier_regularisation > 0.0)) {
        hess_diag_index_[o + j] = static_cast<int>(hess_row_.size());
        hess_row_.push_back(o + j);
        hess_col_.push_back(o + j);
      }
    }
    if (s > 0 && smooth_[s] > 0.0)
      for (int i = 0; i < m_; ++i) {
        hess_off_index_[static_cast<std::size_t>(s) * m_ + i] = static_cast<int>(hess_row_.size());
        hess_row_.push_back(o + i);
        hess_col_.push_back(o - nx_ + i);
      }
  }
}

void SharingNlp::addFrameFull(int s, const SharingFrame& f, int& row) {
  const int o = s * nx_;
  // Equations of motion: Φ_vᵀ λ − Σ a_i C_i Q_i − Σ u_j S_j d_j = e.
  const Eigen::VectorXd e = equationRightHandSide(f);
  for (int c = 0; c < nv_; ++c) {
    g_l_.push_back(e[c]);
    g_u_.push_back(e[c]);
  }
  for (int c = 0; c < f.constraint_jacobian.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(f.constraint_jacobian, c); it; ++it)
      addJac(row + static_cast<int>(it.col()), o + m_ + static_cast<int>(it.row()), it.value());
  for (int c = 0; c < f.unit_tension_force.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(f.unit_tension_force, c); it; ++it)
      addJac(row + static_cast<int>(it.row()), o + static_cast<int>(it.col()),
             -f.active_tendon_coefficient[it.col()] * it.value());
  for (int j = 0; j < r_; ++j) {
    const ReserveActuator& ra = p_.reserves[j];
    if (ra.coordinate >= 0) {
      addJac(row + ra.coordinate, o + reserveOffset() + j, -ra.strength);
    } else {
      for (Eigen::SparseMatrix<double>::InnerIterator it(f.reserve_directions, j); it; ++it)
        addJac(row + static_cast<int>(it.row()), o + reserveOffset() + j, -ra.strength * it.value());
    }
  }
  row += nv_;
  equality_count_ += nv_;

  // Frame inequality rows on [a; λ]: column c maps to o + c.
  for (int q = 0; q < f.inequalities.rows(); ++q) {
    const auto cols = f.inequalities.columns(q);
    const auto vals = f.inequalities.values(q);
    for (std::size_t j = 0; j < cols.size(); ++j) addJac(row, o + cols[j], vals[j]);
    g_l_.push_back(-kInf);
    g_u_.push_back(f.inequalities.upper(q));
    ++row;
  }
}

void SharingNlp::addFrameReduced(int s, const SharingFrame& f, int& row) {
  const int o = s * nx_;
  const int nx_ar = m_ + r_;  // [a; u]
  auto column = [&](int j) { return j < m_ ? o + j : o + reserveOffset() + (j - m_); };
  auto addDenseRow = [&](const Eigen::Ref<const Eigen::RowVectorXd>& coeffs, double lo, double hi) {
    for (int j = 0; j < nx_ar; ++j)
      if (coeffs[j] != 0.0) addJac(row, column(j), coeffs[j]);
    g_l_.push_back(lo);
    g_u_.push_back(hi);
    ++row;
  };
  const Eigen::VectorXd e = equationRightHandSide(f);
  const Eigen::MatrixXd B = actuatorMatrix(p_, f);
  Eigen::VectorXd& L0 = lambda0_[s];
  Eigen::MatrixXd& L1 = lambda1_[s];
  if (k_ == 0) {
    L0.resize(0);
    L1.resize(0, nx_ar);
    for (int c = 0; c < nv_; ++c) addDenseRow(B.row(c), -e[c], -e[c]);
    equality_count_ += nv_;
  } else {
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr;
    qr.setThreshold(1e-10);
    qr.compute(denseTranspose(f.constraint_jacobian));
    if (qr.rank() < k_)
      throw SharingProblemError("sharing problem, frame " + std::to_string(first_ + s) +
                                ": reduced formulation needs a full-rank constraint Jacobian (rank " +
                                std::to_string(qr.rank()) + " < " + std::to_string(k_) + ")");
    const Eigen::MatrixXd Q = qr.householderQ();
    const auto Q1 = Q.leftCols(k_);
    const auto Q2 = Q.rightCols(nv_ - k_);
    Eigen::MatrixXd W(k_, 1 + nx_ar);
    W.col(0) = Q1.transpose() * e;
    W.rightCols(nx_ar) = Q1.transpose() * B;
    const Eigen::MatrixXd Y = qr.matrixQR().topLeftCorner(k_, k_).triangularView<Eigen::Upper>().solve(W);
    const Eigen::MatrixXd PY = qr.colsPermutation() * Y;
    L0 = PY.col(0);
    L1 = PY.rightCols(nx_ar);
    // Free degrees of freedom: Q2ᵀ B x = −Q2ᵀ e.
    const Eigen::MatrixXd E = Q2.transpose() * B;
    const Eigen::VectorXd rhs = -(Q2.transpose() * e);
    for (int c = 0; c < nv_ - k_; ++c) addDenseRow(E.row(c), rhs[c], rhs[c]);
    equality_count_ += nv_ - k_;
  }
  // Inequality rows on [a; λ] → rows on [a; u].
  Eigen::RowVectorXd coeffs(nx_ar);
  for (int q = 0; q < f.inequalities.rows(); ++q) {
    coeffs.setZero();
    double shift = 0.0;
    const auto cols = f.inequalities.columns(q);
    const auto vals = f.inequalities.values(q);
    for (std::size_t j = 0; j < cols.size(); ++j) {
      if (cols[j] < m_) {
        coeffs[cols[j]] += vals[j];
      } else {
        const int l = cols[j] - m_;
        coeffs += vals[j] * L1.row(l);
        shift += vals[j] * L0[l];
      }
    }
    addDenseRow(coeffs, -kInf, f.inequalities.upper(q) - shift);
  }
  // Multiplier bounds → rows Λ1 x ∈ [l − Λ0, u − Λ0].
  for (int j = 0; j < k_; ++j) {
    const double lo = f.multiplier_lower.size() == k_ ? f.multiplier_lower[j] : -kInf;
    const double hi = f.multiplier_upper.size() == k_ ? f.multiplier_upper[j] : kInf;
    if (lo == -kInf && hi == kInf) continue;
    addDenseRow(L1.row(j), lo - L0[j], hi - L0[j]);
  }
}

double SharingNlp::frameObjective(const double* x, int s) const {
  const int o = s * nx_;
  double f = frame_const_[s];
  for (int j = 0; j < nx_; ++j) {
    const double v = x[o + j];
    f += (quad_[o + j] * v + lin_[o + j]) * v;
    if (has_power_ && pow_w_[o + j] != 0.0) f += pow_w_[o + j] * std::pow(std::abs(v), exponent_);
  }
  if (s > 0 && smooth_[s] > 0.0)
    for (int i = 0; i < m_; ++i) {
      const double d = x[o + i] - x[o - nx_ + i];
      f += smooth_[s] * d * d;
    }
  return f;
}

bool SharingNlp::diagonalPositivePrimalBlock() const {
  for (std::size_t k = 0; k < hess_row_.size(); ++k)
    if (hess_row_[k] != hess_col_[k]) return false;
  for (int j = 0; j < variableCount(); ++j) {
    const bool curved = quad_[j] > 0.0 || (has_power_ && pow_w_[j] > 0.0);
    const bool bounded = x_l_[j] > -kInf || x_u_[j] < kInf;
    if (!curved && !bounded) return false;
  }
  return true;
}

double SharingNlp::objective(const double* x) const {
  double f = 0.0;
  for (int s = 0; s < count_; ++s) f += frameObjective(x, s);
  return objective_scale_ * f;
}

void SharingNlp::gradient(const double* x, double* g) const {
  const int n = variableCount();
  for (int j = 0; j < n; ++j) {
    g[j] = 2.0 * quad_[j] * x[j] + lin_[j];
    if (has_power_ && pow_w_[j] != 0.0) {
      const double v = x[j];
      const double sgn = v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0);
      g[j] += pow_w_[j] * exponent_ * std::pow(std::abs(v), exponent_ - 1.0) * sgn;
    }
  }
  for (int s = 1; s < count_; ++s) {
    if (smooth_[s] <= 0.0) continue;
    const int o = s * nx_;
    for (int i = 0; i < m_; ++i) {
      const double d = 2.0 * smooth_[s] * (x[o + i] - x[o - nx_ + i]);
      g[o + i] += d;
      g[o - nx_ + i] -= d;
    }
  }
  if (objective_scale_ != 1.0)
    for (int j = 0; j < n; ++j) g[j] *= objective_scale_;
}

void SharingNlp::constraints(const double* x, double* g) const {
  std::fill(g, g + constraintCount(), 0.0);
  const std::size_t nz = jac_val_.size();
  for (std::size_t e = 0; e < nz; ++e) g[jac_row_[e]] += jac_val_[e] * x[jac_col_[e]];
}

void SharingNlp::hessian(const double* x, double obj_factor, double* values) const {
  obj_factor *= objective_scale_;
  std::fill(values, values + hess_row_.size(), 0.0);
  const int n = variableCount();
  for (int j = 0; j < n; ++j) {
    const int h = hess_diag_index_[j];
    if (h < 0) continue;
    double v = 2.0 * quad_[j];
    if (has_power_ && pow_w_[j] != 0.0) {
      const double av = std::max(std::abs(x[j]), kPowerFloor);
      v += pow_w_[j] * exponent_ * (exponent_ - 1.0) * std::pow(av, exponent_ - 2.0);
    }
    values[h] = obj_factor * v;
  }
  for (int s = 1; s < count_; ++s) {
    if (smooth_[s] <= 0.0) continue;
    const int o = s * nx_;
    const double w2 = 2.0 * smooth_[s] * obj_factor;
    for (int i = 0; i < m_; ++i) {
      values[hess_diag_index_[o + i]] += w2;
      values[hess_diag_index_[o - nx_ + i]] += w2;
      values[hess_off_index_[static_cast<std::size_t>(s) * m_ + i]] = -w2;
    }
  }
}

void SharingNlp::recover(const double* x, int s, Eigen::Ref<Eigen::VectorXd> a, Eigen::Ref<Eigen::VectorXd> lambda,
                         Eigen::Ref<Eigen::VectorXd> u) const {
  const int o = s * nx_;
  for (int i = 0; i < m_; ++i) a[i] = x[o + i];
  for (int j = 0; j < r_; ++j) u[j] = x[o + reserveOffset() + j];
  if (formulation_ == SharingFormulation::kFull) {
    for (int j = 0; j < k_; ++j) lambda[j] = x[o + m_ + j];
  } else if (k_ > 0) {
    Eigen::VectorXd au(m_ + r_);
    au << a, u;
    lambda = lambda0_[s] + lambda1_[s] * au;
  }
}

void SharingNlp::setFrame(std::vector<double>& x, int s, const Eigen::Ref<const Eigen::VectorXd>& a,
                          const Eigen::Ref<const Eigen::VectorXd>& lambda,
                          const Eigen::Ref<const Eigen::VectorXd>& u) const {
  const int o = s * nx_;
  double amax = 0.0;
  for (int i = 0; i < m_; ++i) {
    x[o + i] = std::clamp(a[i], x_l_[o + i], x_u_[o + i]);
    amax = std::max(amax, x[o + i]);
  }
  if (kv_ > 0 && lambda.size() == k_)
    for (int j = 0; j < k_; ++j) x[o + m_ + j] = std::clamp(lambda[j], x_l_[o + m_ + j], x_u_[o + m_ + j]);
  if (u.size() == r_)
    for (int j = 0; j < r_; ++j) {
      const int c = o + reserveOffset() + j;
      x[c] = std::clamp(u[j], x_l_[c], x_u_[c]);
    }
  if (has_z_) x[o + boundOffset()] = amax;
}

std::vector<double> SharingNlp::startingPoint(const Eigen::MatrixXd* A, const Eigen::MatrixXd* L,
                                              const Eigen::MatrixXd* U) const {
  std::vector<double> x(variableCount(), 0.0);
  const int nframes = p_.frameCount();
  Eigen::VectorXd a(m_), lam = Eigen::VectorXd::Zero(k_), u = Eigen::VectorXd::Zero(r_);
  for (int s = 0; s < count_; ++s) {
    const int t = first_ + s;
    for (int i = 0; i < m_; ++i) {
      const SharingMuscle& mu = p_.muscles[i];
      a[i] = (A && A->rows() == m_ && A->cols() == nframes)
                 ? (*A)(i, t)
                 : mu.min_activation + 0.05 * (mu.max_activation - mu.min_activation);
    }
    lam.setZero();
    if (L && L->rows() == k_ && L->cols() == nframes) lam = L->col(t);
    u.setZero();
    if (U && U->rows() == r_ && U->cols() == nframes) u = U->col(t);
    setFrame(x, s, a, lam, u);
  }
  return x;
}

}  // namespace girdle
