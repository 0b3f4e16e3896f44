// The re-ordering's cell order (contacts/cell_order.hpp) against
// independent computations:
//  - morton_rank, the closed-form place of a cell on the Morton curve among
//    the cells of a grid, equals the cell's position when all the grid's
//    cells are sorted by their Morton codes (bits interleaved x, y, z),
//    for grids of every shape class (one cell, flat, long, cubic, odd and
//    power-of-two extents);
//  - CellOrder on a grid of more than 1024 cells along an axis (where the
//    Morton code would overflow its 10 bits an axis) falls back to the
//    row-major cell index: particles by cell, ties by index, computed here
//    on the host.
// Exact integer arithmetic on both sides, so no tolerance.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

#include "contacts/cell_order.hpp"
#include "tumble/backend_list.hpp"

using namespace tumble;

namespace {

// Bits of v spread three apart, written out bit by bit (not the
// magic-number form of the source).
std::uint64_t spread_bits(std::uint64_t v) {
  std::uint64_t out = 0;
  for (int b = 0; b < 10; ++b) out |= ((v >> b) & 1u) << (3 * b);
  return out;
}

}  // namespace

TEST_CASE("a cell's Morton rank is its place among the grid's cells sorted by Morton code", "[physics]") {
  const std::vector<std::array<int, 3>> shapes = {{1, 1, 1},  {2, 1, 1},   {1, 1, 7},  {3, 5, 2},   {8, 8, 8},
                                                  {9, 8, 7},  {16, 3, 16}, {33, 2, 17}, {1, 40, 1}, {5, 64, 3},
                                                  {1024, 1, 2}, {31, 31, 31}};
  for (const auto& shape : shapes) {
    const int n[3] = {shape[0], shape[1], shape[2]};
    const int cells = n[0] * n[1] * n[2];
    std::vector<std::uint64_t> code(cells);
    for (int c = 0; c < cells; ++c) {
      const int x = c % n[0], y = (c / n[0]) % n[1], z = c / (n[0] * n[1]);
      code[c] = spread_bits(x) | (spread_bits(y) << 1) | (spread_bits(z) << 2);
      REQUIRE(morton_code(x, y, z) == code[c]);
    }
    std::vector<int> by_code(cells);
    std::iota(by_code.begin(), by_code.end(), 0);
    std::sort(by_code.begin(), by_code.end(), [&](int a, int b) { return code[a] < code[b]; });
    const int bits = morton_bits(n);
    INFO("grid " << n[0] << " x " << n[1] << " x " << n[2]);
    for (int place = 0; place < cells; ++place) {
      const int c = by_code[place];
      const int x = c % n[0], y = (c / n[0]) % n[1], z = c / (n[0] * n[1]);
      REQUIRE(morton_rank(x, y, z, n, bits) == place);
    }
  }
}

TEMPLATE_LIST_TEST_CASE("over 1024 cells along an axis the re-ordering follows the row-major cell index", "[physics]",
                        tumble::EnabledBackends) {
  using Space = TestType;
  // 600 particles on a line 1500 cells long, in a shuffled order, several
  // to some cells: 1501 x 1 x 2 cells (at most 8 n + 4096, so bin keeps the
  // cell size).
  const int n = 600;
  const double cell = 0.25;  // a power of two: every centre and cell boundary below is exact
  std::mt19937 random(7);
  std::uniform_int_distribution<int> along(0, 1500);
  ParticleState<Space> p(n);
  const auto pos = Kokkos::create_mirror_view(p.pos);
  std::vector<int> cell_of(n);
  for (int i = 0; i < n; ++i) {
    const int cx = along(random), cz = i % 2;
    cell_of[i] = cx + 1501 * cz;
    pos(i, 0) = (cx + 0.5) * cell;
    pos(i, 1) = 0.0;
    pos(i, 2) = (cz + 0.5) * cell;
    pos(i, 3) = 0.001;
  }
  // The grid starts at the lowest centre: pin both ends of the line
  // (particle 0 in the layer z = 0, particle 1 in z = 1).
  pos(0, 0) = 0.5 * cell;
  cell_of[0] = 0;
  pos(1, 0) = 1500.5 * cell;
  cell_of[1] = 1500 + 1501;
  Kokkos::deep_copy(p.pos, pos);
  CellGrid<Space> grid;
  grid.bin(p, cell);
  REQUIRE(grid.shape.n[0] == 1501);
  REQUIRE(grid.shape.n[1] == 1);
  REQUIRE(grid.shape.n[2] == 2);
  Kokkos::View<int*, Space> order("order", n);
  CellOrder<Space> cell_order;
  cell_order(grid, order);
  const auto got = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), order);
  std::vector<int> expected(n);
  std::iota(expected.begin(), expected.end(), 0);
  std::stable_sort(expected.begin(), expected.end(), [&](int a, int b) { return cell_of[a] < cell_of[b]; });
  for (int a = 0; a < n; ++a) REQUIRE(got(a) == expected[a]);
}
