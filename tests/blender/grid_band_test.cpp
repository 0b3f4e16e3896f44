// The narrow band (walls/grid_band.hpp), the device's copy of a wall grid:
//  - wherever it keeps a block its sample is the sample of the full float
//    grid (same nodes, weights and order): bitwise on the host backends; on
//    a GPU, whose compiler contracts multiply-adds its own way, to the
//    margins of grid_device_test (1e-14 m, 1e-12), far below what a wrong
//    node or weight would change (an H100 differed in the last bits,
//    2026-12-22);
//  - a block marked far has every float node, hence every sample, above the
//    band width; one marked solid has every sample below zero;
//  - for the 2 mm test tote and a 2 mm band it keeps a small part of the
//    node box (measured: 25 % of the nodes, the repeated faces counted);
//  - sizes that do not match the shape are refused.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

#include "core/backend.hpp"
#include "core/error.hpp"
#include "geometry/grid_sampling.hpp"
#include "support/tote_grid.hpp"
#include "tumble/backend_list.hpp"
#include "walls/grid_band.hpp"

using namespace tumble;

namespace {

constexpr double band_width = 0.002;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// The band's sample against the full grid's, computed on the host: bitwise
// where the band was read on the host too, else within `margin`.
template <class Space>
bool same_sample(double band, double full, double margin) {
  return runs_on_host<Space> ? same_bits(band, full) : std::abs(band - full) <= margin;
}

// Points spread over the whole node box and a little beyond it.
std::vector<Vec3> points_in_box(const geometry::GridShape& g, int count) {
  std::mt19937 rng(11);
  std::vector<Vec3> out;
  std::uniform_real_distribution<double> u(-0.02, 1.02);
  for (int q = 0; q < count; ++q) {
    double x[3];
    for (int a = 0; a < 3; ++a) x[a] = g.origin[a] + u(rng) * g.spacing * (g.n[a] - 1);
    out.push_back({x[0], x[1], x[2]});
  }
  return out;
}

struct BandRead {
  int slot;  // band_far, band_solid, a kept block, or -3 outside the box
  geometry::GridSample s;
};

template <class Space>
std::vector<BandRead> read_band_on_device(const geometry::GridShape& g, const GridBand& band,
                                          const std::vector<Vec3>& points) {
  const int n = static_cast<int>(points.size());
  Kokkos::View<int*, Space> slot("slot", band.slot.size());
  Kokkos::View<BandNode*, Space> nodes("nodes", band.nodes.size());
  Kokkos::View<Vec3*, Space> p("points", n);
  Kokkos::View<BandRead*, Space> out("reads", n);
  auto hs = Kokkos::create_mirror_view(slot);
  auto hn = Kokkos::create_mirror_view(nodes);
  auto hp = Kokkos::create_mirror_view(p);
  std::copy(band.slot.begin(), band.slot.end(), hs.data());
  std::copy(band.nodes.begin(), band.nodes.end(), hn.data());
  for (int i = 0; i < n; ++i) hp(i) = points[i];
  Kokkos::deep_copy(slot, hs);
  Kokkos::deep_copy(nodes, hn);
  Kokkos::deep_copy(p, hp);
  const int blocks[3] = {band.blocks[0], band.blocks[1], band.blocks[2]};
  const int b0 = blocks[0], b1 = blocks[1], b2 = blocks[2];
  Kokkos::parallel_for(
      "tumble::test::read_band", Kokkos::RangePolicy<Space>(0, n), KOKKOS_LAMBDA(int i) {
        const int bl[3] = {b0, b1, b2};
        const geometry::GridCell c = geometry::locate_cell(g, p(i));
        BandRead r{-3, {0.0, {0.0, 0.0, 0.0}, false}};
        if (c.inside) {
          r.slot = slot(band_block_of(bl, c));
          if (r.slot >= 0) r.s = sample_band_block(c, nodes.data() + std::size_t(r.slot) * band_block_nodes);
        }
        out(i) = r;
      });
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), out);
  return std::vector<BandRead>(h.data(), h.data() + n);
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("the narrow band reads as the full float grid (bitwise on the host), and its marks are right", "[blender]",
                        tumble::EnabledBackends) {
  const WallInput& w = test::tote_grid_wall();
  const geometry::GridShape& g = w.spec.grid;
  const GridBand band = build_grid_band(g, w.phi, w.grad, band_width);
  const std::vector<float> phi(w.phi.begin(), w.phi.end()), grad(w.grad.begin(), w.grad.end());

  const auto points = points_in_box(g, 20000);
  const auto reads = read_band_on_device<TestType>(g, band, points);
  int kept = 0, far = 0, solid = 0, outside = 0;
  for (std::size_t q = 0; q < points.size(); ++q) {
    const auto full = geometry::sample_grid(g, phi.data(), grad.data(), points[q]);
    const BandRead& r = reads[q];
    if (r.slot == -3) {
      ++outside;
      CHECK_FALSE(full.inside);
    } else if (r.slot == band_far) {
      ++far;
      CHECK(full.phi > band_width);
    } else if (r.slot == band_solid) {
      ++solid;
      CHECK(full.phi < 0.0);
    } else {
      ++kept;
      INFO("band phi " << r.s.phi << ", full " << full.phi);
      CHECK(same_sample<TestType>(r.s.phi, full.phi, 1e-14));
      CHECK(same_sample<TestType>(r.s.gradient.x, full.gradient.x, 1e-12));
      CHECK(same_sample<TestType>(r.s.gradient.y, full.gradient.y, 1e-12));
      CHECK(same_sample<TestType>(r.s.gradient.z, full.gradient.z, 1e-12));
      CHECK(r.s.inside);
    }
  }
  // Every kind of block is met, so each branch above was exercised.
  CHECK(kept > 100);
  CHECK(far > 100);
  CHECK(solid > 100);
  CHECK(outside > 10);
}

