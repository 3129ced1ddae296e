#include "planner/blas_threads.h"

#include <dlfcn.h>

#include <cstdlib>

namespace spatula::planner {
namespace {

using SetThreads = void (*)(int);
using GetThreads = int (*)();

GetThreads Getter() { return reinterpret_cast<GetThreads>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads")); }

}  // namespace

int LimitBlasThreads(int threads) {
  const auto set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
  if (set == nullptr || Getter() == nullptr) return 0;
  if (std::getenv("OPENBLAS_NUM_THREADS") == nullptr && std::getenv("OMP_NUM_THREADS") == nullptr) set(threads);
  return BlasThreads();
}

int BlasThreads() {
  const GetThreads get = Getter();
  return get != nullptr ? get() : 0;
}

}  // namespace spatula::planner
