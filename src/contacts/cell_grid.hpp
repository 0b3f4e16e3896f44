// contacts/cell_grid: a uniform grid of cubic cells over the particles' bounding
// box, rebuilt with the neighbour list. Gives each particle its cell and each
// cell its particles in ascending index order, so that everything built from
// it (the re-ordering permutation, the neighbour list) is deterministic
// whatever the number of threads. Cost linear in the particle count.
#pragma once
#include <Kokkos_Core.hpp>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "contacts/box_bounds.hpp"
#include "core/device_fill.hpp"
#include "particles/particle_state.hpp"

namespace tumble {

// Sorts v(begin) .. v(end - 1) ascending, in place, by insertion: the runs
// this sorts (a cell's particles, a particle's entries in the transposed
// neighbour index) are a few elements long, and filling them with atomics
// left them in an order that depends on thread timing.
template <class View>
KOKKOS_INLINE_FUNCTION void sort_short_run(const View& v, int begin, int end) {
  for (int a = begin + 1; a < end; ++a) {
    const auto value = v(a);
    int b = a - 1;
    while (b >= begin && v(b) > value) {
      v(b + 1) = v(b);
      --b;
    }
    v(b + 1) = value;
  }
}

struct CellGridShape {
  double origin[3];
  double inv_cell;
  int n[3];
};

template <class Space>
class CellGrid {
 public:
  using Ints = Kokkos::View<int*, Space>;

  CellGridShape shape{};
  Box box{};            // the particles' bounding box at the last binning
  Ints cell_of;         // cell of each particle
  Ints cell_start;      // n_cells + 1 offsets into cell_particles
  Ints cell_particles;  // particle indices, grouped by cell, ascending in each

  int cells() const { return shape.n[0] * shape.n[1] * shape.n[2]; }

 private:
  // Scratch kept between builds: device allocations are synchronous and
  // slow on a GPU, and a list is rebuilt every few tens of steps.
  Ints counts_;

 public:

  // cell_size must be at least the largest interaction cutoff (2 R_max + skin).
  void bin(const ParticleState<Space>& p, double cell_size) {
    const int n = p.n;
    const auto x = p.pos;
    box = particle_box<Space>(x, n);  // the one wait for the device in a binning
    const double* lo = box.lo;
    const double* hi = box.hi;
    double size = cell_size;
    // A grid much larger than the particle count means particles far apart
    // (a few escaping); grow the cells rather than the memory.
    for (;;) {
      long long total = 1;
      for (int k = 0; k < 3; ++k) {
        if (!std::isfinite(lo[k]) || !std::isfinite(hi[k]))
          throw std::runtime_error("cell grid: particle positions are not finite");
        shape.n[k] = std::max(1, static_cast<int>(std::floor((hi[k] - lo[k]) / size)) + 1);
        total *= shape.n[k];
      }
      if (total <= 8LL * n + 4096) break;
      size *= 1.5;
    }
    for (int k = 0; k < 3; ++k) shape.origin[k] = lo[k];
    shape.inv_cell = 1.0 / size;

    const int nc = cells();
    if (static_cast<int>(cell_of.extent(0)) < n) cell_of = Ints("tumble::CellGrid::cell_of", n);
    if (static_cast<int>(cell_particles.extent(0)) < n) cell_particles = Ints("tumble::CellGrid::cell_particles", n);
    if (static_cast<int>(cell_start.extent(0)) < nc + 1) cell_start = Ints("tumble::CellGrid::cell_start", nc + 1);
    if (static_cast<int>(counts_.extent(0)) < nc) counts_ = Ints("tumble::CellGrid::counts", nc);
    const Ints counts = counts_;
    fill_rows(counts, nc, 0);

    const CellGridShape s = shape;
    const auto cell_of_ = cell_of;
    Kokkos::parallel_for(
        "tumble::CellGrid::assign", Kokkos::RangePolicy<Space>(0, n), KOKKOS_LAMBDA(int i) {
          int c[3];
          for (int k = 0; k < 3; ++k) {
            int ck = static_cast<int>((x(i, k) - s.origin[k]) * s.inv_cell);
            c[k] = ck < 0 ? 0 : (ck >= s.n[k] ? s.n[k] - 1 : ck);
          }
          const int cell = c[0] + s.n[0] * (c[1] + s.n[1] * c[2]);
          cell_of_(i) = cell;
          Kokkos::atomic_add(&counts(cell), 1);
        });
    const auto start = cell_start;
    Kokkos::parallel_scan(
        "tumble::CellGrid::offsets", Kokkos::RangePolicy<Space>(0, nc),
        KOKKOS_LAMBDA(int c, int& partial, bool final) {
          if (final) start(c) = partial;
          partial += counts(c);
          if (final && c == nc - 1) start(nc) = partial;
        });
    fill_rows(counts, nc, 0);
    const auto members = cell_particles;
    Kokkos::parallel_for(
        "tumble::CellGrid::fill", Kokkos::RangePolicy<Space>(0, n), KOKKOS_LAMBDA(int i) {
          const int cell = cell_of_(i);
          members(start(cell) + Kokkos::atomic_fetch_add(&counts(cell), 1)) = i;
        });
    // The atomic fill order depends on thread timing; sorting each (small)
    // cell restores a deterministic order.
    Kokkos::parallel_for(
        "tumble::CellGrid::sort_cells", Kokkos::RangePolicy<Space>(0, nc),
        KOKKOS_LAMBDA(int c) { sort_short_run(members, start(c), start(c + 1)); });
  }
};

}  // namespace tumble
