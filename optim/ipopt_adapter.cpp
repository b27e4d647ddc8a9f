#include "optim/ipopt_adapter.hpp"

#include <algorithm>
#include <chrono>
#include <cstdarg>
#include <cstdio>
#include <stdexcept>

#include <sys/resource.h>
#include <IpRegOptions.hpp>
#include <IpSolveStatistics.hpp>

#include "optim/heap_retention.hpp"
#include "optim/ipopt_schur_bridge.hpp"

namespace girdle::detail {

namespace {

double cpuNow() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

const char* ipoptStatusName(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception: return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown: return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory: return "Insufficient_Memory";
    case Ipopt::Internal_Error: return "Internal_Error";
  }
  return "Unknown";
}

SolveStatus mapStatus(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return SolveStatus::kOptimal;
    case Ipopt::Solved_To_Acceptable_Level: return SolveStatus::kAcceptable;
    case Ipopt::Infeasible_Problem_Detected: return SolveStatus::kInfeasible;
    case Ipopt::Maximum_Iterations_Exceeded: return SolveStatus::kIterationLimit;
    case Ipopt::Maximum_CpuTime_Exceeded: return SolveStatus::kTimeLimit;
    default: return SolveStatus::kFailed;
  }
}

/// Sets an option given as text, with the type Ipopt registered for it.
void setOption(Ipopt::IpoptApplication& app, const std::string& name, const std::string& value) {
  Ipopt::OptionsList& o = *app.Options();
  const Ipopt::SmartPtr<const Ipopt::RegisteredOption> reg = app.RegOptions()->GetOption(name);
  if (!Ipopt::IsValid(reg)) throw std::runtime_error("Ipopt has no option '" + name + "'");
  if (name == "linear_solver")  // chosen per NLP by IpoptRunner; an extra one would be overwritten
    throw std::runtime_error("set the linear solver with IpoptSettings::linear_solver (auto, schur, mumps)");
  bool ok = false;
  try {
    std::size_t used = 0;
    switch (reg->Type()) {
      case Ipopt::OT_Integer: {
        const long v = std::stol(value, &used);
        ok = used == value.size() && o.SetIntegerValue(name, static_cast<Ipopt::Index>(v));
        break;
      }
      case Ipopt::OT_Number: {
        const double v = std::stod(value, &used);
        ok = used == value.size() && o.SetNumericValue(name, v);
        break;
      }
      default: ok = o.SetStringValue(name, value);
    }
  } catch (const std::exception&) {
    ok = false;
  }
  if (!ok) throw std::runtime_error("Ipopt rejected option " + name + " = " + value);
}

void require(bool ok, const std::string& name) {
  if (!ok) throw std::runtime_error("Ipopt rejected option '" + name + "'");
}

}  // namespace

void StringJournal::PrintfImpl(Ipopt::EJournalCategory, Ipopt::EJournalLevel, const char* pformat, va_list ap) {
  char buffer[4096];
  va_list copy;
  va_copy(copy, ap);
  const int n = std::vsnprintf(buffer, sizeof buffer, pformat, copy);
  va_end(copy);
  if (n < 0) return;
  if (static_cast<std::size_t>(n) < sizeof buffer) {
    text += buffer;
  } else {
    std::string big(static_cast<std::size_t>(n) + 1, '\0');
    std::vsnprintf(big.data(), big.size(), pformat, ap);
    big.resize(static_cast<std::size_t>(n));
    text += big;
  }
}

IpoptSharingAdapter::IpoptSharingAdapter(const SharingNlp& nlp, std::vector<double> x0, const NlpDuals* duals)
    : nlp_(nlp), x0_(std::move(x0)), duals_in_(duals) {}

bool IpoptSharingAdapter::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                                       Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) {
  n = nlp_.variableCount();
  m = nlp_.constraintCount();
  nnz_jac_g = static_cast<Ipopt::Index>(nlp_.jacobianValues().size());
  nnz_h_lag = static_cast<Ipopt::Index>(nlp_.hessianRows().size());
  index_style = C_STYLE;
  return true;
}

