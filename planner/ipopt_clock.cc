#include "planner/ipopt_clock.h"

#ifndef SPATULA_IPOPT_CLOCK

namespace spatula::planner {

bool IpoptClockIsCheap() { return false; }

}  // namespace spatula::planner

#else

#include <dlfcn.h>

#include <chrono>

#include <IpUtils.hpp>

namespace Ipopt {

// Declared in IpUtils.hpp; libipopt's own definitions call getrusage.
Number CpuTime() {
  static const auto first = std::chrono::steady_clock::now();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - first).count();
}

Number SysTime() { return 0.0; }

}  // namespace Ipopt

namespace spatula::planner {

bool IpoptClockIsCheap() {
  // The definition the dynamic linker gives every caller, libipopt's too.
  // (Number (*)() converted to void* is conditionally-supported; GCC and
  // Clang support it, as dlsym's contract needs.)
  void* const global = dlsym(RTLD_DEFAULT, "_ZN5Ipopt7CpuTimeEv");
  return global != nullptr && global == reinterpret_cast<void*>(&Ipopt::CpuTime) &&
         dlsym(RTLD_DEFAULT, "_ZN5Ipopt7SysTimeEv") == reinterpret_cast<void*>(&Ipopt::SysTime);
}

}  // namespace spatula::planner

#endif
