#include "optim/sharing_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <numeric>

#include "optim/ipopt_adapter.hpp"
#include "optim/sharing_nlp.hpp"

namespace girdle {

const char* toString(SolveStatus s) {
  switch (s) {
    case SolveStatus::kOptimal: return "optimal";
    case SolveStatus::kAcceptable: return "acceptable";
    case SolveStatus::kInfeasible: return "infeasible";
    case SolveStatus::kIterationLimit: return "iteration_limit";
    case SolveStatus::kTimeLimit: return "time_limit";
    case SolveStatus::kFailed: return "failed";
    case SolveStatus::kNotSolved: return "not_solved";
  }
  return "unknown";
}

const char* toString(ReserveRefinement r) {
  switch (r) {
    case ReserveRefinement::kNotNeeded: return "not_needed";
    case ReserveRefinement::kAdopted: return "adopted";
    case ReserveRefinement::kRejected: return "rejected";
  }
  return "unknown";
}

const char* toString(SharingMode m) { return m == SharingMode::kGlobal ? "global" : "per-frame"; }

bool SharingSolution::success() const {
  if (status != SolveStatus::kOptimal || frames.empty()) return false;
  return std::all_of(frames.begin(), frames.end(),
                     [](const FrameResult& f) { return f.status == SolveStatus::kOptimal && f.within_tolerance; });
}

int SharingSolution::iterations() const {
  return std::accumulate(solves.begin(), solves.end(), 0, [](int s, const SolveReport& r) { return s + r.iterations; });
}

double SharingSolution::seconds() const {
  return std::accumulate(solves.begin(), solves.end(), 0.0,
                         [](double s, const SolveReport& r) { return s + r.seconds; });
}

double SharingSolution::cpuSeconds() const {
  return std::accumulate(solves.begin(), solves.end(), 0.0,
                         [](double s, const SolveReport& r) { return s + r.cpu_seconds; });
}

SharingSolution startingPoint(const Eigen::MatrixXd& a, const Eigen::MatrixXd& l, const Eigen::MatrixXd& u) {
  SharingSolution s;
  s.activations = a;
  s.multipliers = l;
  s.reserves = u;
  return s;
}

namespace {

int severity(SolveStatus s) {
  switch (s) {
    case SolveStatus::kOptimal: return 0;
    case SolveStatus::kAcceptable: return 1;
    case SolveStatus::kIterationLimit: return 2;
    case SolveStatus::kTimeLimit: return 3;
    case SolveStatus::kInfeasible: return 4;
    case SolveStatus::kFailed: return 5;
    case SolveStatus::kNotSolved: return 6;
  }
  return 6;
}

bool usable(SolveStatus s) { return s == SolveStatus::kOptimal || s == SolveStatus::kAcceptable; }

/// Our own check of frame t of the solution, and the diagnostics of a bad frame.
void checkFrame(const SharingProblem& p, const SharingSolution& sol, int t, bool dyn, const SolverOptions& opt,
                FrameResult& fr) {
  const SharingFrame& f = p.frames[t];
  const int m = p.muscleCount(), k = p.multiplierCount(), r = p.reserveCount();
  const Eigen::VectorXd a = sol.activations.col(t), lam = sol.multipliers.col(t), u = sol.reserves.col(t);
  const Eigen::VectorXd res = equationResidual(p, t, a, lam, u);
  fr.max_equation_residual = res.size() ? res.lpNorm<Eigen::Infinity>() : 0.0;

  Eigen::VectorXd x(m + k);
  x << a, lam;
  std::vector<int> bad_rows;
  fr.max_inequality_violation = 0.0;
  for (int q = 0; q < f.inequalities.rows(); ++q) {
    const auto cols = f.inequalities.columns(q);
    const auto vals = f.inequalities.values(q);
    double v = -f.inequalities.upper(q);
    for (std::size_t j = 0; j < cols.size(); ++j) v += vals[j] * x[cols[j]];
    fr.max_inequality_violation = std::max(fr.max_inequality_violation, v);
    if (v > opt.feasibility_tolerance) bad_rows.push_back(q);
  }
  double bv = 0.0;
  for (int i = 0; i < m; ++i)
    bv = std::max({bv, p.muscles[i].min_activation - a[i], a[i] - p.muscles[i].max_activation});
  for (int j = 0; j < k; ++j) {
    if (f.multiplier_lower.size() == k) bv = std::max(bv, f.multiplier_lower[j] - lam[j]);
    if (f.multiplier_upper.size() == k) bv = std::max(bv, lam[j] - f.multiplier_upper[j]);
  }
  for (int j = 0; j < r; ++j) bv = std::max({bv, reserveLower(p, f, j) - u[j], u[j] - reserveUpper(p, f, j)});
  fr.max_bound_violation = bv;

  std::vector<int> bad_coupling;
  fr.max_coupling_violation = 0.0;
  if (dyn && t > 0) {
    const double dt = f.time_s - p.frames[t - 1].time_s;
    for (int i = 0; i < m; ++i) {
      const ActivationStep st = activationStep(p.muscles[i], dt, p.coupling.discretisation);
      const double a0 = sol.activations(i, t - 1);
      const double up = (1.0 - st.activation) * a0 + st.activation * p.muscles[i].max_activation;
      const double lo = (1.0 - st.deactivation) * a0 + st.deactivation * p.muscles[i].min_activation;
      const double v = std::max(a[i] - up, lo - a[i]);
      fr.max_coupling_violation = std::max(fr.max_coupling_violation, v);
      if (v > opt.feasibility_tolerance) bad_coupling.push_back(i);
    }
  }
  fr.max_reserve = r ? u.lpNorm<Eigen::Infinity>() : 0.0;
  fr.within_tolerance =
      fr.max_equation_residual <= opt.residual_tolerance && fr.max_inequality_violation <= opt.feasibility_tolerance &&
      fr.max_bound_violation <= opt.feasibility_tolerance && fr.max_coupling_violation <= opt.feasibility_tolerance;

  fr.diagnostics = {};
  if (fr.status == SolveStatus::kOptimal && fr.within_tolerance) return;
  FrameDiagnostics& d = fr.diagnostics;
  std::vector<int> order(res.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int i, int j) { return std::abs(res[i]) > std::abs(res[j]); });
  for (int idx : order) {
    if (static_cast<int>(d.largest_residuals.size()) >= opt.diagnostic_rows) break;
    if (std::abs(res[idx]) <= opt.residual_tolerance) break;
    ResidualRow rr;
    rr.row = idx;
    rr.label = coordinateLabel(p, idx);
    rr.residual = res[idx];
    d.largest_residuals.push_back(rr);
  }
  for (int i = 0; i < m; ++i) {
    if (a[i] <= p.muscles[i].min_activation + 1e-6) d.muscles_at_lower.push_back(i);
    if (a[i] >= p.muscles[i].max_activation - 1e-6) d.muscles_at_upper.push_back(i);
  }
  d.violated_inequalities = std::move(bad_rows);
  d.violated_coupling = std::move(bad_coupling);
  for (int j = 0; j < r; ++j)
    if (std::abs(u[j]) > 1e-6) d.active_reserves.push_back(j);
}

void copyBlock(const SharingNlp& nlp, const std::vector<double>& x, int s, SharingSolution& sol) {
  const int t = nlp.firstFrame() + s;
  nlp.recover(x.data(), s, sol.activations.col(t), sol.multipliers.col(t), sol.reserves.col(t));
  if (nlp.hasBoundVariable()) sol.minmax_bound[t] = x[s * nlp.variablesPerFrame() + nlp.boundOffset()];
}

/// Resolves Auto for frames [first, first + count).
SharingFormulation chooseFormulation(const SharingProblem& p, const SolverOptions& opt, int first, int count,
                                     std::string& note) {
  if (opt.formulation != SharingFormulation::kAuto) return opt.formulation;
  std::string reason;
  if (reducedFormulationApplies(p, first, count, &reason)) return SharingFormulation::kReduced;
  note = "full formulation: " + reason;
  return SharingFormulation::kFull;
}

/// Active set of the activation-dynamics rows. Marks in `mask` the left-out rows that the
/// activations A violate, and the rows that are active or within the margin for the
/// smallest trajectory Ã ≥ A that satisfies every row (a forward pass lifting Ã to the
/// deactivation bounds, a backward pass lifting it to what the activation bounds need,
/// repeated until it settles): a violated row at one interval usually means a chain of
/// active rows (a decay after a fast drop, a pre-activation before a fast rise), and Ã
/// predicts the chain in one round (a decay chain runs until its bound falls below
/// active_set_violation above a_min, since every row on it is active). A row is only
/// near-active if its bound is tighter than the simple bound (a muscle resting at a_min
/// sits on its deactivation row harmlessly). Returns whether a left-out row is violated by more than
/// active_set_violation.
bool addCouplingRows(const SharingProblem& p, const Eigen::MatrixXd& A, const SolverOptions& opt, CouplingMask& mask) {
  const int m = p.muscleCount(), n = p.frameCount();
  bool violated = false;
  std::vector<ActivationStep> steps(n);
  Eigen::VectorXd lifted(n);
  for (int i = 0; i < m; ++i) {
    const SharingMuscle& mu = p.muscles[i];
    for (int t = 1; t < n; ++t)
      steps[t] = activationStep(mu, p.frames[t].time_s - p.frames[t - 1].time_s, p.coupling.discretisation);
    auto up = [&](int t, double prev) {
      return (1.0 - steps[t].activation) * prev + steps[t].activation * mu.max_activation;
    };
    auto lo = [&](int t, double prev) {
      return (1.0 - steps[t].deactivation) * prev + steps[t].deactivation * mu.min_activation;
    };
    // Violations of the current trajectory.
    for (int t = 1; t < n; ++t) {
      if (!mask.includes(t, i, ActivationBound::kActivation) && SharingNlp::couplingRowNeeded(steps[t].activation) &&
          A(i, t) - up(t, A(i, t - 1)) > opt.active_set_violation) {
        mask.include(t, i, ActivationBound::kActivation);
        violated = true;
      }
      if (!mask.includes(t, i, ActivationBound::kDeactivation) &&
          SharingNlp::couplingRowNeeded(steps[t].deactivation) &&
          lo(t, A(i, t - 1)) - A(i, t) > opt.active_set_violation) {
        mask.include(t, i, ActivationBound::kDeactivation);
        violated = true;
      }
    }
    // The lifted and the lowered trajectories and their active rows.
    auto markActive = [&](const Eigen::VectorXd& traj) {
      for (int t = 1; t < n; ++t) {
        const double u = up(t, traj[t - 1]), l = lo(t, traj[t - 1]);
        // Slack relative to the change the row allows: rise α (a_max − a⁻), drop β' (a⁻ − a_min).
        const double allowed_rise = steps[t].activation * (mu.max_activation - traj[t - 1]);
        const double allowed_drop = steps[t].deactivation * (traj[t - 1] - mu.min_activation);
        if (!mask.includes(t, i, ActivationBound::kActivation) && SharingNlp::couplingRowNeeded(steps[t].activation) &&
            mu.max_activation - u > opt.active_set_violation && u - traj[t] <= opt.active_set_margin * allowed_rise)
          mask.include(t, i, ActivationBound::kActivation);
        if (!mask.includes(t, i, ActivationBound::kDeactivation) &&
            SharingNlp::couplingRowNeeded(steps[t].deactivation) && l - mu.min_activation > opt.active_set_violation &&
            traj[t] - l <= opt.active_set_margin * allowed_drop)
          mask.include(t, i, ActivationBound::kDeactivation);
      }
    };
    lifted = A.row(i).transpose();
    for (int pass = 0; pass < 4; ++pass) {
      bool changed = false;
      for (int t = 1; t < n; ++t) {
        const double need = std::min(mu.max_activation, lo(t, lifted[t - 1]));
        if (need > lifted[t]) lifted[t] = need, changed = true;
      }
      for (int t = n - 1; t >= 1; --t) {
        if (!SharingNlp::couplingRowNeeded(steps[t].activation)) continue;
        const double need = std::min(
            mu.max_activation, (lifted[t] - steps[t].activation * mu.max_activation) / (1.0 - steps[t].activation));
        if (need > lifted[t - 1]) lifted[t - 1] = need, changed = true;
      }
      if (!changed) break;
    }
    markActive(lifted);
    lifted = A.row(i).transpose();  // now lowered: forward to the activation caps, backward to the decay floors
    for (int pass = 0; pass < 4; ++pass) {
      bool changed = false;
      for (int t = 1; t < n; ++t) {
        const double cap = std::max(mu.min_activation, up(t, lifted[t - 1]));
        if (cap < lifted[t]) lifted[t] = cap, changed = true;
      }
      for (int t = n - 1; t >= 1; --t) {
        if (!SharingNlp::couplingRowNeeded(steps[t].deactivation)) continue;
        const double cap = std::max(
            mu.min_activation, (lifted[t] - steps[t].deactivation * mu.min_activation) / (1.0 - steps[t].deactivation));
        if (cap < lifted[t - 1]) lifted[t - 1] = cap, changed = true;
      }
      if (!changed) break;
    }
    markActive(lifted);
  }
  return violated;
}

bool startMatches(const SharingProblem& p, const SharingSolution* start) {
  return start != nullptr && start->activations.rows() == p.muscleCount() &&
         start->activations.cols() == p.frameCount();
}

void solvePerFrame(const SharingProblem& p, const SolverOptions& opt, detail::IpoptRunner& runner,
                   const SharingSolution* start, bool dyn, bool from_fallback, SharingSolution& sol,
                   const std::function<void(int)>& frame_done) {
  const int n = p.frameCount();
  int prev_ok = -1;  // last frame with a usable solution
  NlpDuals prev_duals;
  bool have_prev_duals = false;
  const bool user_start = startMatches(p, start);
  for (int t = 0; t < n; ++t) {
    Eigen::VectorXd a_prev;
    const bool has_prev = t > 0 && (dyn || p.coupling.smoothness_weight > 0.0);
    if (has_prev) a_prev = sol.activations.col(t - 1);
    std::string note;
    const SharingFormulation form = chooseFormulation(p, opt, t, 1, note);
    SharingNlp nlp(p, t, 1, dyn, has_prev ? &a_prev : nullptr, form);
    std::vector<double> x0;
    if (user_start) {
      x0 = nlp.startingPoint(&start->activations, &start->multipliers, &start->reserves);
    } else if (opt.warm_start && prev_ok >= 0) {
      x0.assign(nlp.variableCount(), 0.0);
      nlp.setFrame(x0, 0, sol.activations.col(prev_ok), sol.multipliers.col(prev_ok), sol.reserves.col(prev_ok));
    } else {
      x0 = nlp.startingPoint(nullptr, nullptr, nullptr);
    }
    const NlpDuals* duals = nullptr;
    if (opt.warm_start_duals) {
      if (user_start && static_cast<int>(start->duals.size()) == n)
        duals = &start->duals[t];
      else if (have_prev_duals)
        duals = &prev_duals;
    }
    std::vector<double> x;
    NlpDuals d;
    SolveReport rep = runner.run(nlp, std::move(x0), duals, x, d);
    rep.formulation_note = note;
    copyBlock(nlp, x, 0, sol);
    FrameResult& fr = sol.frames[t];
    fr.status = rep.status;
    fr.iterations = rep.iterations;
    fr.objective = nlp.frameObjective(x.data(), 0);
    fr.from_fallback = from_fallback;
    checkFrame(p, sol, t, dyn, opt, fr);
    sol.solves.push_back(std::move(rep));
    sol.duals.push_back(d);
    if (usable(fr.status)) {
      prev_ok = t;
      prev_duals = d;
      have_prev_duals = d.constraints.size() > 0;
    }
    frame_done(t);
  }
}

/// The solution before any solve: zero matrices of the problem's sizes, one FrameResult per
/// frame, and the sizes of the all-frames problem as written.
SharingSolution emptySolution(const SharingProblem& p, SharingMode mode, bool dyn) {
  const int n = p.frameCount(), m = p.muscleCount(), k = p.multiplierCount(), r = p.reserveCount();
  const bool minmax = p.objective.kind == ObjectiveKind::kMinMaxActivation;
  SharingSolution sol;
  sol.mode = mode;
  sol.activations = Eigen::MatrixXd::Zero(m, n);
  sol.multipliers = Eigen::MatrixXd::Zero(k, n);
  sol.reserves = Eigen::MatrixXd::Zero(r, n);
  sol.minmax_bound = minmax ? Eigen::VectorXd::Zero(n) : Eigen::VectorXd();
  sol.frames.assign(n, FrameResult{});
  const int nx = m + k + r + (minmax ? 1 : 0);
  sol.variables = n * nx;
  sol.equality_constraints = n * p.coordinateCount();
  int ineq = 0;
  for (const SharingFrame& f : p.frames) ineq += f.inequalities.rows() + (minmax ? m : 0);
  // As written; rows implied by the bounds are not passed to Ipopt.
  if (dyn) ineq += static_cast<int>(CouplingMask::rowCount(m, n));
  sol.inequality_constraints = ineq;
  return sol;
}

/// The previous active-set round's duals on this round's NLP: bounds as they were, frame rows
/// as they were, coupling rows by their position (zero for the rows new in this round).
NlpDuals carriedDuals(const SharingNlp& nlp, const NlpDuals& previous, const std::vector<int>& previous_coupling_rows) {
  NlpDuals carried;
  carried.bound_lower = previous.bound_lower;
  carried.bound_upper = previous.bound_upper;
  carried.constraints = Eigen::VectorXd::Zero(nlp.constraintCount());
  carried.constraints.head(nlp.frameRowCount()) = previous.constraints.head(nlp.frameRowCount());
  for (std::size_t q = 0; q < previous_coupling_rows.size(); ++q) {
    const int now = nlp.couplingRow(q), before = previous_coupling_rows[q];
    if (now >= 0 && before >= 0) carried.constraints[now] = previous.constraints[before];
  }
  return carried;
}

/// The global solve: one NLP over all frames, re-solved with more activation-dynamics rows
/// while the active-set strategy finds left-out rows violated. Sets the solution and the
/// overall status; returns the iterations summed over the rounds.
int solveGlobalRounds(const SharingProblem& p, const SolverOptions& opt, detail::IpoptRunner& runner,
                      const SharingSolution* start, bool dyn, SharingSolution& sol) {
  const int n = p.frameCount();
  std::string note;
  const SharingFormulation form = chooseFormulation(p, opt, 0, n, note);
  const bool active_set = dyn && opt.coupling_strategy == CouplingStrategy::kActiveSet && n > 1;
  CouplingMask mask = active_set ? CouplingMask(p.muscleCount(), n) : CouplingMask();
  const bool user_start = startMatches(p, start);
  if (active_set && user_start) addCouplingRows(p, start->activations, opt, mask);
  int total_iterations = 0;
  std::vector<double> prev_x;
  NlpDuals prev_duals;
  std::vector<int> prev_rows;
  for (int round = 0;; ++round) {
    SharingNlp nlp(p, 0, n, dyn, nullptr, form, active_set ? &mask : nullptr);
    std::vector<double> x0;
    NlpDuals carried;  // the previous round's duals on this round's rows
    if (round > 0 && opt.active_set_warm_start) {
      x0 = prev_x;
      carried = carriedDuals(nlp, prev_duals, prev_rows);
    } else if (user_start) {
      x0 = nlp.startingPoint(&start->activations, &start->multipliers, &start->reserves);
    } else {
      x0 = nlp.startingPoint(nullptr, nullptr, nullptr);
    }
    const NlpDuals* duals = nullptr;
    if (round == 0 && opt.warm_start_duals && user_start && start->duals.size() == 1) duals = &start->duals[0];
    if (round > 0 && opt.active_set_warm_start && carried.bound_lower.size() == nlp.variableCount()) duals = &carried;
    std::vector<double> x;
    NlpDuals d;
    SolveReport rep = runner.run(nlp, std::move(x0), duals, x, d);
    rep.formulation_note = note;
    prev_x = x;
    prev_duals = d;
    prev_rows.assign(mask.rowCount(), -1);
    for (std::size_t q = 0; q < mask.rowCount(); ++q) prev_rows[q] = nlp.couplingRow(q);
    for (int s2 = 0; s2 < n; ++s2) copyBlock(nlp, x, s2, sol);
    sol.status = rep.status;
    total_iterations += rep.iterations;
    for (int t = 0; t < n; ++t) sol.frames[t].objective = nlp.frameObjective(x.data(), t);
    sol.solves.push_back(std::move(rep));
    sol.duals.clear();
    sol.duals.push_back(std::move(d));
    if (!active_set || !usable(sol.status) || round + 1 >= opt.max_active_set_rounds) {
      if (active_set && usable(sol.status) && addCouplingRows(p, sol.activations, opt, mask))
        sol.status = SolveStatus::kIterationLimit;  // rounds exhausted with rows still violated
      break;
    }
    if (!addCouplingRows(p, sol.activations, opt, mask)) break;
  }
  return total_iterations;
}

/// The global solve, the check of its frames and, if it failed, the per-frame fallback.
void solveGlobal(const SharingProblem& p, const SolverOptions& opt, detail::IpoptRunner& runner,
                 const SharingSolution* start, bool dyn, SharingSolution& sol,
                 const std::function<void(int)>& frame_done) {
  const int total_iterations = solveGlobalRounds(p, opt, runner, start, dyn, sol);
  for (int t = 0; t < p.frameCount(); ++t) {
    FrameResult& fr = sol.frames[t];
    fr.status = sol.status;
    fr.iterations = total_iterations;
    checkFrame(p, sol, t, dyn, opt, fr);
  }
  if (!usable(sol.status) && opt.per_frame_fallback) {
    sol.used_fallback = true;
    SolverOptions fb = opt;
    fb.mode = SharingMode::kPerFrame;
    runner.on_iteration = nullptr;  // from here on, progress is counted in frames
    solvePerFrame(p, fb, runner, nullptr, dyn, true, sol, frame_done);
    // sol.status stays the failed global status.
  }
}

SolveStatus worstFrameStatus(const SharingSolution& sol) {
  SolveStatus worst = SolveStatus::kOptimal;
  for (const FrameResult& f : sol.frames)
    if (severity(f.status) > severity(worst)) worst = f.status;
  return worst;
}

/// One solve of the problem as posed (validated by the caller).
SharingSolution solveOnce(const SharingProblem& p, const SolverOptions& opt, const SharingSolution* start) {
  const int n = p.frameCount();
  const bool dyn = p.coupling.activation_dynamics.value_or(opt.mode == SharingMode::kGlobal);
  SharingSolution sol = emptySolution(p, opt.mode, dyn);

  detail::IpoptRunner runner(opt);
  const auto started = std::chrono::steady_clock::now();
  const auto elapsed = [started] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  };
  if (opt.progress)
    runner.on_iteration = [&opt, &elapsed, n](int iteration) {
      if (opt.mode == SharingMode::kGlobal) opt.progress({SharingMode::kGlobal, 0, n, iteration, elapsed()});
    };
  const auto frame_done = [&opt, &elapsed, n](int t) {
    if (opt.progress) opt.progress({SharingMode::kPerFrame, t + 1, n, 0, elapsed()});
  };
  if (opt.mode == SharingMode::kPerFrame) {
    solvePerFrame(p, opt, runner, start, dyn, false, sol, frame_done);
    sol.status = worstFrameStatus(sol);
  } else {
    solveGlobal(p, opt, runner, start, dyn, sol, frame_done);
  }
  sol.objective = 0.0;
  for (const FrameResult& f : sol.frames) sol.objective += f.objective;
  return sol;
}

