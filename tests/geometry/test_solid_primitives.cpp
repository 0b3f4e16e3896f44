// Primitive and composed distances against values worked out by hand.
#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>

#include "core/error.hpp"
#include "geometry/solid.hpp"
#include "geometry/tote_blender.hpp"

using namespace tumble::geometry;
using V = Eigen::Vector3d;

TEST_CASE("box distance is exact inside, on faces, edges and corners", "[geometry]") {
  const auto box = make_box(V(0, 0, 0), V(1, 2, 3));
  CHECK(box->distance(V(0.5, 0, 0)) == Approx(-0.5));  // nearest face x = 1
  CHECK(box->distance(V(0, 0, 0)) == Approx(-1.0));
  CHECK(box->distance(V(3, 0, 0)) == Approx(2.0));
  CHECK(box->distance(V(2, 3, 0)) == Approx(std::sqrt(2.0)));  // edge (1, 2, z)
  CHECK(box->distance(V(2, 3, 4)) == Approx(std::sqrt(3.0)));  // corner (1, 2, 3)
  // Rotated 90 degrees about z: the local x axis (half 1) lies along world y.
  const auto turned = make_box(V(0, 0, 0), V(1, 2, 3),
                               Eigen::AngleAxisd(M_PI / 2, V::UnitZ()).toRotationMatrix());
  CHECK(turned->distance(V(3, 0, 0)) == Approx(1.0));
  CHECK(turned->distance(V(0, 3, 0)) == Approx(2.0));
}

TEST_CASE("square frustum distance is exact on a sloping face, the base and a corner", "[geometry]") {
  // Half width 1 at z = 0, 0.5 at z = 1: the x side has outward normal
  // (1, 0, 0.5)/sqrt(1.25) and passes through (1, 0, 0).
  const auto f = make_square_frustum(0.0, 1.0, 1.0, 0.5);
  // (1.5, 0, 1) projects to (0.7, 0, 0.6), inside that face:
  // distance (1.5 + 0.5 - 1)/sqrt(1.25) = 2/sqrt(5).
  CHECK(f->distance(V(1.5, 0, 1)) == Approx(2.0 / std::sqrt(5.0)));
  CHECK(f->distance(V(0.3, 0.2, -2.0)) == Approx(2.0));                // below the base
  CHECK(f->distance(V(2, 2, -1)) == Approx(std::sqrt(3.0)));           // corner (1, 1, 0)
  CHECK(f->distance(V(0, 0, 0.2)) == Approx(-0.2));                    // nearest: the base
  // At the centre, side planes are (0.25 - 1)/sqrt(1.25) = -0.671 away:
  // base and top (0.5) are nearer.
  CHECK(f->distance(V(0, 0, 0.5)) == Approx(-0.5));
  // Just inside the x face at the height of the point above: -(0.01) along n.
  const V n = V(1, 0, 0.5) / std::sqrt(1.25);
  CHECK(f->distance(V(0.7, 0, 0.6) - 0.01 * n) == Approx(-0.01));
}

TEST_CASE("cylinder distance is exact on the side, the caps and the rim", "[geometry]") {
  const auto c = make_cylinder(V(0, 0, 0), V(0, 0, 2), 1.0, 4.0);  // axis length is irrelevant
  CHECK(c->distance(V(3, 0, 0)) == Approx(2.0));
  CHECK(c->distance(V(0.5, 0, 0)) == Approx(-0.5));
  CHECK(c->distance(V(0, 0, 5)) == Approx(3.0));
  CHECK(c->distance(V(0, 0, 1.9)) == Approx(-0.1));
  CHECK(c->distance(V(4, 0, 6)) == Approx(5.0));  // rim: hypot(4 - 1, 6 - 2)
  const auto tilted = make_cylinder(V(1, 1, 1), V(1, 1, 0), 1.0, 4.0);
  CHECK(tilted->distance(V(1, 1, 1) + 3.0 * V(1, -1, 0).normalized()) == Approx(2.0));
}

