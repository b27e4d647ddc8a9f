// Solving the sharing problem with Ipopt, in one of two modes:
//   Global    one NLP over all frames (coupled by activation dynamics and smoothness);
//   PerFrame  one small NLP per frame, solved in time order, each warm-started from the
//             solution of the previous frame (with coupling on, the solved a_{t−1} bounds a_t).
// Without coupling the two modes solve the same problem (the all-frames problem separates).
//
// The NLP is a convex QP in the default setting (energy cost, linear constraints): exact,
// sparse, constant first and second derivatives are declared once (jac_c_constant,
// jac_d_constant, hessian_constant) and Ipopt's options are exposed below; see
// docs/sharing-problem.md §8 for the choices and the measurements behind them.
//
// Threads: Debian's Ipopt 3.11 uses the sequential MUMPS, which is not thread-safe, and the
// SchurKktSolver bridge keeps its solvers in one process-wide table. Never
// call solveSharing from two threads of one process at the same time; use worker
// processes for parallel studies.
//
// Honest status: a frame or a solve is `Optimal` only if Ipopt reports Solve_Succeeded;
// `Acceptable`, `Infeasible`, iteration/time limits and errors are reported as such, and
// the equation residual, inequality and bound violations are measured by us afterwards
// (FrameResult::within_tolerance). A global solve that fails is, by default, followed by
// per-frame solves that locate the failing frames and keep the solution of the others
// (FrameResult::from_fallback); the overall status stays the failure.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "optim/sharing_nlp.hpp"
#include "optim/sharing_problem.hpp"

