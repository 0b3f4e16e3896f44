// Bodies in a vessel, on a box-shaped cavity whose distances are known in
// closed form (flat walls: the grid is exact there, docs/geometry.md): the
// surface samples of a body, its clearance from the walls as the vessel
// turns (geometry/body_clearance), and the free volume that overlapping
// solids take together (geometry/material_volume).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "geometry/body_clearance.hpp"
#include "geometry/material_volume.hpp"
#include "geometry/sdf_grid.hpp"
#include "geometry/solid.hpp"
#include "geometry_fixtures.hpp"
#include "mesh_fixtures.hpp"

using namespace tumble::geometry;

namespace {

// A cavity of 200 x 100 x 160 mm about the origin (half sides a, b, c), its
// walls as a grid at 2 mm with free_volume's margin.
constexpr double kA = 0.10, kB = 0.05, kC = 0.08, kH = 0.002;

const SdfGrid& box_vessel() {
  static const SdfGrid g = [] {
    const Eigen::Vector3d half(kA, kB, kC);
    const BoundingBox box{-half, half};
    return voxelise(*make_complement(make_box(Eigen::Vector3d::Zero(), half)), box, kH,
                    testing::grid_margin_cells * kH);
  }();
  return g;
}

// A cube's material as a grid at the vessel's spacing, margin 5 h.
SdfGrid cube_grid(const Eigen::Vector3d& centre, double half) {
  const Eigen::Vector3d h3(half, half, half);
  return voxelise(*make_box(centre, h3), BoundingBox{centre - h3, centre + h3}, kH, testing::grid_margin_cells * kH);
}

}  // namespace

TEST_CASE("surface samples of a cube lie on it and leave no gap wider than the spacing", "[geometry]") {
  const TriangleMesh cube = testing::cube_mesh(Eigen::Vector3d::Zero(), 0.02);
  const double s = 0.005;
  const std::vector<Eigen::Vector3d> points = surface_samples(cube, s);
  // 8 vertices; per triangle its centroid and (n+1)(n+2)/2 - 3 lattice
  // points, n = ceil(longest edge / s) = ceil(40 sqrt(2) / 5) = 12: 88.
  CHECK(points.size() == 8u + 12u * (1u + 88u));
  for (const Eigen::Vector3d& p : points) CHECK(std::abs(p.cwiseAbs().maxCoeff() - 0.02) < 1e-12);
  // Any point of the surface is within the lattice cell's circumradius of a
  // sample: a cell's sides are at most s (legs 40/12 mm, hypotenuse 4.71 mm),
  // and a right triangle's circumradius is half its hypotenuse.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-0.02, 0.02);
  double worst = 0;
  for (int t = 0; t < 2000; ++t) {
    Eigen::Vector3d q(u(rng), u(rng), u(rng));
    q[t % 3] = t % 2 ? 0.02 : -0.02;  // onto a face
    double nearest = 1.0;
    for (const Eigen::Vector3d& p : points) nearest = std::min(nearest, (p - q).norm());
    worst = std::max(worst, nearest);
  }
  CHECK(worst <= 0.5 * std::sqrt(2.0) * 0.04 / 12 + 1e-12);
}

TEST_CASE("a point fixed in the lab meets the turning box's walls where its circle comes nearest", "[geometry]") {
  const SdfGrid& vessel = box_vessel();
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), origin = Eigen::Vector3d::Zero();
  // The axis through (0, 5, 0) mm, so that the walls y = +-50 mm are 45 and
  // 55 mm from it. The point 52 mm above the axis is at R(angle)^T (p - c) +
  // c in the vessel frame: (0, 5 + 52 sin(angle), 52 cos(angle)) mm about
  // x. Its circle passes 7 mm into the wall y = +50 mm at 90 degrees, at
  // (0, 57, 0) mm (inside the grid, which reaches 60 mm), and stays 3 mm
  // clear of y = -50 mm; at angle 0 only it is min(45, 80 - 52) = 28 mm
  // from the walls. Flat walls: the grid is exact to rounding; the step of
  // 1 mm along the circle misses the extreme by at most 52 (1 - cos(1/104))
  // mm, 2.4e-3 mm.
  const Eigen::Vector3d centre(0, 0.005, 0);
  const std::vector<Eigen::Vector3d> point = {Eigen::Vector3d(0, 0.005, 0.052)};
  const Clearance turning = vessel_clearance(vessel, point, x, centre, 0.001, true);
  CHECK(turning.samples == static_cast<std::size_t>(std::ceil(2 * M_PI * 52)));
  CHECK(turning.least.phi == Approx(-0.007).margin(1e-5));
  CHECK(turning.least.in_grid);
  CHECK(turning.least.angle == Approx(M_PI / 2).margin(1e-2));
  CHECK((turning.least.in_vessel - Eigen::Vector3d(0, 0.057, 0)).norm() < 1e-3);
  CHECK(turning.least.point == point[0]);
  const Clearance still = vessel_clearance(vessel, point, x, centre, 0.001, false);
  CHECK(still.samples == 1);
  CHECK(still.least.phi == Approx(0.028).margin(1e-9));
  CHECK(still.least.angle == 0.0);
  CHECK(turning.greatest.phi >= still.least.phi);  // angle 0 is among the turn's samples

  // A point on the axis needs one sample; one at 40 mm from it clears every
  // wall by 10 mm; one beyond the grid is outside the vessel.
  const Clearance on_axis = vessel_clearance(vessel, {Eigen::Vector3d(0.03, 0, 0)}, x, origin, 0.001, true);
  CHECK(on_axis.samples == 1);
  CHECK(on_axis.least.phi == Approx(0.05).margin(1e-9));
  const Clearance clear = vessel_clearance(vessel, {Eigen::Vector3d(0, 0.04, 0)}, x, origin, 0.001, true);
  CHECK(clear.least.phi == Approx(0.010).margin(1e-5));
  const Clearance beyond = vessel_clearance(vessel, {Eigen::Vector3d(0.5, 0, 0)}, x, origin, 0.001, false);
  CHECK_FALSE(beyond.least.in_grid);
  CHECK(beyond.least.phi < -0.3);
}

