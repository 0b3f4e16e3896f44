// Closed-form volumes of the tote and baffle, their voxelised volumes, and
// the parameter checks.
#include <omp.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>

#include "core/error.hpp"
#include "geometry/exact_surfaces.hpp"
#include "geometry/tote_blender.hpp"
#include "geometry/vessel.hpp"
#include "geometry_fixtures.hpp"

using namespace tumble::geometry;
using namespace tumble::geometry::testing;
using V = Eigen::Vector3d;

TEST_CASE("tote closed-form volume is the study's 14.03 litres", "[geometry]") {
  // 0.25^2 * 0.155 + 0.15/3 * (0.0625 + 0.005625 + sqrt(0.0625 * 0.005625))
  // = 0.0096875 + 0.00434375 = 0.01403125 m^3.
  const double v = tote_volume_closed_form(ToteParams{});
  CHECK(v == Approx(0.01403125).epsilon(1e-14));
  CHECK(std::abs(v - 14.03e-3) / 14.03e-3 < 0.002);
}

TEST_CASE("tote volume from the 1 mm grid is within 0.5 percent of the closed form", "[geometry]") {
  const SdfGrid& g = tote_grid_1mm();
  const double exact = tote_volume_closed_form(ToteParams{});
  const double grid = free_volume(g);
  std::printf("[geometry] tote 1 mm grid: %d x %d x %d nodes, %.0f MiB; free volume %.6f L, "
              "closed form %.6f L, relative error %.2e\n",
              g.shape.n[0], g.shape.n[1], g.shape.n[2], memory_bytes(g) / 1048576.0, grid * 1e3,
              exact * 1e3, (grid - exact) / exact);
  CHECK(std::abs(grid - exact) / exact < 0.005);
}

TEST_CASE("baffle volume from the 1 mm grid matches the closed form within the smoothing bound", "[geometry]") {
  // The smoothed Heaviside of a convex edge over-counts by the Gaussian mean
  // of the parallel-set volumes (Steiner's formula): (pi/4 + 1)/2 * s^2 per
  // unit edge length, s^2 = h^2/2 the variance of the erf kernel's density.
  // Bound: every blade edge and the two shaft rims counted as convex edges,
  // E = 4 n (L + w + t) + 4 pi r; the blades' concave junctions with the
  // shaft count the other way. For the defaults this is 0.8 percent.
  const BaffleParams b;
  const double h = baffle_grid_1mm().shape.spacing;
  const double edges = 4.0 * b.n_blades * (b.blade_length + b.blade_width + b.blade_thickness) +
                       4.0 * M_PI * 0.5 * b.shaft_diameter;
  const double exact = baffle_volume_closed_form(b);
  const double bound = (M_PI / 4 + 1) / 2 * (h * h / 2) * edges / exact;
  const double grid = solid_volume(baffle_grid_1mm());
  std::printf("[geometry] baffle 1 mm grid: solid volume %.4f cm^3, closed form %.4f cm^3, "
              "relative error %.2e (bound %.2e)\n", grid * 1e6, exact * 1e6, (grid - exact) / exact, bound);
  CHECK(std::abs(grid - exact) / exact < bound);
}

TEST_CASE("baffle closed form adds shaft and blades less the blades' part inside the shaft", "[geometry]") {
  BaffleParams b;
  // r = 5 mm, a = t/2 = 3 mm: A = 0.003 * 0.004 + 25e-6 * asin(0.6).
  const double a = 0.003 * 0.004 + 25e-6 * std::asin(0.6);
  const double expect = M_PI * 25e-6 * 0.25 + 5 * 0.2 * (0.05 * 0.006 - a);
  CHECK(baffle_volume_closed_form(b) == Approx(expect).epsilon(1e-14));
  // A blade as thick as the shaft buries half a disc: A = pi r^2 / 2.
  b.blade_thickness = 0.010;
  const double half_disc = M_PI * 25e-6 / 2;
  CHECK(baffle_volume_closed_form(b) ==
        Approx(M_PI * 25e-6 * 0.25 + 5 * 0.2 * (0.05 * 0.010 - half_disc)).epsilon(1e-12));
}

TEST_CASE("blades are spaced 360/n degrees about the shaft, the first pointing up", "[geometry]") {
  const auto d = blade_directions(BaffleParams{});
  REQUIRE(d.size() == 5);
  CHECK((d[0] - V(0, 0, 1)).norm() < 1e-15);
  // Right-handed about +x: +z turns towards -y.
  CHECK((d[1] - V(0, -std::sin(2 * M_PI / 5), std::cos(2 * M_PI / 5))).norm() < 1e-15);
  const auto baffle = make_baffle(BaffleParams{});
  // Blade 0 tip face: 50 mm above the axis, 1 mm above it is 1 mm away.
  CHECK(baffle->distance(V(0, 0, 0.0775 + 0.051)) == Approx(0.001));
  // Past the blade ends (x = 0.1) the bare shaft: 10 mm from the axis is 5 mm away.
  CHECK(baffle->distance(V(0.11, 0.010, 0.0775)) == Approx(0.005));
}

TEST_CASE("whole vessel grid at 1 mm builds in seconds and holds the free volume", "[geometry]") {
  const ToteParams tote;
  const auto baffle = std::optional<BaffleParams>(default_baffle_for(tote));
  const auto t0 = std::chrono::steady_clock::now();
  const SdfGrid g = voxelise(*make_vessel(tote, baffle), vessel_bounds(tote), 1e-3, grid_margin_cells * 1e-3);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double exact = vessel_volume_closed_form(tote, baffle), grid = free_volume(g);
  std::printf("[geometry] vessel (tote + baffle) 1 mm grid: %lld nodes built in %.2f s on %d OpenMP "
              "threads; free volume %.5f L, closed form %.5f L, relative error %.2e\n",
              grid_node_count(g.shape), seconds, omp_get_max_threads(), grid * 1e3, exact * 1e3, (grid - exact) / exact);
  CHECK(std::abs(grid - exact) / exact < 0.005);
  CHECK(seconds < 60.0);  // "seconds, not minutes"
}

