// Lacey index and RSD on layouts with closed-form answers (definitions in
// src/analysis/mixing_indices.hpp).
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "analysis/mixing_indices.hpp"
#include "lattice.hpp"

using namespace tumble::analysis;
using tumble::analysis::test::cube_lattice;
using tumble::analysis::test::lattice_index;

namespace {

// Lacey 1954 from cell counts, written out independently of the library.
double lacey_formula(double p, double s_sq, double n_mean) {
  const double s0 = p * (1 - p);
  return (s0 - s_sq) / (s0 - s0 / n_mean);
}

}  // namespace

TEST_CASE("segregated halves on cell boundaries give Lacey 0 and RSD sqrt((1-P)/P)", "[analysis]") {
  // 8^3 points, a = 1/4, cells of 2 a: 4^3 cells of 8, the split at x = 1
  // is a cell face. Every cell is pure, so s^2 = P(1-P)^2 + (1-P)P^2 = P(1-P)
  // = s0^2: M = 0 exactly and RSD = sqrt(P(1-P))/P.
  const auto pos = cube_lattice(8, 0.25);
  for (int split : {4, 2}) {
    std::vector<int> species(pos.size());
    for (std::size_t i = 0; i < pos.size(); ++i) species[i] = lattice_index(i, 8)[0] < split ? 0 : 1;
    const double p = split / 8.0;
    const IndexResult r = lacey_3d(pos, species, {0.5, 1});
    REQUIRE(r.ok());
    CHECK(r.cells_used == 64);
    CHECK(r.cells_skipped == 0);
    CHECK(r.n_mean == 8.0);
    CHECK(r.p == p);
    CHECK(r.cell_size == 0.5);
    CHECK(r.lacey == Approx(0.0).margin(1e-14));
    CHECK(r.variance == Approx(p * (1 - p)).epsilon(1e-14));
    CHECK(r.rsd == Approx(std::sqrt((1 - p) / p)).epsilon(1e-14));
  }
}

TEST_CASE("random assignment gives Lacey 1 within its sampling spread", "[analysis]") {
  // N = 40^3 points, cells of 4 a: C = 1000 cells of n = 64. Exactly N/2 A
  // shuffled (mt19937, seed 20240611). With X = sum n_i (c_i-P)^2 / (P(1-P)),
  // the Pearson statistic of the 2 x C table, approximately chi^2(C-1):
  //   M - 1 = (C - X) / (N - C),  E[M] = 1 + 1/(N - C),
  //   sd(M) = sqrt(2 (C-1)) / (N - C) = 7.1e-4;     tolerance 5 sd.
  //   (RSD / RSD_r)^2 = X / C, RSD_r = sqrt((1-P)/(P n)) = 1/8,
  //   mean (C-1)/C, sd sqrt(2 (C-1)) / C = 0.045;   tolerance 5 sd.
  const auto pos = cube_lattice(40, 0.25);
  const double n_total = static_cast<double>(pos.size()), cells = 1000.0, n = 64.0;
  std::vector<int> species(pos.size(), 1);
  std::fill(species.begin(), species.begin() + species.size() / 2, 0);
  std::mt19937 rng(20240611u);
  std::shuffle(species.begin(), species.end(), rng);

  const IndexResult r = lacey_3d(pos, species, {1.0, 1});
  REQUIRE(r.ok());
  REQUIRE(r.cells_used == 1000);
  REQUIRE(r.n_mean == n);
  const double sd_m = std::sqrt(2 * (cells - 1)) / (n_total - cells);
  CHECK(std::fabs(r.lacey - (1 + 1 / (n_total - cells))) < 5 * sd_m);
  const double ratio = (r.rsd / 0.125) * (r.rsd / 0.125);
  CHECK(std::fabs(ratio - (cells - 1) / cells) < 5 * std::sqrt(2 * (cells - 1)) / cells);
}

