// integration/memory_estimate: see memory_estimate.hpp. The byte counts
// follow the arrays of particles/particle_state.hpp,
// contacts/neighbour_list.hpp, contacts/cell_grid.hpp, walls/ and
// walls/grid_band.hpp; tests/physics/memory_estimate_test.cpp checks the
// bound against Simulation::device_bytes.
#include "integration/memory_estimate.hpp"

#include <algorithm>
#include <cstdio>

#include "core/error.hpp"
#include "core/precision.hpp"
#include "walls/wall_spec.hpp"

namespace tumble {
namespace {

constexpr double candidates_per_particle = 14.0;
// Pairs that touch, counted from both sides: a random dense packing of
// spheres has about 6 contacts a particle (the coordination number of random
// close packing), with a margin for beds pressed harder or polydisperse.
constexpr double contacts_per_particle = 8.0;
constexpr double spare = 1.2;  // NeighbourList::grow and CellOrder keep a fifth more

std::string gib(double bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f GiB", bytes / (1024.0 * 1024.0 * 1024.0));
  return text;
}

}  // namespace

DeviceMemoryEstimate estimate_device_memory(const Model& model, bool host) {
  const double n = static_cast<double>(model.particles.size());
  const double walls = static_cast<double>(model.walls.size());
  // Four records of 4 numbers, torque, 1/I, species, id; the re-ordering's
  // permutation, its scratch (32 bytes) and its offsets by cell rank (at
  // most a fifth more than the cells, contacts/cell_order.hpp), and the cell
  // grid (cell of each particle, members, and at most 8 n + 4096 cell
  // starts).
  // Position, velocity and spin records in double, the load record, torque
  // and 1/I in the state's precision (core/precision.hpp).
  const double real = sizeof(StateReal);
  const double state = 3 * 32.0 + 4 * real + 3 * real + real + 4.0 + 8.0 + 4.0 + 32.0 + spare * 8 * 4.0 + 2 * 4.0 + 8 * 4.0;
  // Per stored entry: partner and history; in the deterministic mode a
  // half list's entry also 64 bytes of results and its place in the
  // transposed index. Per pair with a history (touching), the rebuild's
  // kept history and partner id. The half list stores half the candidates
  // and contacts; the atomic mode always uses it. (Taking the larger of the
  // two layouts whatever the backend left the bound 2.57 times what the
  // GPU's full list held in memory_estimate_test's tote, over its 2.5.)
  const bool atomic = model.accumulation == Accumulation::atomic;
  const double entry = 4.0 + 3 * real, kept = 3 * real + 8.0;
  const double list =
      uses_half_list(model.accumulation, model.pair_list, host)
          ? 0.5 * (candidates_per_particle * (entry + (atomic ? 0.0 : 8 * real + 4.0)) + contacts_per_particle * kept)
          : candidates_per_particle * entry + contacts_per_particle * kept;
  // Offsets, counts, kept offsets, row of id, transposed offsets, touch
  // bits; build positions.
  const double rows = 6 * 4.0 + 24.0;
  // History slots (walls/wall_forces.hpp), their tags, the drive torque and
  // the wall candidate mask (walls/wall_candidates.hpp).
  const double wall_history = std::min(walls, double(wall_history_slots)) * 3 * real + 8.0 + 8.0 + 4.0;
  DeviceMemoryEstimate e;
  e.particle_bytes = n * (state + spare * list + rows + wall_history) +
                     (1.0 + spare) * 4096 * 4.0;
  for (const WallInput& w : model.walls) {
    // A band block holds the 5^3 nodes of 4^3 cells at 16 bytes a node, and
    // each block of the grid has a 4-byte slot and a byte of the deep-far
    // table (walls/walls.hpp).
    const double nodes = static_cast<double>(w.phi.size());
    e.grid_bytes += nodes * (125.0 / 64.0 * 16.0 + 5.0 / 64.0) + 4.0 * 125.0 * 16.0;
  }
  return e;
}

void require_device_memory(const Model& model, const std::string& device, double free_bytes) {
  if (free_bytes <= 0) return;
  const DeviceMemoryEstimate e = estimate_device_memory(model, false);  // only a GPU's memory is checked here
  if (e.total() <= 0.9 * free_bytes) return;
  throw InputError(device + " has " + gib(free_bytes) + " free, the case needs about " + gib(e.total()) + " (" +
                   std::to_string(model.particles.size()) + " particles: " + gib(e.particle_bytes) +
                   "; wall grids: " + gib(e.grid_bytes) +
                   "); use fewer or larger particles, a coarser grid.spacing, or a CPU backend (--backend openmp)");
}

}  // namespace tumble
