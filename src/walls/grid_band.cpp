// walls/grid_band: building the band of one grid on the host.
#include "walls/grid_band.hpp"

#include <algorithm>
#include <climits>
#include <limits>
#include <string>

#include "core/error.hpp"

namespace tumble {

GridBand build_grid_band(const geometry::GridShape& g, const std::vector<double>& phi,
                         const std::vector<double>& grad, double band_width) {
  if (!geometry::grid_usable(g)) throw InputError("wall grid: fewer than 2 nodes on an axis or spacing <= 0");
  const auto nodes = static_cast<std::size_t>(geometry::grid_node_count(g));
  if (phi.size() != nodes || grad.size() != 3 * nodes)
    throw InputError("wall grid: " + std::to_string(phi.size()) + " values and " + std::to_string(grad.size()) +
                     " gradient components for " + std::to_string(nodes) + " nodes");
  if (!(band_width >= 0.0)) throw InputError("wall grid: band width must be >= 0");
  GridBand band;
  std::size_t blocks = 1;
  for (int a = 0; a < 3; ++a) {
    band.blocks[a] = band_blocks_along(g.n[a]);
    blocks *= static_cast<std::size_t>(band.blocks[a]);
  }
  if (blocks > static_cast<std::size_t>(INT_MAX)) throw InputError("wall grid: more than 2^31 blocks");
  band.slot.assign(blocks, band_far);
  std::vector<BandNode> block(band_block_nodes);
  for (int bk = 0; bk < band.blocks[2]; ++bk)
    for (int bj = 0; bj < band.blocks[1]; ++bj)
      for (int bi = 0; bi < band.blocks[0]; ++bi) {
        // The block's nodes as the device will hold them (float); nodes past
        // the end of the box (a last, partial block) stay zero and are never
        // read: locate_cell never returns a cell beyond n - 2.
        float lo = std::numeric_limits<float>::max(), hi = -std::numeric_limits<float>::max();
        std::fill(block.begin(), block.end(), BandNode{0.0f, 0.0f, 0.0f, 0.0f});
        for (int lk = 0; lk < band_block_side; ++lk)
          for (int lj = 0; lj < band_block_side; ++lj)
            for (int li = 0; li < band_block_side; ++li) {
              const int i = bi * band_block_cells + li, j = bj * band_block_cells + lj, k = bk * band_block_cells + lk;
              if (i >= g.n[0] || j >= g.n[1] || k >= g.n[2]) continue;
              const auto n = static_cast<std::size_t>(geometry::grid_node_index(g, i, j, k));
              BandNode& b = block[li + band_block_side * (lj + band_block_side * lk)];
              b = BandNode{static_cast<float>(phi[n]), static_cast<float>(grad[3 * n]),
                           static_cast<float>(grad[3 * n + 1]), static_cast<float>(grad[3 * n + 2])};
              lo = std::min(lo, b.phi);
              hi = std::max(hi, b.phi);
            }
        const std::size_t at = bi + std::size_t(band.blocks[0]) * (bj + std::size_t(band.blocks[1]) * bk);
        if (static_cast<double>(lo) > band_width) continue;  // band_far
        if (hi < 0.0f) {
          band.slot[at] = band_solid;
          continue;
        }
        const std::size_t kept = band.nodes.size() / band_block_nodes;
        if (kept >= static_cast<std::size_t>(INT_MAX)) throw InputError("wall grid: more than 2^31 band blocks");
        band.slot[at] = static_cast<int>(kept);
        band.nodes.insert(band.nodes.end(), block.begin(), block.end());
      }
  return band;
}

std::vector<unsigned char> deep_far_blocks(const GridBand& band, bool containment) {
  const int* nb = band.blocks;
  std::vector<unsigned char> deep(band.slot.size(), 0);
  auto index = [&](int i, int j, int k) { return i + static_cast<std::size_t>(nb[0]) * (j + static_cast<std::size_t>(nb[1]) * k); };
  for (int k = 0; k < nb[2]; ++k)
    for (int j = 0; j < nb[1]; ++j)
      for (int i = 0; i < nb[0]; ++i) {
        bool far = true;
        for (int dk = -1; dk <= 1 && far; ++dk)
          for (int dj = -1; dj <= 1 && far; ++dj)
            for (int di = -1; di <= 1 && far; ++di) {
              const int q[3] = {i + di, j + dj, k + dk};
              const bool in_box = q[0] >= 0 && q[0] < nb[0] && q[1] >= 0 && q[1] < nb[1] && q[2] >= 0 && q[2] < nb[2];
              far = in_box ? band.slot[index(q[0], q[1], q[2])] == band_far : !containment;
            }
        deep[index(i, j, k)] = far ? 1 : 0;
      }
  return deep;
}

}  // namespace tumble
