// walls/walls: the solid boundaries particles touch: infinite planes and
// signed-distance grids (the blender vessel and baffle, built by geometry/).
// Walls marked `rotating` turn rigidly with the blender body: particles are
// taken into the body frame to query them, normals and forces come back to
// the lab frame, and the wall velocity at the contact is omega a x (x - c).
#pragma once
#include <Kokkos_Core.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "walls/wall_spec.hpp"

namespace tumble {

template <class Space>
struct WallSet {
  Kokkos::View<WallSpec*, Space> specs;
  // All grids' node values and gradients, concatenated, in single
  // precision: half the memory and traffic of double, and near the surface,
  // where contacts read it, phi is small so its float rounding is about
  // 1e-7 of a millimetre-sized value (1e-10 m), far below any overlap.
  Kokkos::View<float*, Space> phi;
  Kokkos::View<float*, Space> grad;
  // Per block of grid cells, a lower bound of phi over the block (the
  // minimum of its nodes, rounded down to float): trilinear interpolation
  // never goes below its nodes, so a particle in a block whose bound
  // exceeds its radius cannot touch that wall (walls/wall_forces.hpp).
  Kokkos::View<float*, Space> block_bound;
  int count = 0;
};

// Cells per axis of a lower-bound block: 4 cells of the 0.2-radius grids
// of the study are 0.8 radii, so most particles of a bed are skipped, and
// the table is 1/64 of the grid.
inline constexpr int wall_block_cells = 4;

// The lower-bound table of one grid (host) from the node values as the
// device stores them: blocks per axis into `blocks`, bounds appended to `out`.
inline void append_block_bounds(const geometry::GridShape& g, const float* phi, int blocks[3], std::vector<float>& out) {
  const int b = wall_block_cells;
  for (int a = 0; a < 3; ++a) blocks[a] = (g.n[a] - 2) / b + 1;  // cells 0..n-2
  const std::size_t first = out.size();
  out.resize(first + std::size_t(blocks[0]) * blocks[1] * blocks[2]);
  for (int bk = 0; bk < blocks[2]; ++bk)
    for (int bj = 0; bj < blocks[1]; ++bj)
      for (int bi = 0; bi < blocks[0]; ++bi) {
        float m = std::numeric_limits<float>::max();
        // Nodes of the block's cells: cell c spans nodes c and c + 1.
        for (int k = bk * b; k <= std::min(bk * b + b, g.n[2] - 1); ++k)
          for (int j = bj * b; j <= std::min(bj * b + b, g.n[1] - 1); ++j)
            for (int i = bi * b; i <= std::min(bi * b + b, g.n[0] - 1); ++i)
              m = std::min(m, phi[geometry::grid_node_index(g, i, j, k)]);
        out[first + bi + std::size_t(blocks[0]) * (bj + std::size_t(blocks[1]) * bk)] = m;
      }
}

}  // namespace tumble
