// SchurKktSolver inside Ipopt. Debian's Ipopt 3.11 cannot take a linear solver object, but
// it lets a program supply the four routines of HSL's MA27 interface (LSL_setMA27), which it
// then calls for `linear_solver ma27`. This bridge supplies them: analysis, factorisation with
// the inertia, and back-solves are SchurKktSolver's; the MA27 work arrays only carry a handle.
//
// Consequences, said plainly: in a girdle process `linear_solver ma27` is SchurKktSolver, not
// HSL's MA27 (Debian ships no HSL). Like MUMPS here, it is not for two threads at once.
#pragma once

namespace girdle {

/// The value of Ipopt's `linear_solver` that selects SchurKktSolver once installed.
inline constexpr const char* kSchurIpoptSolverName = "ma27";

/// Supplies the MA27 routines to Ipopt (idempotent).
void installSchurKktSolver();

/// Frees the solvers Ipopt created through the bridge; call after each Ipopt solve.
void releaseSchurKktSolvers();

/// How many of the factorisations since the last release were not applicable (the matrix did
/// not have the diagonal primal block) and the reason of the last one.
int schurNotApplicableCount();
const char* schurNotApplicableReason();

}  // namespace girdle