TEST_CASE("checkerboard of 6/8 and 2/8 cells gives the closed-form Lacey 6/7", "[analysis]") {
  // 64 cells of n = 8; c = 3/4 on even cells, 1/4 on odd ones: P = 1/2,
  // s^2 = (1/4)^2 = 1/16, M = (1/4 - 1/16) / (1/4 - 1/32) = 6/7,
  // RSD = (1/4) / (1/2) = 1/2.
  const auto pos = cube_lattice(8, 0.25);
  std::vector<int> species(pos.size());
  for (std::size_t i = 0; i < pos.size(); ++i) {
    const auto q = lattice_index(i, 8);
    const int parity = (q[0] / 2 + q[1] / 2 + q[2] / 2) % 2;
    const int rank = (q[0] % 2) + 2 * (q[1] % 2) + 4 * (q[2] % 2);  // 0..7 within the cell
    const int a_count = parity == 0 ? 6 : 2;
    species[i] = rank < a_count ? 0 : 1;
  }
  const IndexResult r = lacey_3d(pos, species, {0.5, 1});
  REQUIRE(r.ok());
  CHECK(r.p == 0.5);
  CHECK(r.variance == Approx(1.0 / 16).epsilon(1e-14));
  CHECK(r.lacey == Approx(6.0 / 7.0).epsilon(1e-14));
  CHECK(r.rsd == Approx(0.5).epsilon(1e-14));
}

TEST_CASE("the cell variance is weighted by particle count", "[analysis]") {
  // Cell 0: 10 A. Cell 1: 10 A + 20 B. P = 1/2, n_mean = 20,
  // s^2 = (10 (1 - 1/2)^2 + 30 (1/3 - 1/2)^2) / 40 = 1/12 (unweighted: 5/36).
  Positions pos;
  std::vector<int> species;
  for (int i = 0; i < 10; ++i) pos.push_back({0.25, 0.25, 0.25}), species.push_back(0);
  for (int i = 0; i < 30; ++i) pos.push_back({1.25, 0.25, 0.25}), species.push_back(i < 10 ? 0 : 1);
  const IndexResult r = lacey_3d(pos, species, {1.0, 1});
  REQUIRE(r.ok());
  CHECK(r.cells_used == 2);
  CHECK(r.n_mean == 20.0);
  CHECK(r.variance == Approx(1.0 / 12).epsilon(1e-14));
  CHECK(r.lacey == Approx(lacey_formula(0.5, 1.0 / 12, 20)).epsilon(1e-14));
  CHECK(r.rsd == Approx(std::sqrt(1.0 / 12) / 0.5).epsilon(1e-14));
}

TEST_CASE("a fixed grid origin shifts the cells", "[analysis]") {
  // Two particles, A at x = 0.75 and B at x = 1.25: with the bounding-box
  // origin (0.75) and cells of 1 they share a cell (c = 1/2 = P, s^2 = 0);
  // with origin 0 they fall in cells [0,1) and [1,2), pure, s^2 = 1/4.
  const Positions pos{{0.75, 0.5, 0.5}, {1.25, 0.5, 0.5}};
  const std::vector<int> species{0, 1};
  const IndexResult shared = lacey_3d(pos, species, {1.0, 1});
  CHECK(shared.cells_used == 1);
  CHECK(shared.variance == 0.0);
  const IndexResult split = lacey_3d(pos, species, {1.0, 1}, {0.0, 0.0, 0.0});
  CHECK(split.cells_used == 2);
  CHECK(split.variance == 0.25);
}

