#pragma once

namespace clod::cli {

/// Bounds how long the OpenMP threads spin at a barrier before they sleep (GOMP_SPINCOUNT=1000)
/// when the user set neither OMP_WAIT_POLICY nor GOMP_SPINCOUNT. libgomp reads them only when it
/// is loaded, before main, so this starts clod again (the same argv) with the variable set; it
/// returns when nothing was to be done or the new start failed. Call it first in main.
void bound_openmp_spin(char** argv);

}  // namespace clod::cli
