#pragma once

#include <cstdio>
#include <cstdlib>

/// Always-on check of an internal invariant (not of user input, which gets a
/// proper error message). Prints the condition, file and line, then aborts.
#define SPATULA_DEMAND(cond)                                                  \
  do {                                                                        \
    if (!(cond)) {                                                            \
      std::fprintf(stderr, "spatula: internal invariant failed: %s at %s:%d\n", \
                   #cond, __FILE__, __LINE__);                                \
      std::abort();                                                           \
    }                                                                         \
  } while (false)