TEST_CASE("axial and radial indices separate transport along and across the axis", "[analysis]") {
  // Points on an 8^3 lattice of the axis frame (u, v, w) = (i + 1/2) a,
  // i = -4..3, a = 1/4, around a tilted axis. Cells of 1/2: 4 slabs of
  // n = 128 and 16 columns of n = 32. A layer that is uniform in a cell
  // family gives s^2 = 0 there, so M = s0^2 / (s0^2 - s0^2/n) = n/(n-1);
  // pure cells give M = 0.
  const Vec3 axis{1.0 / 3, 2.0 / 3, 2.0 / 3}, centre{0.3, -0.2, 0.1};
  const AxisFrame f = make_axis_frame(axis, centre);
  Positions pos;
  std::vector<double> u_of, w_of;
  for (int k = -4; k < 4; ++k)
    for (int j = -4; j < 4; ++j)
      for (int i = -4; i < 4; ++i) {
        const double u = (i + 0.5) * 0.25, v = (j + 0.5) * 0.25, w = (k + 0.5) * 0.25;
        Vec3 x;
        for (int d = 0; d < 3; ++d) x[d] = centre[d] + u * f.e1[d] + v * f.e2[d] + w * f.axis[d];
        pos.push_back(x);
        u_of.push_back(u);
        w_of.push_back(w);
      }
  const CellSpec cells{0.5, 1};
  std::vector<int> species(pos.size());

  SECTION("segregated along the axis: axial 0, radial n/(n-1)") {
    for (std::size_t i = 0; i < pos.size(); ++i) species[i] = w_of[i] < 0 ? 0 : 1;
    const IndexResult ax = lacey_axial(pos, species, axis, centre, cells);
    const IndexResult rad = lacey_radial(pos, species, axis, centre, cells);
    CHECK(ax.cells_used == 4);
    CHECK(rad.cells_used == 16);
    CHECK(ax.lacey == Approx(0.0).margin(1e-14));
    CHECK(rad.lacey == Approx(32.0 / 31.0).epsilon(1e-14));
  }
  SECTION("segregated across the axis, uniform along it: axial n/(n-1), radial 0") {
    for (std::size_t i = 0; i < pos.size(); ++i) species[i] = u_of[i] < 0 ? 0 : 1;
    const IndexResult ax = lacey_axial(pos, species, axis, centre, cells);
    const IndexResult rad = lacey_radial(pos, species, axis, centre, cells);
    CHECK(ax.lacey == Approx(128.0 / 127.0).epsilon(1e-14));
    CHECK(rad.lacey == Approx(0.0).margin(1e-14));
    CHECK(rad.rsd == Approx(1.0).epsilon(1e-14));
  }
}

TEST_CASE("axis frame is orthonormal and right-handed", "[analysis]") {
  for (const Vec3& axis : {Vec3{1, 0, 0}, Vec3{0, 0, 2}, Vec3{0.866, 0.5, 0}, Vec3{-1, 2, 2}}) {
    const AxisFrame f = make_axis_frame(axis, {0, 0, 0});
    CHECK(dot(f.axis, f.axis) == Approx(1.0).epsilon(1e-15));
    CHECK(dot(f.e1, f.e1) == Approx(1.0).epsilon(1e-15));
    CHECK(dot(f.e2, f.e2) == Approx(1.0).epsilon(1e-15));
    CHECK(dot(f.e1, f.axis) == Approx(0.0).margin(1e-15));
    CHECK(dot(f.e2, f.axis) == Approx(0.0).margin(1e-15));
    CHECK(dot(f.e1, f.e2) == Approx(0.0).margin(1e-15));
    const Vec3 c = cross(f.e1, f.e2);
    for (int d = 0; d < 3; ++d) CHECK(c[d] == Approx(f.axis[d]).margin(1e-15));
  }
}

TEST_CASE("cells below min_particles are skipped and counted", "[analysis]") {
  // Segregated 4^3 cells of 8 (as above) plus 3 lone B particles in cells of
  // their own beyond the lattice. P counts every particle: P = 256/515.
  // With min_particles = 2 only the 64 pure cells are used:
  //   s^2 = (256 (1-P)^2 + 256 P^2) / 512, n_mean = 8.
  auto pos = cube_lattice(8, 0.25);
  std::vector<int> species(pos.size());
  for (std::size_t i = 0; i < pos.size(); ++i) species[i] = lattice_index(i, 8)[0] < 4 ? 0 : 1;
  for (double x : {3.1, 3.6, 4.1}) pos.push_back({x, x, x}), species.push_back(1);
  const double p = 256.0 / 515.0;
  const double s_sq = (256 * (1 - p) * (1 - p) + 256 * p * p) / 512;

  const IndexResult r = lacey_3d(pos, species, {0.5, 2});
  REQUIRE(r.ok());
  CHECK(r.cells_used == 64);
  CHECK(r.cells_skipped == 3);
  CHECK(r.p == p);
  CHECK(r.n_mean == 8.0);
  CHECK(r.variance == Approx(s_sq).epsilon(1e-14));
  CHECK(r.lacey == Approx(lacey_formula(p, s_sq, 8.0)).margin(1e-13));  // M is O(1e-4): absolute

  const IndexResult all = lacey_3d(pos, species, {0.5, 1});
  CHECK(all.cells_used == 67);
  CHECK(all.cells_skipped == 0);

  const IndexResult none = lacey_3d(pos, species, {0.5, 9});
  CHECK(none.status == IndexStatus::no_usable_cells);
  CHECK(none.cells_used == 0);
  CHECK(none.cells_skipped == 67);
  CHECK(none.lacey == 0.0);
}

