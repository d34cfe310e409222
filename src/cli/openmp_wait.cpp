// How long clod's OpenMP threads spin at a barrier before they sleep.
//
// Measured (ARCHITECTURE.md "Threads that wait"): on the shared 2-core machine the reference bed
// on 2 threads spent 79 % of its CPU samples in libgomp's spin-wait and ran 7x slower than on 1
// thread. With neither OMP_WAIT_POLICY nor GOMP_SPINCOUNT set, libgomp spins up to 300,000 rounds
// (milliseconds) at each of a step's barriers and joins; while other processes hold the other
// core, the thread that spins takes the core from its partner that still has work, so a barrier
// costs a time slice. 1,000 rounds (tens of microseconds) is libgomp's own spin count for a team
// larger than the machine: short waits still spin, long ones sleep. Results do not depend on it.
#include "cli/openmp_wait.hpp"

#include <unistd.h>

#include <cstdlib>

namespace clod::cli {

void bound_openmp_spin(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") != nullptr || std::getenv("GOMP_SPINCOUNT") != nullptr) {
    return;  // the user's choice, or this is the second start
  }
  // Setting it from a constructor or .preinit_array is too late or lost: libgomp's constructor
  // reads the environment, and the C library's initialiser resets environ before it.
  if (setenv("GOMP_SPINCOUNT", "1000", 0) != 0) {
    return;
  }
  ::execv("/proc/self/exe", argv);
  unsetenv("GOMP_SPINCOUNT");  // not started again: libgomp runs with its defaults
}

}  // namespace clod::cli