namespace girdle {

enum class SharingMode { kGlobal, kPerFrame };

enum class SolveStatus {
  kOptimal,         ///< Ipopt Solve_Succeeded
  kAcceptable,      ///< Ipopt Solved_To_Acceptable_Level (not optimal)
  kInfeasible,      ///< Ipopt Infeasible_Problem_Detected
  kIterationLimit,  ///< Maximum_Iterations_Exceeded
  kTimeLimit,       ///< Maximum_CpuTime_Exceeded
  kFailed,          ///< any other Ipopt outcome (message gives Ipopt's name)
  kNotSolved,       ///< not attempted
};
const char* toString(SolveStatus s);
const char* toString(SharingMode m);

/// The Ipopt options exposed to users.
struct IpoptSettings {
  double tol = 1e-9;                       ///< Ipopt `tol` (scaled NLP error)
  double constraint_violation_tol = 1e-9;  ///< `constr_viol_tol`, absolute (N, N·m)
  double dual_infeasibility_tol = 1e-6;    ///< `dual_inf_tol`
  double complementarity_tol = 1e-8;       ///< `compl_inf_tol`
  int max_iter = 1000;
  double max_cpu_time_s = 1e6;
  int print_level = 0;  ///< console output (0: none; the library does not print)
  /// Ipopt's linear solver. "auto": SchurKktSolver (optim/schur_kkt_solver.hpp) when the
  /// NLP's primal block is diagonal (SharingNlp::diagonalPositivePrimalBlock: the reduced
  /// formulation without smoothness, the default), else MUMPS. "schur" or "mumps" force one;
  /// a schur solve that fails is repeated with MUMPS (SolveReport::linear_solver_note).
  /// Any other value: std::invalid_argument.
  std::string linear_solver = "auto";
  double mumps_pivtol = 1e-6;       ///< `mumps_pivtol`
  int mumps_mem_percent = 100;      ///< `mumps_mem_percent` (Ipopt raises it if MUMPS needs more)
  int mumps_permuting_scaling = 7;  ///< `mumps_permuting_scaling`
  /// `mumps_pivot_order`: 0 = AMD. Measured on the coupled 100 Hz abduction (701 frames, same
  /// iterations): AMD 21.6 s, QAMD 22.0 s, PORD 29.9 s, METIS and automatic 36.8 s of CPU;
  /// no difference at 141 frames.
  int mumps_pivot_order = 0;
  int mumps_scaling = 77;  ///< `mumps_scaling`
  /// Declare constant Jacobians and (for a quadratic objective) a constant Hessian.
  bool declare_constant_derivatives = true;
  bool mehrotra_algorithm = true;  ///< Ipopt's Mehrotra predictor–corrector (LP/QP)
  /// Repeat an unusable Mehrotra solve without Mehrotra (which cannot detect infeasibility).
  bool retry_without_mehrotra = true;
  /// Iteration limit of the Mehrotra attempt when a retry follows (a stalled Mehrotra run
  /// would otherwise spend max_iter iterations before the retry).
  int mehrotra_max_iter = 200;
  std::string mu_strategy = "";  ///< "" = Ipopt's choice ("adaptive" with Mehrotra)
  std::string nlp_scaling_method = "gradient-based";
  /// `nlp_scaling_max_gradient` (Ipopt: 100). 1 and bound_push 0.1 take the coupled 100 Hz
  /// abduction from 39 to 23 iterations and the uncoupled one from 33 to 20 (measured).
  double nlp_scaling_max_gradient = 1.0;
  double bound_push = 0.1;  ///< `bound_push` and `bound_frac` (cold start; Ipopt: 0.01)
  /// `min_refinement_steps` (Ipopt: 1). The KKT systems of these QPs are solved accurately
  /// (by MUMPS, where this was measured, and by SchurKktSolver, same iterations and optimum);
  /// the compulsory refinement step took a third of MUMPS's back-solve time at 701 frames.
  /// Ipopt still refines (up to `max_refinement_steps`) when a residual is large.
  int min_refinement_steps = 0;
  /// `bound_relax_factor`. Ipopt's default 1e-8 relaxes every bound and then clips the
  /// result back (honor_original_bounds), which leaves equation residuals of order
  /// 1e-8 × |C Q| ≈ 1e-5 N; 0 keeps the iterates inside the true bounds.
  double bound_relax_factor = 0.0;
  std::string derivative_test = "none";  ///< "none", "first-order", "second-order"
  double derivative_test_perturbation = 1e-8;
  double derivative_test_tol = 1e-4;
  /// Keep the heap between MUMPS factorisations (heap_retention.hpp): a process-wide glibc
  /// setting, made once, with the unused memory handed back after each solve.
  bool retain_heap = true;
  bool capture_log = false;  ///< collect Ipopt's output in SolveReport::log
  int log_level = 5;         ///< print level of the captured log
  /// Further options, set after the ones above (name, value as text, converted to the type
  /// Ipopt registered for the option; an unknown option or a bad value throws).
  std::vector<std::pair<std::string, std::string>> extra;
};

/// How the activation-dynamics rows enter the global NLP.
enum class CouplingStrategy {
  /// Solve with the rows that matter only: start without them, add those the solution
  /// violates or nearly reaches (and the chains of rows they start), re-solve, until no
  /// left-out row is violated. For a convex problem the result
  /// is the optimum of the problem with all rows (the left-out rows hold with zero
  /// multipliers). Each round is one SolveReport.
  kActiveSet,
  kAllRows,  ///< every row from the start (one solve; 2 m rows per interval)
};

/// What a long solve reports while it runs (SolverOptions::progress).
struct SolveProgress {
  SharingMode mode = SharingMode::kGlobal;
  int frames_done = 0;     ///< per-frame mode: frames finished so far
  int frames = 0;          ///< frames of the problem
  int iteration = 0;       ///< global mode: Ipopt iteration of the running solve
  double elapsed_s = 0.0;  ///< wall time since solveSharing started
};

struct SolverOptions {
  SharingMode mode = SharingMode::kGlobal;
  /// Called after every Ipopt iteration of a global solve and after every frame of the
  /// per-frame mode (from the solving thread; keep it cheap). Empty: no reports.
  std::function<void(const SolveProgress&)> progress;
  /// Auto: the reduced formulation (λ eliminated per frame, exact) when every Φ_v has full
  /// row rank and no multiplier regularisation is set, else the full one (sharing_nlp.hpp).
  SharingFormulation formulation = SharingFormulation::kAuto;
  IpoptSettings ipopt;
  /// Per-frame mode: start frame t at the solution of frame t−1 (primal; duals when
  /// `warm_start_duals` and the sizes agree). Given a start solution, it is used instead.
  bool warm_start = true;
  bool warm_start_duals = false;
  double warm_start_bound_push = 1e-6;  ///< `warm_start_bound_push`, `_mult_bound_push`
  bool per_frame_fallback = true;       ///< after a failed global solve
  CouplingStrategy coupling_strategy = CouplingStrategy::kAllRows;
  /// A left-out row is added when the activation change uses more than (1 − margin) of
  /// the change the row allows (relative), besides the rows it violates.
  double active_set_margin = 0.5;
  double active_set_violation = 1e-9;  ///< a left-out row violated by more is added
  int max_active_set_rounds = 30;
  /// Start each round at the previous one's primal and duals (measured: an interior-point
  /// warm start from an optimal point took up to 10× the iterations of a cold start).
  bool active_set_warm_start = false;
  /// Reserves as a last resort, solved lexicographically when the weighted problem cannot be
  /// certified. Where muscles cannot balance a frame, the reserve cost (weight ~1e8) dwarfs the
  /// muscles' by ten orders, and Ipopt's dual infeasibility, absolute, cannot fall below
  /// dual_inf_tol in double precision: the solve stops at its acceptable level. Such a solve
  /// (Acceptable, every frame within tolerance, a reserve above the slack) is solved again with
  /// every reserve held within `reserve_refinement_slack` of its value and weighted
  /// `refined_reserve_weight` (the muscles may use the band: at most the slack more reserve),
  /// so that the muscles' optimum is certified. The refined solution
  /// is kept if it is optimal (SharingSolution::reserve_refinement).
  bool refine_reserves = true;
  double reserve_refinement_slack = 1e-6;  ///< N·m or N: the band each reserve is held in
  double refined_reserve_weight = 1.0;     ///< J per (N·m)² or N² inside the band
  /// Ipopt iterations of the refinement (Mehrotra, no retry); measured: 22–26 on the population
  /// subjects that need reserves.
  int reserve_refinement_max_iter = 60;
  /// Tolerances of our own check after the solve (N or N·m; activation units).
  double residual_tolerance = 1e-6;
  double feasibility_tolerance = 1e-7;  ///< inequality rows, bounds (in their units)
  int diagnostic_rows = 5;              ///< largest residual rows reported for a bad frame
};

/// One call of Ipopt.
struct SolveReport {
  SolveStatus status = SolveStatus::kNotSolved;
  int ipopt_status = 0;  ///< Ipopt::ApplicationReturnStatus
  std::string message;   ///< Ipopt's name of the status
  int first_frame = 0, frame_count = 0;
  SharingFormulation formulation = SharingFormulation::kFull;  ///< the one solved
  std::string formulation_note;                                ///< why Auto chose Full, if it did
  int iterations = 0;
  double objective = 0.0;
  double seconds = 0.0;      ///< wall time of this solve
  double cpu_seconds = 0.0;  ///< process CPU time of this solve (user + system)
  int coupling_rows = 0;     ///< activation-dynamics rows kept (the others are implied by bounds)
  int variables = 0, equality_constraints = 0, inequality_constraints = 0;
  std::string log;                        ///< Ipopt's output if IpoptSettings::capture_log
  bool retried_without_mehrotra = false;  ///< the status is the retry's (iterations and times summed)
  std::string linear_solver;              ///< the one that produced the result: "schur", "mumps", …
  std::string linear_solver_note;         ///< why schur was not used or was replaced, if it was
  std::string first_attempt_message;      ///< Ipopt's status of the Mehrotra attempt, if retried
};

struct ResidualRow {
  int row = 0;            ///< velocity coordinate
  std::string label;      ///< SharingProblem::coordinate_labels[row] or "q<row>"
  double residual = 0.0;  ///< N or N·m
};

/// What went wrong in a frame.
struct FrameDiagnostics {
  std::vector<ResidualRow> largest_residuals;           ///< largest |residual| rows, descending
  std::vector<int> muscles_at_lower, muscles_at_upper;  ///< within 1e-6 of their bounds
  std::vector<int> violated_inequalities;               ///< rows of SharingFrame::inequalities
  std::vector<int> violated_coupling;                   ///< muscles whose coupling to frame t−1 is violated
  std::vector<int> active_reserves;                     ///< |u| > 1e-6
};

struct FrameResult {
  SolveStatus status = SolveStatus::kNotSolved;  ///< of the solve this frame belongs to
  int iterations = 0;
  double objective = 0.0;                 ///< this frame's objective terms (J or the objective's unit)
  double max_equation_residual = 0.0;     ///< N or N·m
  double max_inequality_violation = 0.0;  ///< of the frame's rows (N), > 0 if violated
  double max_bound_violation = 0.0;
  double max_coupling_violation = 0.0;  ///< coupling to frame t−1 (activation units)
  double max_reserve = 0.0;             ///< max |u|
  bool within_tolerance = false;        ///< residual, rows and bounds within SolverOptions' tolerances
  bool from_fallback = false;           ///< solved per frame after a failed global solve
  FrameDiagnostics diagnostics;         ///< filled when not Optimal or not within tolerance
};

/// The NLP duals of one solve (for warm starts).
struct NlpDuals {
  Eigen::VectorXd bound_lower, bound_upper, constraints;
};

/// What became of the lexicographic refinement of the reserves (SolverOptions::refine_reserves).
enum class ReserveRefinement {
  kNotNeeded,  ///< the weighted solve was optimal, failed, or used no reserve
  kAdopted,    ///< the refined solve was optimal and is the solution
  kRejected,   ///< the refined solve was not optimal; the weighted solve is kept
};
const char* toString(ReserveRefinement r);

struct SharingSolution {
  SharingMode mode = SharingMode::kGlobal;
  SolveStatus status = SolveStatus::kNotSolved;  ///< overall: the global solve's, or the worst frame's
  double objective = 0.0;                        ///< total objective
  Eigen::MatrixXd activations;                   ///< m × frames
  Eigen::MatrixXd multipliers;                   ///< k × frames
  Eigen::MatrixXd reserves;                      ///< r × frames (u, dimensionless)
  Eigen::VectorXd minmax_bound;                  ///< z_t (MinMaxActivation only)
  std::vector<FrameResult> frames;
  std::vector<SolveReport> solves;                                          ///< 1 (global) or one per frame
  std::vector<NlpDuals> duals;                                              ///< per solve
  int variables = 0, equality_constraints = 0, inequality_constraints = 0;  ///< of the all-frames problem
  bool used_fallback = false;
  ReserveRefinement reserve_refinement = ReserveRefinement::kNotNeeded;  ///< its solves are in `solves`, last

  /// Optimal and every frame within tolerance.
  bool success() const;
  int iterations() const;     ///< summed over solves
  double seconds() const;     ///< wall time summed over solves
  double cpuSeconds() const;  ///< CPU time summed over solves
};

/// Solves the problem (validated first; throws SharingProblemError if invalid). `start`
/// (optional) gives the starting point: its activations/multipliers/reserves of the same
/// sizes, and its duals if warm_start_duals and the sizes agree.
SharingSolution solveSharing(const SharingProblem& problem, const SolverOptions& options = {},
                             const SharingSolution* start = nullptr);

/// A starting point with the given matrices (m × n, k × n, r × n; empty → default).
SharingSolution startingPoint(const Eigen::MatrixXd& activations, const Eigen::MatrixXd& multipliers = {},
                              const Eigen::MatrixXd& reserves = {});

}  // namespace girdle
