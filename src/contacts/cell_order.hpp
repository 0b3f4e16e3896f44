// contacts/cell_order: the order particles are re-arranged in, so that
// particles close in space are close in memory. Cells are visited along a
// Morton (Z-order) curve, which keeps neighbours in all three directions
// near each other, unlike the row-major cell index (whose +z neighbour lies
// a whole layer of cells away). Within a cell, particles keep their current
// order (the cell grid lists them ascending). Deterministic whatever the
// thread count.
//
// How: each cell's place on the curve among the grid's cells (its Morton
// rank, counted in closed form), then a counting sort of the cells' member
// lists by that rank: three kernels and a scan, no sort and no allocation
// once the scratch has grown. Why: the earlier general sort of one 64-bit
// key a particle (Kokkos::sort, which allocates its bins and waits for the
// device several times) made a list build with re-ordering cost about 1.6
// ms more than one without, 9 us a step of the study case on an H100
// (2026-12-22, benchmarks/RESULTS.md). The order is the one that sort gave
// (cells by Morton code, ties by index), to the bit.
#pragma once
#include <Kokkos_Core.hpp>
#include <algorithm>
#include <cstdint>
#include <string>

#include "contacts/cell_grid.hpp"

namespace tumble {

// Spreads the low 10 bits of v so that two zero bits separate each.
KOKKOS_INLINE_FUNCTION std::uint64_t spread_by_three(std::uint64_t v) {
  v &= 0x3ffu;
  v = (v | (v << 16)) & 0x30000ffull;
  v = (v | (v << 8)) & 0x300f00full;
  v = (v | (v << 4)) & 0x30c30c3ull;
  v = (v | (v << 2)) & 0x9249249ull;
  return v;
}

// The Morton code of cell (x, y, z): bits interleaved x, y, z from the
// lowest, so that ordering by code visits the octants of every node in
// the order (x, y, z) = (0,0,0), (1,0,0), (0,1,0), ... (1,1,1).
KOKKOS_INLINE_FUNCTION std::uint64_t morton_code(int x, int y, int z) {
  return spread_by_three(x) | (spread_by_three(y) << 1) | (spread_by_three(z) << 2);
}

// Bits a cell coordinate needs on the curve: the least b with 2^b >= every
// extent (0 for a grid of one cell).
inline int morton_bits(const int n[3]) {
  const int most = std::max({n[0], n[1], n[2]});
  int bits = 0;
  while ((1 << bits) < most) ++bits;
  return bits;
}

// Cells of the grid [0, n0) x [0, n1) x [0, n2) with a Morton code below
// cell (x, y, z)'s: walking down the octree from the root, at each level
// the cells of the grid inside the node's octants that come before the
// cell's own octant (each such octant a box clipped by the grid, counted
// as a product of three lengths). A bijection of the grid's cells onto 0
// .. cells - 1 that orders them as their codes do.
KOKKOS_INLINE_FUNCTION long long morton_rank(int x, int y, int z, const int n[3], int bits) {
  const int c[3] = {x, y, z};
  long long rank = 0;
  for (int level = bits - 1; level >= 0; --level) {
    const int size = 1 << level;
    int base[3], bit[3];
    for (int a = 0; a < 3; ++a) {
      base[a] = (c[a] >> (level + 1)) << (level + 1);
      bit[a] = (c[a] >> level) & 1;
    }
    const int digit = bit[0] | (bit[1] << 1) | (bit[2] << 2);
    for (int o = 0; o < digit; ++o) {
      long long cells = 1;
      for (int a = 0; a < 3; ++a) {
        const int lo = base[a] + ((o >> a) & 1) * size;
        const int hi = lo + size < n[a] ? lo + size : n[a];
        cells *= hi > lo ? hi - lo : 0;
      }
      rank += cells;
    }
  }
  return rank;
}

// A cell's place in the re-ordering: its Morton rank, or (a grid over 1024
// cells an axis) its row-major index.
struct CellRank {
  CellGridShape g;
  bool morton;
  int bits;
  KOKKOS_INLINE_FUNCTION int operator()(int cell) const {
    if (!morton) return cell;
    const int x = cell % g.n[0], y = (cell / g.n[0]) % g.n[1], z = cell / (g.n[0] * g.n[1]);
    return static_cast<int>(morton_rank(x, y, z, g.n, bits));
  }
};

template <class Space>
class CellOrder {
 public:
  using Ints = Kokkos::View<int*, Space>;

  // order(a) = index of the particle that goes to position a, for the
  // particles binned in `grid`. The Morton code needs at most 1024 cells an
  // axis; larger grids fall back to the row-major cell index.
  void operator()(const CellGrid<Space>& grid, const Ints& order) {
    const CellGridShape g = grid.shape;
    const int nc = grid.cells();
    const bool morton = g.n[0] <= 1024 && g.n[1] <= 1024 && g.n[2] <= 1024;
    const int bits = morton ? morton_bits(g.n) : 0;
    if (static_cast<int>(by_rank_.extent(0)) < nc + 1) by_rank_ = Ints("tumble::CellOrder::by_rank", nc + 1 + nc / 5);
    const Ints by_rank = by_rank_;
    const Ints start = grid.cell_start, members = grid.cell_particles;
    const CellRank rank_of{g, morton, bits};
    Kokkos::parallel_for(
        "tumble::CellOrder::counts", Kokkos::RangePolicy<Space>(0, nc),
        KOKKOS_LAMBDA(int cell) { by_rank(rank_of(cell)) = start(cell + 1) - start(cell); });
    // In place: each rank's count is read before its offset is written.
    Kokkos::parallel_scan(
        "tumble::CellOrder::offsets", Kokkos::RangePolicy<Space>(0, nc),
        KOKKOS_LAMBDA(int r, int& partial, bool final) {
          const int count = by_rank(r);
          if (final) by_rank(r) = partial;
          partial += count;
        });
    Kokkos::parallel_for(
        "tumble::CellOrder::order", Kokkos::RangePolicy<Space>(0, nc), KOKKOS_LAMBDA(int cell) {
          const int first = by_rank(rank_of(cell));
          for (int a = start(cell); a < start(cell + 1); ++a) order(first + a - start(cell)) = members(a);
        });
  }

  std::size_t bytes() const { return by_rank_.extent(0) * sizeof(int); }

 private:
  Ints by_rank_;  // per Morton rank: the cell's count, then its first place
};

}  // namespace tumble
