// integration/memory_estimate: an upper bound of the device memory a
// Simulation of a model will hold (Simulation::device_bytes), computed from
// the model before anything is allocated, so that a case too large for a
// GPU is refused with its size and what to change instead of failing in an
// allocation half-way through setting up (issue 11). Plain: no Kokkos.
#pragma once
#include <string>

#include "model/model.hpp"

namespace tumble {

struct DeviceMemoryEstimate {
  double particle_bytes = 0;  // particle state, neighbour list, wall histories, cell grid
  double grid_bytes = 0;      // the grid walls' narrow bands, bounded by every block kept
  double total() const { return particle_bytes + grid_bytes; }
};

// The bound assumes at most 14 neighbour-list candidates per particle (a
// dense packing with the default skin of 0.2 diameters has 8 to 10;
// benchmarks/RESULTS.md), the list's 20 % spare and its rebuild buffers,
// and for each grid wall every block of its band kept; the list layout is
// the one the model gets on a host backend (`host`) or a GPU
// (model/accumulation.hpp).
DeviceMemoryEstimate estimate_device_memory(const Model& model, bool host);

// Throws InputError "<device> has X GiB free, the case needs about Y GiB
// (...)" when the GPU estimate exceeds 90 % of `free_bytes`; nothing is checked
// when `free_bytes` is 0 (unknown: the host backends, whose memory is
// checked where the particles are made).
void require_device_memory(const Model& model, const std::string& device, double free_bytes);

}  // namespace tumble