TEST_CASE("half space and plate distances are exact", "[geometry]") {
  CHECK(make_half_space(V(0, 0, 1), V(0, 0, 2))->distance(V(5, 5, 3)) == Approx(2.0));
  const auto plate = make_plate(V(0, 0, 0), V(0, 0, 1), V(1, 0, 0), 1.0, 2.0, 0.2);
  CHECK(plate->distance(V(0, 0, 1)) == Approx(0.9));
  CHECK(plate->distance(V(0, 2.5, 0)) == Approx(0.5));
}

TEST_CASE("union, intersection, difference and complement combine distances as min and max", "[geometry]") {
  const auto a = make_box(V(-1, 0, 0), V(1, 1, 1)), b = make_box(V(1, 0, 0), V(1, 1, 1));
  CHECK(make_union(a, b)->distance(V(0, 0, 3)) == Approx(2.0));          // exact outside
  CHECK(make_intersection(a, b)->distance(V(0, 0, 0)) == Approx(0.0));   // they share x = 0
  CHECK(make_difference(a, b)->distance(V(-0.5, 0, 0)) == Approx(-0.5)); // max(-0.5, -(0.5))
  CHECK(make_complement(a)->distance(V(-1, 0, 0)) == Approx(1.0));
  const auto moved = make_transformed(a, Eigen::AngleAxisd(M_PI, V::UnitZ()).toRotationMatrix(), V(0, 0, 5));
  CHECK(moved->distance(V(1, 0, 5)) == Approx(-1.0));  // centre (-1,0,0) maps to (1,0,5)
}

TEST_CASE("the tote cavity is exact across the bin/hopper junction where a union is not", "[geometry]") {
  // 1 mm above the junction on the centre line the nearest wall is a hopper
  // wall, whose plane has outward normal (H_hop, 0, -(W - a)/2) / slant and
  // passes through (W/2, 0, 0): distance (H_hop W/2 + 0.001 (W - a)/2) / slant.
  const ToteParams t;
  const V p(0, 0, 0.001);
  const double run = 0.5 * (t.bin_width - t.outlet_width), slant = std::hypot(t.hopper_height, run);
  const double nearest = (t.hopper_height * 0.5 * t.bin_width + 0.001 * run) / slant;
  CHECK(make_tote_cavity(t)->distance(p) == Approx(-nearest));
  const auto naive = make_union(
      make_box(V(0, 0, 0.5 * t.bin_height), V(0.5 * t.bin_width, 0.5 * t.bin_width, 0.5 * t.bin_height)),
      make_square_frustum(-t.hopper_height, 0.5 * t.outlet_width, 0.0, 0.5 * t.bin_width));
  CHECK(naive->distance(p) == Approx(-0.001));  // the box's own bottom face: a false wall
}

TEST_CASE("malformed primitives are rejected with a clear error", "[geometry]") {
  using tumble::InputError;
  CHECK_THROWS_AS(make_box(V(0, 0, 0), V(1, -1, 1)), InputError);
  CHECK_THROWS_AS(make_box(V(0, 0, 0), V(1, 1, 1), 2.0 * Eigen::Matrix3d::Identity()), InputError);
  CHECK_THROWS_AS(make_cylinder(V(0, 0, 0), V(0, 0, 0), 1.0, 1.0), InputError);
  CHECK_THROWS_AS(make_square_frustum(1.0, 1.0, 0.0, 1.0), InputError);
  // A non-convex "polyhedron": a cube with one vertex pushed inwards.
  std::vector<V> v{V(0, 0, 0), V(1, 0, 0), V(1, 1, 0), V(0, 1, 0),
                   V(0, 0, 1), V(1, 0, 1), V(1, 1, 1), V(0.3, 0.7, 0.4)};
  const std::vector<std::vector<int>> faces = {{0, 1, 2, 3}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                               {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  CHECK_THROWS_WITH(make_convex_polyhedron(v, faces), Catch::Contains("not"));
}