TEST_CASE("bad geometry parameters give an error naming the parameter", "[geometry]") {
  using tumble::InputError;
  ToteParams t;
  t.bin_width = -0.25;
  CHECK_THROWS_WITH(make_tote_walls(t), Catch::Contains("tote.bin_width"));
  t = ToteParams{};
  t.outlet_width = 0.3;
  CHECK_THROWS_WITH(tote_volume_closed_form(t), Catch::Contains("tote.outlet_width"));

  BaffleParams b;
  b.shaft_length = 0.3;
  b.blade_length = 0.26;
  CHECK_THROWS_WITH(validate_fits(b, ToteParams{}), Catch::Contains("longer than the bin"));
  b = BaffleParams{};
  b.blade_length = 0.26;  // longer than the default shaft as well
  CHECK_THROWS_WITH(validate_fits(b, ToteParams{}), Catch::Contains("longer than the bin"));
  b = BaffleParams{};
  b.blade_width = 0.1;  // blade 0's tip would reach z = 0.1775 > 0.155
  CHECK_THROWS_WITH(validate_fits(b, ToteParams{}), Catch::Contains("beyond the tote walls"));
  CHECK_THROWS_AS(make_vessel(ToteParams{}, b), InputError);
  b = BaffleParams{};
  b.blade_width = 0.004;
  CHECK_THROWS_WITH(make_baffle(b), Catch::Contains("shaft radius"));
  b = BaffleParams{};
  b.n_blades = 0;
  CHECK_THROWS_WITH(make_baffle(b), Catch::Contains("baffle.n_blades"));
  b = BaffleParams{};
  b.blade_thickness = 0.0;
  CHECK_THROWS_WITH(baffle_bounds(b), Catch::Contains("baffle.blade_thickness"));
  b = BaffleParams{};
  b.shaft_axis = V(0, 0, 0);
  CHECK_THROWS_WITH(make_baffle(b), Catch::Contains("shaft_axis"));

  const auto walls = make_tote_walls(ToteParams{});
  CHECK_THROWS_WITH(voxelise(*walls, tote_bounds(ToteParams{}), 0.0, 0.0), Catch::Contains("spacing"));
  CHECK_THROWS_WITH(voxelise(*walls, tote_bounds(ToteParams{}), -1e-3, 0.0), Catch::Contains("spacing"));
  CHECK_THROWS_WITH(voxelise(*walls, tote_bounds(ToteParams{}), 1e-3, -1.0), Catch::Contains("margin"));
  CHECK_THROWS_WITH(voxelise(*walls, tote_bounds(ToteParams{}), 1e-6, 0.0), Catch::Contains("2^31"));
}

TEST_CASE("tote face planes bound the cavity: inside, the least plane distance is the exact wall distance", "[geometry]") {
  // Independent of the planes' construction: the exact SDF of the walls
  // (make_tote_walls, positive in the free volume) at random body points.
  for (const ToteParams t : {ToteParams{}, ToteParams{0.3, 0.1, 0.2, 0.05}}) {
    const auto planes = tote_face_planes(t);
    REQUIRE(planes.size() == 10);
    for (const auto& f : planes) CHECK(f.normal.norm() == Approx(1.0).epsilon(1e-14));
    const SolidPtr walls = make_tote_walls(t);
    const BoundingBox box = tote_bounds(t);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int inside = 0;
    for (int i = 0; i < 20000; ++i) {
      const Eigen::Vector3d x = box.lo + (box.hi - box.lo).cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
      double least = 1e9;
      for (const auto& f : planes) least = std::min(least, (x - f.point).dot(f.normal));
      const double exact = walls->distance(x);
      if (exact > 0) {
        ++inside;
        CHECK(least == Approx(exact).margin(1e-12));
      } else {
        CHECK(least <= 1e-12);  // outside the cavity: behind at least one face
      }
    }
    CHECK(inside > 5000);
  }
}

TEST_CASE("exact vessel and baffle surfaces: closed forms of their volumes, no zero-area triangle", "[geometry]") {
  const ToteParams t{};
  const SurfaceMesh tote = tote_surface(t);
  CHECK(tote.triangles.size() == 20);
  // Counter-clockwise seen from inside: the divergence theorem gives minus the volume.
  CHECK(-enclosed_volume(tote) == Approx(tote_volume_closed_form(t)).epsilon(1e-12));
  BaffleParams b = default_baffle_for(t);
  b.blade_length = 0.16;
  const int segments = 48;
  const SurfaceMesh baffle = baffle_surface(b, segments);
  // Closed pieces: the shaft prism (area of the inscribed 48-gon times its
  // length) and one box per blade (length x width x thickness).
  const double r = 0.5 * b.shaft_diameter;
  const double prism = 0.5 * segments * r * r * std::sin(2 * M_PI / segments) * b.shaft_length;
  const double boxes = b.n_blades * b.blade_length * b.blade_width * b.blade_thickness;
  CHECK(enclosed_volume(baffle) == Approx(prism + boxes).epsilon(1e-12));
  for (const SurfaceMesh* m : {&tote, &baffle})
    for (const auto& tri : m->triangles) {
      const Eigen::Vector3d a = m->vertices[tri[0]], bb = m->vertices[tri[1]], c = m->vertices[tri[2]];
      CHECK((bb - a).cross(c - a).norm() > 1e-9);
    }
}
