// integration/run_figures: the figures a Simulation keeps about its own run
// (step counters, where the time of a step goes, the cost of each force
// stage), as plain data, so that host code (the run loops, `tumble bench`)
// reads them through the Engine in the same types.
#pragma once

namespace tumble {

// The time loop's counters.
struct StepCounters {
  long steps = 0;
  long list_builds = 0;
  long reorders = 0;
  // Wall contact steps that found every history slot of their particle
  // taken (walls/wall_forces.hpp): their tangential history restarted at zero.
  long wall_history_lost = 0;
  // Markings of the wall candidate masks (walls/wall_candidates.hpp): one
  // per list build, and more where the body turned too far for them.
  long wall_markings = 0;
};

// Seconds for one evaluation of each force stage, averaged over a few
// fenced repeats (Simulation::profile_forces; benchmarks).
struct ForceProfile {
  double pair_seconds = 0;   // particle-particle contacts with gravity
  double wall_seconds = 0;   // wall contacts
  double build_seconds = 0;  // one neighbour-list rebuild without re-ordering
};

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