TEST_CASE("the narrow band of the test tote keeps a small part of the node box", "[blender]") {
  const WallInput& w = test::tote_grid_wall();
  const geometry::GridShape& g = w.spec.grid;
  const GridBand band = build_grid_band(g, w.phi, w.grad, band_width);
  const double box_nodes = static_cast<double>(geometry::grid_node_count(g));
  const double kept_nodes = static_cast<double>(band.nodes.size());
  INFO("kept " << kept_nodes << " of " << box_nodes << " nodes");
  CHECK(kept_nodes < 0.3 * box_nodes);
  // A wider band keeps more, never less; a band of zero width still keeps
  // every block the surface passes through.
  const GridBand wide = build_grid_band(g, w.phi, w.grad, 0.01);
  const GridBand none = build_grid_band(g, w.phi, w.grad, 0.0);
  CHECK(wide.nodes.size() > band.nodes.size());
  CHECK(none.nodes.size() > 0);
  CHECK(none.nodes.size() <= band.nodes.size());
}

TEST_CASE("a narrow band is refused for sizes that do not match its grid", "[blender]") {
  const WallInput& w = test::tote_grid_wall();
  std::vector<double> short_phi(w.phi.begin(), w.phi.end() - 1);
  CHECK_THROWS_AS(build_grid_band(w.spec.grid, short_phi, w.grad, band_width), InputError);
  CHECK_THROWS_AS(build_grid_band(w.spec.grid, w.phi, w.phi, band_width), InputError);
  CHECK_THROWS_AS(build_grid_band(w.spec.grid, w.phi, w.grad, -1.0), InputError);
}

// The deep-far table (walls/wall_candidates.hpp): a block marked deep-far
// has every float node of itself and its 26 neighbours (every node within
// one block side) above the band width, read from the grid's own values,
// not from the band's marks; in a containing grid no deep-far block
// touches the node box's faces. Many blocks are deep-far in the tote.
TEST_CASE("a deep-far block has no node nearer the wall than the band width within a block side", "[blender]") {
  const WallInput& w = test::tote_grid_wall();
  const geometry::GridShape& g = w.spec.grid;
  const GridBand band = build_grid_band(g, w.phi, w.grad, band_width);
  for (bool containment : {false, true}) {
    INFO("containment " << containment);
    const std::vector<unsigned char> deep = deep_far_blocks(band, containment);
    REQUIRE(deep.size() == band.slot.size());
    long marked = 0;
    for (int bk = 0; bk < band.blocks[2]; ++bk)
      for (int bj = 0; bj < band.blocks[1]; ++bj)
        for (int bi = 0; bi < band.blocks[0]; ++bi) {
          const std::size_t b = bi + std::size_t(band.blocks[0]) * (bj + std::size_t(band.blocks[1]) * bk);
          if (!deep[b]) continue;
          ++marked;
          const int q[3] = {bi, bj, bk};
          int lo[3], hi[3];
          for (int a = 0; a < 3; ++a) {
            lo[a] = std::max(0, band_block_cells * (q[a] - 1));
            hi[a] = std::min(g.n[a] - 1, band_block_cells * (q[a] + 2));
            if (containment) {
              CHECK(q[a] > 0);
              CHECK(q[a] < band.blocks[a] - 1);
            }
          }
          bool far = true;
          for (int k = lo[2]; k <= hi[2] && far; ++k)
            for (int j = lo[1]; j <= hi[1] && far; ++j)
              for (int i = lo[0]; i <= hi[0] && far; ++i)
                far = static_cast<float>(w.phi[geometry::grid_node_index(g, i, j, k)]) > band_width;
          INFO("block " << bi << " " << bj << " " << bk);
          REQUIRE(far);
        }
    CAPTURE(marked, deep.size());
    CHECK(marked > 0.05 * deep.size());  // the vessel's inside, away from its walls: measured 18 928 blocks
  }
}
