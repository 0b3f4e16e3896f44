// app/openmp_wait: how long idle OpenMP threads spin before they sleep.
// libgomp's default (about 300000 spins) suits a machine tumble has to
// itself; on shared cores (CI machines, a workstation running other jobs)
// the spinning threads take the cores from the ones doing work, and a
// 2-thread run measured 3.5 times slower than with a short spin (17.5 s
// against 5.9 s for tests/cli/cases/tiny_blender.toml on 2 cores shared with
// two busy processes; the same on an idle machine, 2.6 s; RESULTS.md).
// Host only.
#pragma once

namespace tumble::app {

// Unless the user set GOMP_SPINCOUNT or OMP_WAIT_POLICY, sets
// GOMP_SPINCOUNT=10000 and runs this program again with the same arguments
// (libgomp reads its settings when it is loaded, before main). Returns only
// when nothing is to be done or the exec failed (then the default stays).
void bound_openmp_spinning(char** argv);

}  // namespace tumble::app