/// The largest reserve in use, |u| S in N·m or N (activation-like actuators aside: they are
/// part of the muscles' cost, not a last resort).
double largestReserve(const SharingProblem& p, const Eigen::MatrixXd& u) {
  double largest = 0.0;
  for (int j = 0; j < p.reserveCount(); ++j)
    if (!p.reserves[j].activation_like)
      largest = std::max(largest, u.row(j).lpNorm<Eigen::Infinity>() * p.reserves[j].strength);
  return largest;
}

bool refinementApplies(const SharingProblem& p, const SharingSolution& sol, const SolverOptions& opt) {
  return opt.refine_reserves && sol.status == SolveStatus::kAcceptable && !sol.used_fallback &&
         std::all_of(sol.frames.begin(), sol.frames.end(),
                     [](const FrameResult& f) { return usable(f.status) && f.within_tolerance; }) &&
         largestReserve(p, sol.reserves) > opt.reserve_refinement_slack;
}

/// The problem of the refinement: in every frame each reserve held within the slack of the
/// weighted solution's value u, at the refined weight (activation-like actuators as posed).
SharingProblem reserveHeldProblem(const SharingProblem& p, const Eigen::MatrixXd& u, const SolverOptions& opt) {
  SharingProblem held = p;
  const int r = p.reserveCount();
  for (int j = 0; j < r; ++j) {
    ReserveActuator& a = held.reserves[j];
    if (!a.activation_like) a.weight = opt.refined_reserve_weight * a.strength * a.strength;
  }
  for (int t = 0; t < p.frameCount(); ++t) {
    SharingFrame& f = held.frames[t];
    f.reserve_lower.resize(r);
    f.reserve_upper.resize(r);
    for (int j = 0; j < r; ++j) {
      const ReserveActuator& a = p.reserves[j];
      const double band = a.activation_like ? kUnbounded : opt.reserve_refinement_slack / a.strength;
      // Within the original bounds (the weighted solution may sit on one).
      const double lo = reserveLower(p, p.frames[t], j), hi = reserveUpper(p, p.frames[t], j);
      f.reserve_lower[j] = std::min(hi, std::max(lo, u(j, t) - band));
      f.reserve_upper[j] = std::max(f.reserve_lower[j], std::min(hi, u(j, t) + band));
    }
  }
  return held;
}

