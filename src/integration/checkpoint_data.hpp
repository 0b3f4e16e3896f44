// integration/checkpoint_data: host copies of a Simulation's state, plain
// data (no Kokkos), so output and checkpoint files can be written by the
// host-only io layer.
#pragma once
#include <cstdint>
#include <vector>

#include "particles/state_arrays.hpp"

namespace tumble {

// Host copy of the particle state for output, in the simulation's current order.
struct HostParticles {
  int n = 0;
  std::vector<double> x, v, w, force, torque;  // n * 3
  std::vector<double> radius;
  std::vector<int> material, species;
  std::vector<std::int64_t> id;
};

// Everything needed to continue a run bitwise, as named arrays: every
// particle field of particles/particle_state.hpp's table (forces included:
// the next step starts with a half kick), the neighbour list exactly as
// built with its history (contacts/neighbour_list.hpp names its arrays),
// the wall-contact history (walls/wall_forces.hpp), and the counters.
struct SimulationCheckpoint {
  int n = 0;
  StateArrays arrays;
  double time = 0.0;
  long step = 0;
  long list_builds = 0;
};

}  // namespace tumble