bool IpoptSharingAdapter::get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                                          Ipopt::Number* g_l, Ipopt::Number* g_u) {
  // Ipopt treats |bound| ≥ 1e19 (nlp_lower/upper_bound_inf) as none.
  auto clip = [](double v) { return std::clamp(v, -2e19, 2e19); };
  for (Ipopt::Index j = 0; j < n; ++j) {
    x_l[j] = clip(nlp_.variableLower()[j]);
    x_u[j] = clip(nlp_.variableUpper()[j]);
  }
  for (Ipopt::Index i = 0; i < m; ++i) {
    g_l[i] = clip(nlp_.constraintLower()[i]);
    g_u[i] = clip(nlp_.constraintUpper()[i]);
  }
  return true;
}

bool IpoptSharingAdapter::get_constraints_linearity(Ipopt::Index m, LinearityType* const_types) {
  std::fill(const_types, const_types + m, LINEAR);
  return true;
}

bool IpoptSharingAdapter::get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                                             Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda,
                                             Ipopt::Number* lambda) {
  if (init_x) std::copy(x0_.begin(), x0_.end(), x);
  if (init_z || init_lambda) {
    if (duals_in_ == nullptr || duals_in_->bound_lower.size() != n || duals_in_->bound_upper.size() != n ||
        duals_in_->constraints.size() != m)
      return false;  // only asked for when warm_start_init_point = yes, which we set only with duals
    if (init_z) {
      std::copy(duals_in_->bound_lower.data(), duals_in_->bound_lower.data() + n, z_L);
      std::copy(duals_in_->bound_upper.data(), duals_in_->bound_upper.data() + n, z_U);
    }
    if (init_lambda) std::copy(duals_in_->constraints.data(), duals_in_->constraints.data() + m, lambda);
  }
  return true;
}

bool IpoptSharingAdapter::eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& obj_value) {
  obj_value = nlp_.objective(x);
  return true;
}

bool IpoptSharingAdapter::eval_grad_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number* grad_f) {
  nlp_.gradient(x, grad_f);
  return true;
}

bool IpoptSharingAdapter::eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Number* g) {
  nlp_.constraints(x, g);
  return true;
}

bool IpoptSharingAdapter::eval_jac_g(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Index nele,
                                     Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) {
  if (values == nullptr) {
    std::copy(nlp_.jacobianRows().begin(), nlp_.jacobianRows().end(), iRow);
    std::copy(nlp_.jacobianCols().begin(), nlp_.jacobianCols().end(), jCol);
  } else {
    std::copy(nlp_.jacobianValues().begin(), nlp_.jacobianValues().begin() + nele, values);
  }
  return true;
}

bool IpoptSharingAdapter::eval_h(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number obj_factor, Ipopt::Index,
                                 const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Index* iRow, Ipopt::Index* jCol,
                                 Ipopt::Number* values) {
  if (values == nullptr) {
    std::copy(nlp_.hessianRows().begin(), nlp_.hessianRows().end(), iRow);
    std::copy(nlp_.hessianCols().begin(), nlp_.hessianCols().end(), jCol);
  } else {
    // Linear constraints: the Lagrangian's Hessian is obj_factor ∇²f.
    nlp_.hessian(x, obj_factor, values);
  }
  return true;
}

bool IpoptSharingAdapter::intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index iter, Ipopt::Number, Ipopt::Number,
                                                Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                                                Ipopt::Number, Ipopt::Number, Ipopt::Index, const Ipopt::IpoptData*,
                                                Ipopt::IpoptCalculatedQuantities*) {
  if (on_iteration) on_iteration(static_cast<int>(iter));
  return true;
}

