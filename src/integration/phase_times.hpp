// integration/phase_times: where the time of a step goes, as plain data, so
// that `tumble bench` (host code) can report it through the Engine.
#pragma once

namespace tumble {

// Where the time of a step goes, measured only when asked for
// (Simulation::time_phases): each phase is then fenced, so the sum is
// somewhat more than an unfenced step. Seconds, summed over `steps`.
struct PhaseTimes {
  long steps = 0;
  double integration = 0;  // kicks, drift and the displacement test
  double host_wait = 0;    // reading the rebuild flag back from the device
  double list_build = 0;   // cell grid, neighbour list, history transfer, re-ordering
  double contacts = 0;     // pair and wall contacts with gravity (one kernel in the deterministic mode)
  double health = 0;       // escape and NaN checks
};

}  // namespace tumble