/// Solves the refinement and adopts it if it is optimal; its solves are recorded either way.
void refineReserves(const SharingProblem& p, const SolverOptions& opt, SharingSolution& sol) {
  const SharingProblem held = reserveHeldProblem(p, sol.reserves, opt);
  SolverOptions o = opt;
  o.per_frame_fallback = false;  // a failed refinement keeps the weighted solve
  // It starts from a nearly solved problem: a refinement that does not converge soon will not
  // (bounded, so that a rejected one costs little).
  o.ipopt.max_iter = opt.reserve_refinement_max_iter;
  o.ipopt.retry_without_mehrotra = false;
  SharingSolution refined = solveOnce(held, o, nullptr);
  if (!refined.success()) {
    sol.reserve_refinement = ReserveRefinement::kRejected;
    for (SolveReport& rep : refined.solves) sol.solves.push_back(std::move(rep));
    return;
  }
  const bool dyn = p.coupling.activation_dynamics.value_or(opt.mode == SharingMode::kGlobal);
  refined.solves.insert(refined.solves.begin(), sol.solves.begin(), sol.solves.end());
  refined.objective = 0.0;
  for (int t = 0; t < p.frameCount(); ++t) {
    FrameResult& fr = refined.frames[t];
    checkFrame(p, refined, t, dyn, opt, fr);    // against the problem as posed
    for (int j = 0; j < p.reserveCount(); ++j)  // the objective at the posed weights
      fr.objective +=
          (p.reserves[j].weight - held.reserves[j].weight) * refined.reserves(j, t) * refined.reserves(j, t);
    refined.objective += fr.objective;
  }
  refined.reserve_refinement = ReserveRefinement::kAdopted;
  sol = std::move(refined);
}

}  // namespace

SharingSolution solveSharing(const SharingProblem& p, const SolverOptions& opt, const SharingSolution* start) {
  validate(p);
  SharingSolution sol = solveOnce(p, opt, start);
  if (refinementApplies(p, sol, opt)) refineReserves(p, opt, sol);
  return sol;
}

}  // namespace girdle
