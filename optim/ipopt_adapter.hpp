// The Ipopt adapter: a thin Ipopt::TNLP over a SharingNlp, and the application set-up.
// INTERNAL to optim/: it includes Ipopt's headers (which need HAVE_CSTDDEF and are linked
// privately into girdle_lib); everything else uses sharing_solver.hpp.
//
// TNLP contract: the sparsity of the constraint Jacobian and of the Hessian is declared
// once (eval_jac_g / eval_h with values == NULL) from the SharingNlp's fixed pattern; the
// values are copied on request. The constraints are linear (declared so, and
// jac_c_constant / jac_d_constant are set), the Hessian is constant for a quadratic
// objective (hessian_constant), and the constraint multipliers never enter the Hessian.
#pragma once

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "optim/sharing_nlp.hpp"
#include "optim/sharing_solver.hpp"

namespace girdle::detail {

class IpoptSharingAdapter final : public Ipopt::TNLP {
 public:
  /// x0: starting point (size n). duals: warm-start duals (sizes n, n, m) or null.
  IpoptSharingAdapter(const SharingNlp& nlp, std::vector<double> x0, const NlpDuals* duals);

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m, Ipopt::Number* g_l,
                       Ipopt::Number* g_u) override;
  bool get_constraints_linearity(Ipopt::Index m, LinearityType* const_types) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number* z_L,
                          Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda, Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Index nele_jac,
                  Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor, Ipopt::Index m,
              const Ipopt::Number* lambda, bool new_lambda, Ipopt::Index nele_hess, Ipopt::Index* iRow,
              Ipopt::Index* jCol, Ipopt::Number* values) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number* z_L,
                         const Ipopt::Number* z_U, Ipopt::Index m, const Ipopt::Number* g, const Ipopt::Number* lambda,
                         Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;

  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number obj_value,
                             Ipopt::Number inf_pr, Ipopt::Number inf_du, Ipopt::Number mu, Ipopt::Number d_norm,
                             Ipopt::Number regularization_size, Ipopt::Number alpha_du, Ipopt::Number alpha_pr,
                             Ipopt::Index ls_trials, const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override;
  /// Called with the iteration number at every Ipopt iteration (progress reports).
  std::function<void(int)> on_iteration;

  const std::vector<double>& solution() const { return x_; }
  const NlpDuals& duals() const { return duals_out_; }
  double objectiveValue() const { return obj_; }
  bool finalized() const { return finalized_; }

 private:
  const SharingNlp& nlp_;
  std::vector<double> x0_;
  const NlpDuals* duals_in_;
  std::vector<double> x_;
  NlpDuals duals_out_;
  double obj_ = 0.0;
  bool finalized_ = false;
};

/// A journal that keeps Ipopt's output in a string.
class StringJournal final : public Ipopt::Journal {
 public:
  StringJournal(const std::string& name, Ipopt::EJournalLevel level) : Ipopt::Journal(name, level) {}
  std::string text;

 protected:
  void PrintImpl(Ipopt::EJournalCategory, Ipopt::EJournalLevel, const char* str) override { text += str; }
  void PrintfImpl(Ipopt::EJournalCategory, Ipopt::EJournalLevel, const char* pformat, va_list ap) override;
  void FlushBufferImpl() override {}
};

/// An initialised Ipopt application with the settings applied (and a StringJournal if
/// capture_log). Throws std::runtime_error if Ipopt rejects an option.
/// With Mehrotra's predictor–corrector (no line search, every trial step accepted) Ipopt
/// does not detect an infeasible problem: it stalls until the iteration limit. A solve
/// that ends unusable (neither optimal nor acceptable) is therefore repeated once by a
/// second application without Mehrotra (monotone barrier, filter line search, restoration
/// phase), whose status is the one reported (SolveReport::retried_without_mehrotra).
struct IpoptRunner {
  explicit IpoptRunner(const SolverOptions& options);
  /// Solves one NLP; fills the report (status, iterations, objective, time, sizes, log).
  SolveReport run(const SharingNlp& nlp, std::vector<double> x0, const NlpDuals* warm_duals, std::vector<double>& x_out,
                  NlpDuals& duals_out);

  SolverOptions options;
  /// Passed to each solve's adapter (IpoptSharingAdapter::on_iteration); may be empty.
  std::function<void(int)> on_iteration;
  struct App {
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
    Ipopt::SmartPtr<StringJournal> journal;
  };
  App primary;
  std::unique_ptr<App> robust;  ///< created on first need

 private:
  static App makeApp(const SolverOptions& options, bool mehrotra);
  /// IpoptSettings::linear_solver resolved for this NLP ("auto" or "schur" → "schur" where
  /// SchurKktSolver applies, else "mumps"; `note` says why a requested schur was not used).
  std::string linearSolverFor(const SharingNlp& nlp, std::string& note) const;
  /// runOnce with the NLP's linear solver; a failed schur solve is repeated with MUMPS.
  SolveReport runWithFallback(App& a, const SharingNlp& nlp, const std::vector<double>& x0, const NlpDuals* warm_duals,
                              std::vector<double>& x_out, NlpDuals& duals_out);
  SolveReport runOnce(App& a, const SharingNlp& nlp, const std::vector<double>& x0, const NlpDuals* warm_duals,
                      std::vector<double>& x_out, NlpDuals& duals_out, const std::string& linear_solver);
};

}  // namespace girdle::detail
