#pragma once

// How many threads the BLAS under Ipopt's MUMPS may use.
//
// Debian's libblas.so.3 is OpenBLAS when it is installed, and OpenBLAS
// starts one thread per core. The planner's factorisations are small (a
// few thousand rows): a second thread shaves 5-10 % off a lone plan by
// taking the other core, which makes "one core" figures untrue, and with
// `spatula run --jobs N` it oversubscribes the cores the trials share.

namespace spatula::planner {

/// Sets the BLAS thread count to `threads` when the BLAS in this process is
/// OpenBLAS (found at run time; nothing is linked for it) and the user has
/// not chosen one (OPENBLAS_NUM_THREADS, OMP_NUM_THREADS unset). Returns
/// the BLAS's thread count afterwards, or 0 if the BLAS is not OpenBLAS.
int LimitBlasThreads(int threads);

/// The BLAS's thread count, or 0 if it is not OpenBLAS.
int BlasThreads();

}  // namespace spatula::planner
