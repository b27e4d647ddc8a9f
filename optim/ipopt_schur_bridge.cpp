#include "optim/ipopt_schur_bridge.hpp"

#include <HSLLoader.h>

#include <algorithm>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "optim/schur_kkt_solver.hpp"

namespace girdle {
namespace {

// Solvers created by analyses since the last release; handle = index + 1, kept in the MA27
// arrays Ipopt passes back (IKEEP to the factorisation, IW to the back-solve).
std::vector<std::unique_ptr<SchurKktSolver>>& registry() {
  static std::vector<std::unique_ptr<SchurKktSolver>> solvers;
  return solvers;
}
int not_applicable_count = 0;
std::string not_applicable_reason;

SchurKktSolver* lookup(int handle) {
  auto& r = registry();
  return handle >= 1 && handle <= static_cast<int>(r.size()) ? r[handle - 1].get() : nullptr;
}

// MA27 INFO(1) values Ipopt distinguishes: 0 success, 3 singular, anything else an error.
constexpr int kSuccess = 0, kSingular = 3, kError = -1;

void analyse(ipfint* n, ipfint* nz, const ipfint* irn, const ipfint* icn, ipfint*, ipfint*, ipfint* ikeep, ipfint*,
             ipfint* nsteps, ipfint* iflag, ipfint*, double*, ipfint* info, double* ops) {
  std::fill(info, info + 20, 0);
  *nsteps = 1;
  *ops = 0.0;
  try {
    std::vector<int> rows(irn, irn + *nz), cols(icn, icn + *nz);
    for (int& r : rows) --r;  // MA27 indices are 1-based
    for (int& c : cols) --c;
    registry().push_back(std::make_unique<SchurKktSolver>(*n, rows, cols));
    ikeep[0] = static_cast<int>(registry().size());
    info[4] = std::max(*nz, 1);  // real workspace: the values only
    info[5] = 1;                 // integer workspace: the handle
  } catch (const std::exception& e) {
    info[0] = kError;
    not_applicable_reason = e.what();
  }
  *iflag = info[0];
}

void factorise(ipfint*, ipfint* nz, const ipfint*, const ipfint*, double* a, ipfint*, ipfint* iw, ipfint*,
               ipfint* ikeep, ipfint*, ipfint* maxfrt, ipfint*, ipfint*, double*, ipfint* info) {
  std::fill(info, info + 20, 0);
  *maxfrt = 1;
  SchurKktSolver* s = lookup(ikeep[0]);
  if (!s) {
    info[0] = kError;
    return;
  }
  iw[0] = ikeep[0];
  switch (s->factorize({a, static_cast<std::size_t>(*nz)})) {
    case SchurKktSolver::Status::kOk: info[14] = s->negativeEigenvalues(); break;
    case SchurKktSolver::Status::kSingular:
      info[0] = kSingular;
      info[1] = s->dimension() - 1;  // rank (an estimate; Ipopt only needs "singular")
      break;
    case SchurKktSolver::Status::kNotApplicable:
      // Reported as singular, not as an error: Ipopt then adds δ_w, which gives a variable
      // without curvature its positive diagonal (Ipopt 3.11 crashes on a linear-solver error
      // inside its restoration phase).
      info[0] = kSingular;
      info[1] = s->dimension() - 1;
      ++not_applicable_count;
      not_applicable_reason = s->reason();
      break;
  }
}

void backsolve(ipfint* n, double*, ipfint*, ipfint* iw, ipfint*, double*, ipfint*, double* rhs, ipfint*, ipfint*,
               ipfint*, double*) {
  const SchurKktSolver* s = lookup(iw[0]);
  if (!s) {
    std::fill(rhs, rhs + *n, std::numeric_limits<double>::quiet_NaN());
    return;
  }
  try {
    s->solve({rhs, static_cast<std::size_t>(*n)});
  } catch (const std::exception&) {  // no factorisation: Ipopt sees a failed solve, not an exception
    std::fill(rhs, rhs + *n, std::numeric_limits<double>::quiet_NaN());
  }
}

void defaults(ipfint* icntl, double* cntl) {
  std::fill(icntl, icntl + 30, 0);
  std::fill(cntl, cntl + 5, 0.0);
}

}  // namespace

void installSchurKktSolver() {
  static const bool installed = [] {
    LSL_setMA27(&analyse, &factorise, &backsolve, &defaults);
    return true;
  }();
  (void)installed;
}

void releaseSchurKktSolvers() {
  registry().clear();
  not_applicable_count = 0;
}

int schurNotApplicableCount() { return not_applicable_count; }
const char* schurNotApplicableReason() { return not_applicable_reason.c_str(); }

}  // namespace girdle