TEST_CASE("a fixed cube that clears the turning walls and one the walls sweep through", "[geometry]") {
  const SdfGrid& vessel = box_vessel();
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), origin = Eigen::Vector3d::Zero();
  // A 40 mm cube about the axis x: its farthest points (the edges along x)
  // are 20 sqrt(2) = 28.3 mm from it, so over a turn it comes within
  // 50 - 28.3 = 21.7 mm of the nearer walls, y = +-50 mm; the surface
  // sampled at 1 mm, its edges included, finds it (half an angular step off
  // the extreme costs 28.3 (1 - cos(0.5 / 28.3)) mm, 4e-3 mm).
  const double s = 0.001;
  const Clearance centred =
      vessel_clearance(vessel, surface_samples(testing::cube_mesh(origin, 0.02), s), x, origin, s, true);
  CHECK(centred.least.phi == Approx(0.05 - 0.02 * std::sqrt(2.0)).margin(1e-4));
  // The same cube 25 mm off the axis along z: its edge at z = 45 mm turns
  // through radius sqrt(45^2 + 20^2) = 49.2 mm, 0.8 mm from the walls y =
  // +-50 mm; the corner step (1 mm along the circle) shifts it by < 0.01 mm.
  const Clearance off = vessel_clearance(
      vessel, surface_samples(testing::cube_mesh(Eigen::Vector3d(0, 0, 0.025), 0.02), s), x, origin, s, true);
  CHECK(off.least.phi == Approx(0.05 - std::hypot(0.045, 0.02)).margin(1e-4));
  // 35 mm off: the edge at radius sqrt(55^2 + 20^2) = 58.5 mm passes 8.5 mm
  // into the walls.
  const Clearance into = vessel_clearance(
      vessel, surface_samples(testing::cube_mesh(Eigen::Vector3d(0, 0, 0.035), 0.02), s), x, origin, s, true);
  CHECK(into.least.phi == Approx(0.05 - std::hypot(0.055, 0.02)).margin(1e-4));
  CHECK(std::abs(into.least.point.z()) == Approx(0.055).margin(1e-9));
}

TEST_CASE("overlapping solids take their union from the free volume once, and nothing in the walls", "[geometry]") {
  const SdfGrid& vessel = box_vessel();
  // Two 40 mm cubes whose centres are 20 mm apart along x: each 64 cm3,
  // overlap 20 x 40 x 40 mm = 32 cm3, union 96 cm3. Off the grid's nodes by
  // fractions of a cell, so the solids' grids are interpolated at the
  // vessel's nodes.
  const Eigen::Vector3d c0(-0.0093, 0.0007, 0.0011);
  const SdfGrid a = cube_grid(c0, 0.02), b = cube_grid(c0 + Eigen::Vector3d(0.02, 0, 0), 0.02);
  const double taken = volume_taken(vessel, {&a, &b});
  // The smoothed volume of a box errs by about (pi/4 + 1)/4 h^2 per unit
  // length of edge (docs/geometry.md): the union's 560 mm of edges at h =
  // 2 mm give 1.0 cm3, each cube alone (480 mm) 0.86 cm3. Bound: twice that;
  // the double count it replaces is 32 cm3.
  const double edge = (M_PI / 4 + 1) / 4 * kH * kH;
  CHECK(std::abs(taken - 96e-6) < 2 * edge * 0.56);
  CHECK(std::abs(solid_volume(a) - 64e-6) < 2 * edge * 0.48);
  CHECK(solid_volume(a) + solid_volume(b) - taken == Approx(32e-6).margin(4 * edge * 0.56));
  // The free volume left: the cavity's 3.2 L less the union, within the
  // cavity's and the union's edge terms (the cavity's 1.84 m of edges: 3.3 cm3).
  const double free_left = free_volume(vessel) - taken;
  CHECK(std::abs(free_left - (0.2 * 0.1 * 0.16 - 96e-6)) < 2 * edge * (1.84 + 0.56));
  // One solid alone takes its own volume; none takes nothing.
  CHECK(volume_taken(vessel, {&a}) == Approx(solid_volume(a)).margin(2 * edge * 0.48));
  CHECK(volume_taken(vessel, {}) == 0.0);

  // A cube centred on the wall y = 50 mm: only its half in the cavity, 32 cm3, is taken.
  const SdfGrid half_in = cube_grid(Eigen::Vector3d(0.0013, kB, -0.0021), 0.02);
  CHECK(std::abs(volume_taken(vessel, {&half_in}) - 32e-6) < 2 * edge * 0.56);
}
