#pragma once

// A dense solver for Ipopt's augmented (KKT) system, for NLPs of a few dozen
// variables with many inequality rows: the condensed segments
// (planner/condensed_nlp.h), 31 variables and up to a few hundred rows.
//
// MUMPS treats that system as sparse, of dimension n + 2 m_d + m_c (about
// 640 for a scoop), and took about 5 ms per factorisation, half of each
// condensed solve. Eliminating the slacks and the inequality multipliers
// leaves a dense symmetric system of dimension n + m_c (43 for a scoop),
// factorised by LAPACK's Bunch-Kaufman (dsytrf); its inertia is the full
// system's, by Sylvester's law, less the m_d negative eigenvalues of the
// eliminated inequality block. Ipopt's own time per scoop iteration, the
// products that build the dense copies included, went from about 5.5 ms to
// about 2 ms.
//
// Ipopt takes such a solver through its "custom" linear solver, whose
// interface (AugSystemSolver, AlgorithmBuilder) Debian's coinor-libipopt-dev
// does not declare in the headers it installs. third_party/ipopt-3.11.9
// holds AugSystemSolver's from the same release, and those of the triplet
// matrices (GenTMatrix, SymTMatrix) whose values the solver reads
// (dense_kkt.cc declares the part of AlgorithmBuilder it uses), so the dense
// solver is built only against Ipopt 3.11.9 (CMake checks the version);
// elsewhere DenseKktAvailable() is false and every solve uses MUMPS.

namespace Ipopt {
class IpoptApplication;
class TNLP;
}  // namespace Ipopt

namespace spatula::planner {

/// True when this build has the dense KKT solver.
bool DenseKktAvailable();

/// Runs `app` (initialised, with linear_solver set to "custom") on `tnlp`
/// with the dense KKT solver; returns Ipopt's ApplicationReturnStatus
/// (Invalid_Option when !DenseKktAvailable()).
int OptimizeWithDenseKkt(Ipopt::IpoptApplication& app, Ipopt::TNLP* tnlp);

}  // namespace spatula::planner