TEST_CASE("degenerate inputs give a status, not NaN", "[analysis]") {
  const auto pos = cube_lattice(4, 0.25);
  SECTION("one species only: P = 1, s0^2 = 0") {
    const IndexResult r = lacey_3d(pos, std::vector<int>(pos.size(), 0), {0.5, 1});
    CHECK(r.status == IndexStatus::single_species);
    CHECK_FALSE(r.ok());
    CHECK(r.p == 1.0);
    CHECK(r.lacey == 0.0);
    CHECK(r.rsd == 0.0);
  }
  SECTION("species B only: P = 0") {
    const IndexResult r = lacey_axial(pos, std::vector<int>(pos.size(), 1), {0, 0, 1}, {0, 0, 0}, {0.5, 1});
    CHECK(r.status == IndexStatus::single_species);
    CHECK(r.p == 0.0);
  }
  SECTION("no particles") {
    const IndexResult r = lacey_radial({}, {}, {0, 0, 1}, {0, 0, 0}, {0.5, 1});
    CHECK(r.status == IndexStatus::no_usable_cells);
    CHECK(r.cells_used == 0);
  }
  SECTION("one particle per cell: s0^2 = sr^2") {
    std::vector<int> species(pos.size());
    for (std::size_t i = 0; i < pos.size(); ++i) species[i] = static_cast<int>(i % 2);
    const IndexResult r = lacey_3d(pos, species, {0.25, 1});
    CHECK(r.status == IndexStatus::one_particle_per_cell);
    CHECK(r.n_mean == 1.0);
    CHECK(r.lacey == 0.0);
  }
  SECTION("status names round-trip") {
    for (IndexStatus s : {IndexStatus::ok, IndexStatus::no_usable_cells, IndexStatus::single_species,
                          IndexStatus::one_particle_per_cell})
      CHECK(index_status_from_string(to_string(s)) == s);
    CHECK_THROWS_AS(index_status_from_string("bogus"), std::invalid_argument);
  }
}

TEST_CASE("bad input is refused with a clear message", "[analysis]") {
  const auto pos = cube_lattice(2, 0.25);
  const std::vector<int> species{0, 1, 0, 1, 0, 1, 0, 1};
  CHECK_THROWS_WITH(lacey_3d(pos, species, {0.0, 1}), Catch::Contains("cell_size"));
  CHECK_THROWS_WITH(lacey_3d(pos, species, {-1.0, 1}), Catch::Contains("cell_size"));
  CHECK_THROWS_WITH(lacey_3d(pos, species, {std::numeric_limits<double>::quiet_NaN(), 1}),
                    Catch::Contains("cell_size"));
  CHECK_THROWS_WITH(lacey_3d(pos, species, {0.5, 0}), Catch::Contains("min_particles"));
  CHECK_THROWS_WITH(lacey_3d(pos, {0, 1, 0}, {0.5, 1}), Catch::Contains("8 positions but 3 species"));
  CHECK_THROWS_WITH(lacey_3d(pos, {0, 1, 0, 1, 2, 1, 0, 1}, {0.5, 1}), Catch::Contains("particle 4 has species 2"));
  auto bad = pos;
  bad[3][1] = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(lacey_3d(bad, species, {0.5, 1}), Catch::Contains("particle 3"));
  CHECK_THROWS_WITH(lacey_3d(pos, species, {1e-300, 1}), Catch::Contains("too small"));
  CHECK_THROWS_WITH(lacey_axial(pos, species, {0, 0, 0}, {0, 0, 0}, {0.5, 1}), Catch::Contains("zero vector"));
  CHECK_THROWS_AS(lacey_radial(pos, species, {0, 0, 1}, {0, 0, 0}, {0.0, 1}), std::invalid_argument);
}