void IpoptSharingAdapter::finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x,
                                            const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                                            const Ipopt::Number*, const Ipopt::Number* lambda, Ipopt::Number obj_value,
                                            const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) {
  x_.assign(x, x + n);
  duals_out_.bound_lower = Eigen::Map<const Eigen::VectorXd>(z_L, n);
  duals_out_.bound_upper = Eigen::Map<const Eigen::VectorXd>(z_U, n);
  duals_out_.constraints = Eigen::Map<const Eigen::VectorXd>(lambda, m);
  obj_ = obj_value;
  finalized_ = true;
}

IpoptRunner::IpoptRunner(const SolverOptions& opts)
    : options(opts), primary(makeApp(opts, opts.ipopt.mehrotra_algorithm)) {}

IpoptRunner::App IpoptRunner::makeApp(const SolverOptions& opts, bool mehrotra) {
  const std::string& solver = opts.ipopt.linear_solver;
  if (solver != "auto" && solver != "schur" && solver != "mumps")
    throw std::invalid_argument("linear solver '" + solver + "': use auto, schur or mumps");
  App a;
  Ipopt::SmartPtr<Ipopt::IpoptApplication>& app = a.app;
  app = IpoptApplicationFactory();
  const IpoptSettings& s = opts.ipopt;
  Ipopt::OptionsList& o = *app->Options();
  require(o.SetStringValue("sb", "yes"), "sb");  // no banner: the library does not print
  require(o.SetIntegerValue("print_level", s.print_level), "print_level");
  require(o.SetNumericValue("tol", s.tol), "tol");
  require(o.SetNumericValue("constr_viol_tol", s.constraint_violation_tol), "constr_viol_tol");
  require(o.SetNumericValue("dual_inf_tol", s.dual_infeasibility_tol), "dual_inf_tol");
  require(o.SetNumericValue("compl_inf_tol", s.complementarity_tol), "compl_inf_tol");
  const bool capped = mehrotra && s.retry_without_mehrotra;
  require(o.SetIntegerValue("max_iter", capped ? std::min(s.max_iter, s.mehrotra_max_iter) : s.max_iter), "max_iter");
  require(o.SetNumericValue("max_cpu_time", s.max_cpu_time_s), "max_cpu_time");
  // The linear solver is chosen per NLP (runOnce); MUMPS's settings apply whenever it runs.
  require(o.SetNumericValue("mumps_pivtol", s.mumps_pivtol), "mumps_pivtol");
  require(o.SetIntegerValue("mumps_mem_percent", s.mumps_mem_percent), "mumps_mem_percent");
  require(o.SetIntegerValue("mumps_permuting_scaling", s.mumps_permuting_scaling), "mumps_permuting_scaling");
  require(o.SetIntegerValue("mumps_pivot_order", s.mumps_pivot_order), "mumps_pivot_order");
  require(o.SetIntegerValue("mumps_scaling", s.mumps_scaling), "mumps_scaling");
  require(o.SetStringValue("linear_system_scaling", "none"), "linear_system_scaling");
  if (s.declare_constant_derivatives) {
    require(o.SetStringValue("jac_c_constant", "yes"), "jac_c_constant");
    require(o.SetStringValue("jac_d_constant", "yes"), "jac_d_constant");
  }
  require(o.SetStringValue("mehrotra_algorithm", mehrotra ? "yes" : "no"), "mehrotra_algorithm");
  if (!s.mu_strategy.empty()) require(o.SetStringValue("mu_strategy", s.mu_strategy), "mu_strategy");
  require(o.SetStringValue("nlp_scaling_method", s.nlp_scaling_method), "nlp_scaling_method");
  require(o.SetNumericValue("nlp_scaling_max_gradient", s.nlp_scaling_max_gradient), "nlp_scaling_max_gradient");
  require(o.SetNumericValue("bound_push", s.bound_push), "bound_push");
  require(o.SetNumericValue("bound_frac", s.bound_push), "bound_frac");
  require(o.SetNumericValue("bound_relax_factor", s.bound_relax_factor), "bound_relax_factor");
  require(o.SetIntegerValue("min_refinement_steps", s.min_refinement_steps), "min_refinement_steps");
  require(o.SetStringValue("derivative_test", s.derivative_test), "derivative_test");
  if (s.derivative_test != "none") {
    require(o.SetNumericValue("derivative_test_perturbation", s.derivative_test_perturbation),
            "derivative_test_perturbation");
    require(o.SetNumericValue("derivative_test_tol", s.derivative_test_tol), "derivative_test_tol");
    require(o.SetStringValue("derivative_test_print_all", "no"), "derivative_test_print_all");
  }
  for (const auto& [name, value] : s.extra) setOption(*app, name, value);
  if (s.capture_log) {
    a.journal = new StringJournal("girdle-capture", static_cast<Ipopt::EJournalLevel>(std::clamp(s.log_level, 0, 12)));
    app->Jnlst()->AddJournal(Ipopt::GetRawPtr(a.journal));
  }
  const Ipopt::ApplicationReturnStatus st = app->Initialize();
  if (st != Ipopt::Solve_Succeeded)
    throw std::runtime_error(std::string("Ipopt initialisation failed: ") + ipoptStatusName(st));
  return a;
}

