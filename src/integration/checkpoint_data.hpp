// integration/checkpoint_data: host copies of a Simulation's state, plain
// data (no Kokkos), so output and checkpoint files can be written by the
// host-only io layer.
#pragma once
#include <cstdint>
#include <vector>

namespace tumble {

// Host copy of the particle state, in the simulation's current order.
struct HostParticles {
  int n = 0;
  std::vector<double> x, v, w, force, torque;  // n * 3
  std::vector<double> radius;
  std::vector<int> material, species;
  std::vector<std::int64_t> id;
};

// Everything needed to continue a run bitwise: particles in their current
// order (forces included: the next step starts with a half kick), the
// neighbour list exactly as built, both histories and the counters.
struct SimulationCheckpoint {
  HostParticles particles;
  std::vector<double> rolling, inv_mass, inv_inertia;
  std::vector<int> list_offsets, list_partners;
  std::vector<double> list_history, x_at_build, wall_history;
  double time = 0.0;
  long step = 0;
  long list_builds = 0;
};

}  // namespace tumble
