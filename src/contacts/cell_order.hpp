// contacts/cell_order: the order particles are re-arranged in, so that
// particles close in space are close in memory. Cells are visited along a
// Morton (Z-order) curve, which keeps neighbours in all three directions
// near each other, unlike the row-major cell index (whose +z neighbour lies
// a whole layer of cells away). Within a cell, particles keep their current
// order. The sort key is unique (it ends with the particle index), so the
// order is deterministic whatever the thread count.
#pragma once
#include <Kokkos_Core.hpp>
#include <Kokkos_Sort.hpp>
#include <cstdint>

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

// order(a) = index of the particle that goes to position a.
template <class Space>
void spatial_order(const CellGrid<Space>& grid, int n, const Kokkos::View<int*, Space>& order) {
  constexpr int index_bits = 34;  // up to 1.7e10 particles
  const CellGridShape g = grid.shape;
  // A Morton code needs at most 1024 cells per axis here; larger grids fall
  // back to the row-major cell index.
  const bool morton = g.n[0] <= 1024 && g.n[1] <= 1024 && g.n[2] <= 1024;
  Kokkos::View<std::uint64_t*, Space> keys("tumble::CellOrder::keys", n);
  const auto cell_of = grid.cell_of;
  Kokkos::parallel_for(
      "tumble::CellOrder::keys", Kokkos::RangePolicy<Space>(0, n), KOKKOS_LAMBDA(int i) {
        const std::uint64_t c = static_cast<std::uint64_t>(cell_of(i));
        std::uint64_t key = c;
        if (morton) {
          const std::uint64_t cx = c % g.n[0], cy = (c / g.n[0]) % g.n[1], cz = c / (std::uint64_t(g.n[0]) * g.n[1]);
          key = spread_by_three(cx) | (spread_by_three(cy) << 1) | (spread_by_three(cz) << 2);
        }
        keys(i) = (key << index_bits) | static_cast<std::uint64_t>(i);
      });
  Kokkos::sort(keys);
  const std::uint64_t mask = (std::uint64_t(1) << index_bits) - 1;
  Kokkos::parallel_for(
      "tumble::CellOrder::order", Kokkos::RangePolicy<Space>(0, n),
      KOKKOS_LAMBDA(int a) { order(a) = static_cast<int>(keys(a) & mask); });
}

}  // namespace tumble
