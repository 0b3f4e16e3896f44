// walls/grid_band: a wall grid as the device stores it, a narrow band. The
// node box is cut into blocks of 4^3 cells; only the blocks a particle can
// touch the wall from keep their nodes, each block as its own 5^3 nodes
// (the shared faces repeated) of 16 bytes (phi and gradient in float, one
// aligned load per corner). A block whose every node lies farther than the
// band width on the free side is marked far (no particle of radius up to
// the width can touch the wall from there: trilinear interpolation never
// leaves the range of a cell's corners), one whose every node is behind the
// surface is marked solid (a particle centred there has left the free
// volume). The study's 1 mm vessel and baffle grids take 71 MiB on the
// device this way, against about 390 MiB as full float grids
// (benchmarks/RESULTS.md).
//
// Sampling reads the same float node values with the same weights in the
// same order as geometry::sample_grid on the full float grid, so the band is
// bitwise the full grid wherever it keeps nodes (tests/blender/grid_band_test).
#pragma once
#include <cstddef>
#include <vector>

#include "core/host_device.hpp"
#include "core/vec3.hpp"
#include "geometry/grid_sampling.hpp"

namespace tumble {

// One grid node on the device.
struct alignas(16) BandNode {
  float phi, gx, gy, gz;
};

inline constexpr int band_block_cells = 4;                       // cells per block and axis
inline constexpr int band_block_side = band_block_cells + 1;     // nodes per block and axis
inline constexpr int band_block_nodes = band_block_side * band_block_side * band_block_side;
inline constexpr int band_far = -1;    // block slot: every node > band width
inline constexpr int band_solid = -2;  // block slot: every node < 0

// Blocks per axis of a node box: cells 0 .. n-2, band_block_cells per block.
TUMBLE_HD int band_blocks_along(int nodes) { return (nodes - 2) / band_block_cells + 1; }

// Linear index of the block holding cell c (i fastest).
TUMBLE_HD long long band_block_of(const int blocks[3], const geometry::GridCell& c) {
  return c.i / band_block_cells +
         static_cast<long long>(blocks[0]) * (c.j / band_block_cells + static_cast<long long>(blocks[1]) * (c.k / band_block_cells));
}

// The sample at cell c from the nodes of its block (band_block_nodes of them).
TUMBLE_HD geometry::GridSample sample_band_block(const geometry::GridCell& c, const BandNode* block) {
  geometry::GridSample s{0.0, {0.0, 0.0, 0.0}, c.inside};
  const int li = c.i % band_block_cells, lj = c.j % band_block_cells, lk = c.k % band_block_cells;
  int idx[8];
  double w[8];
  for (int q = 0; q < 8; ++q) {
    idx[q] = (li + (q & 1)) + band_block_side * ((lj + ((q >> 1) & 1)) + band_block_side * (lk + ((q >> 2) & 1)));
    w[q] = geometry::corner_weight(c, q);
  }
  for (int q = 0; q < 8; ++q) s.phi += w[q] * block[idx[q]].phi;
  for (int q = 0; q < 8; ++q) {
    s.gradient.x += w[q] * block[idx[q]].gx;
    s.gradient.y += w[q] * block[idx[q]].gy;
    s.gradient.z += w[q] * block[idx[q]].gz;
  }
  return s;
}

// A grid's band on the host, ready to copy: per block its slot (band_far,
// band_solid, or the index of its node set in `nodes`).
struct GridBand {
  int blocks[3] = {0, 0, 0};
  std::vector<int> slot;
  std::vector<BandNode> nodes;  // band_block_nodes per kept block
};

// Per block of `band` (index as GridBand::slot): 1 when the block and its
// 26 neighbours are all marked far, a neighbour beyond the node box
// counting as far unless the grid contains (leaving it is an escape).
std::vector<unsigned char> deep_far_blocks(const GridBand& band, bool containment);

// The band of a grid (node values and xyz-interleaved gradients in double,
// rounded to float here) that keeps every block a particle of radius up to
// `band_width` can touch the wall from. Throws InputError for sizes that do
// not match the shape, a negative width, or more than 2^31 blocks or nodes.
GridBand build_grid_band(const geometry::GridShape& g, const std::vector<double>& phi,
                         const std::vector<double>& grad, double band_width);

}  // namespace tumble