namespace {

/// `later` repeats `first` on the same NLP: iterations and times add up, the logs are joined.
void addEarlierAttempt(SolveReport& later, const SolveReport& first, const std::string& heading) {
  later.iterations += first.iterations;
  later.seconds += first.seconds;
  later.cpu_seconds += first.cpu_seconds;
  if (!first.log.empty()) later.log = first.log + "\n--- " + heading + " ---\n" + later.log;
}

}  // namespace

std::string IpoptRunner::linearSolverFor(const SharingNlp& nlp, std::string& note) const {
  const std::string& choice = options.ipopt.linear_solver;
  if (choice != "auto" && choice != "schur") return choice;
  if (nlp.diagonalPositivePrimalBlock()) return "schur";
  if (choice == "schur")
    note = "schur does not apply (a coupled Hessian or a variable without curvature or bounds); used MUMPS";
  return "mumps";
}

SolveReport IpoptRunner::runWithFallback(App& a, const SharingNlp& nlp, const std::vector<double>& x0,
                                         const NlpDuals* warm_duals, std::vector<double>& x_out, NlpDuals& duals_out) {
  std::string note;
  const std::string solver = linearSolverFor(nlp, note);
  SolveReport rep = runOnce(a, nlp, x0, warm_duals, x_out, duals_out, solver);
  if (rep.linear_solver_note.empty()) rep.linear_solver_note = note;
  if (solver != "schur" || rep.status != SolveStatus::kFailed) return rep;
  SolveReport again = runOnce(a, nlp, x0, warm_duals, x_out, duals_out, "mumps");
  again.linear_solver_note = "schur ended with " + rep.message +
                             (rep.linear_solver_note.empty() ? "" : " (" + rep.linear_solver_note + ")") +
                             "; solved again with MUMPS";
  addEarlierAttempt(again, rep, "again with MUMPS");
  return again;
}

SolveReport IpoptRunner::run(const SharingNlp& nlp, std::vector<double> x0, const NlpDuals* warm_duals,
                             std::vector<double>& x_out, NlpDuals& duals_out) {
  SolveReport rep = runWithFallback(primary, nlp, x0, warm_duals, x_out, duals_out);
  const bool usable = rep.status == SolveStatus::kOptimal || rep.status == SolveStatus::kAcceptable;
  if (usable || !options.ipopt.mehrotra_algorithm || !options.ipopt.retry_without_mehrotra) return rep;
  if (!robust) robust = std::make_unique<App>(makeApp(options, false));
  SolveReport again = runWithFallback(*robust, nlp, x0, nullptr, x_out, duals_out);
  again.retried_without_mehrotra = true;
  again.first_attempt_message = rep.message;
  addEarlierAttempt(again, rep, "retry without Mehrotra");
  return again;
}

