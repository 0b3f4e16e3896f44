// app/openmp_wait: how long idle OpenMP threads spin before they sleep.
// libgomp's default (about 300000 spins) suits a machine tumble has to
// itself, and is kept there (10000 spins on 2 idle cores measured within
// this machine's noise of it). On cores shared with other work the spinning
// threads take the cores from the ones doing work: a 2-thread run of
// tests/cli/cases/tiny_blender.toml took 17.5 s with the default against
// 5.0 s with 10000 spins on 2 cores shared with two busy processes
// (benchmarks/RESULTS.md). Host only.
#pragma once

namespace tumble::app {

// True when more than a quarter of the machine's CPU time went to other
// processes over 100 ms (/proc/stat), measured before tumble starts work.
bool cores_busy_with_other_work();

// Unless the user set GOMP_SPINCOUNT or OMP_WAIT_POLICY, and only when the
// cores are busy with other work at start, sets GOMP_SPINCOUNT=10000 and
// runs this program again with the same arguments (libgomp reads its
// settings when it is loaded, before main). Returns when nothing is to be
// done or the exec failed (then the default stays).
void bound_openmp_spinning(char** argv);

}  // namespace tumble::app