SolveReport IpoptRunner::runOnce(App& a, const SharingNlp& nlp, const std::vector<double>& x0,
                                 const NlpDuals* warm_duals, std::vector<double>& x_out, NlpDuals& duals_out,
                                 const std::string& linear_solver) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication>& app = a.app;
  Ipopt::SmartPtr<StringJournal>& journal = a.journal;
  SolveReport rep;
  rep.first_frame = nlp.firstFrame();
  rep.frame_count = nlp.frameCount();
  rep.variables = nlp.variableCount();
  rep.equality_constraints = nlp.equalityCount();
  rep.inequality_constraints = nlp.inequalityCount();
  Ipopt::OptionsList& o = *app->Options();
  const bool hess_const = options.ipopt.declare_constant_derivatives && nlp.hessianConstant();
  o.SetStringValue("hessian_constant", hess_const ? "yes" : "no");
  const bool schur = linear_solver == "schur";
  if (schur) installSchurKktSolver();
  require(o.SetStringValue("linear_solver", schur ? kSchurIpoptSolverName : linear_solver), "linear_solver");
  rep.linear_solver = linear_solver;
  const bool use_duals = warm_duals != nullptr && warm_duals->bound_lower.size() == nlp.variableCount() &&
                         warm_duals->constraints.size() == nlp.constraintCount();
  o.SetStringValue("warm_start_init_point", use_duals ? "yes" : "no");
  if (use_duals) {
    o.SetNumericValue("warm_start_bound_push", options.warm_start_bound_push);
    o.SetNumericValue("warm_start_bound_frac", options.warm_start_bound_push);
    o.SetNumericValue("warm_start_slack_bound_push", options.warm_start_bound_push);
    o.SetNumericValue("warm_start_slack_bound_frac", options.warm_start_bound_push);
    o.SetNumericValue("warm_start_mult_bound_push", options.warm_start_bound_push);
  }
  if (Ipopt::IsValid(journal)) journal->text.clear();
  Ipopt::SmartPtr<IpoptSharingAdapter> tnlp = new IpoptSharingAdapter(nlp, x0, use_duals ? warm_duals : nullptr);
  tnlp->on_iteration = on_iteration;
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = cpuNow();
  if (options.ipopt.retain_heap) retainHeapForSolves();
  const Ipopt::ApplicationReturnStatus st = app->OptimizeTNLP(Ipopt::GetRawPtr(tnlp));
  if (options.ipopt.retain_heap) releaseHeapAfterSolve();
  if (schur) {
    if (schurNotApplicableCount() > 0)
      rep.linear_solver_note = "schur: " + std::to_string(schurNotApplicableCount()) +
                               " factorisation(s) needed Ipopt's regularisation first: " + schurNotApplicableReason();
    releaseSchurKktSolvers();
  }
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  rep.cpu_seconds = cpuNow() - c0;
  rep.formulation = nlp.formulation();
  rep.coupling_rows = nlp.couplingRowCount();
  rep.ipopt_status = static_cast<int>(st);
  rep.message = ipoptStatusName(st);
  rep.status = mapStatus(st);
  if (Ipopt::IsValid(app->Statistics())) rep.iterations = app->Statistics()->IterationCount();
  if (tnlp->finalized()) {
    x_out = tnlp->solution();
    duals_out = tnlp->duals();
    rep.objective = tnlp->objectiveValue() / nlp.objectiveScale();
  } else {
    // Ipopt stopped before it had an iterate (e.g. an invalid problem): keep the start.
    x_out = x0;
    duals_out = {};
    rep.objective = nlp.objective(x_out.data()) / nlp.objectiveScale();
    if (rep.status == SolveStatus::kOptimal) rep.status = SolveStatus::kFailed;  // cannot happen; never claim success
  }
  if (Ipopt::IsValid(journal)) rep.log = journal->text;
  return rep;
}

}  // namespace girdle::detail
