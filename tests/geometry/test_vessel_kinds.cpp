// The built-in vessels other than the Gallay tote (geometry/vessel.hpp):
// voxelised free volume against each closed form, exact distances at points
// where they are known, surfaces, and parameter checks.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <random>

#include "core/error.hpp"
#include "geometry/exact_surfaces.hpp"
#include "geometry/sdf_grid.hpp"
#include "geometry/vessel.hpp"

using namespace tumble::geometry;
using V = Eigen::Vector3d;

namespace {

// Voxelised free volume at spacing h against the closed form. The erf
// smoothing of free_volume is second order (sdf_grid.hpp): at h = 2 mm the
// edge terms of these vessels (metres of edge, c h^2 per metre) stay below
// 0.3 % of litres of volume; 0.5 % is the tote test's bound.
double relative_volume_error(const VesselParams& v, double h) {
  const SdfGrid g = voxelise(*make_vessel_walls(v), vessel_bounds(v), h, 5 * h);
  const double grid = free_volume(g), exact = vessel_volume_closed_form(v);
  std::printf("[geometry] %s at %.1f mm: free volume %.5f L from the grid, %.5f L closed form, relative error %+.2e\n",
              vessel_type(v).c_str(), h * 1e3, grid * 1e3, exact * 1e3, (grid - exact) / exact);
  return (grid - exact) / exact;
}

// |grad phi| = 1 away from the medial axis, checked by central differences
// on random points of the free volume, and the surface's enclosed volume
// against the closed form (polygons inscribed in circles: 96 sides lose
// 1 - sin(2 pi/96) / (2 pi/96) = 0.07 % of a circle's area).
void check_distance_field(const VesselParams& v, int samples) {
  const SolidPtr s = make_vessel_walls(v);
  const BoundingBox b = vessel_bounds(v);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  int checked = 0, eikonal = 0;
  for (int i = 0; i < samples; ++i) {
    const V p = b.lo + (b.hi - b.lo).cwiseProduct(V(u(rng), u(rng), u(rng)));
    if (s->distance(p) < 1e-3) continue;
    ++checked;
    if (std::abs(numerical_gradient(*s, p, 1e-6).norm() - 1.0) < 1e-4) ++eikonal;
  }
  // The medial axis (where two walls are equally near) is a set of measure
  // zero; a central difference straddles it in a few samples.
  CHECK(checked > samples / 10);
  CHECK(eikonal >= 0.97 * checked);
  const double enclosed = enclosed_volume(vessel_surface(v));
  INFO(vessel_type(v) << ": surface encloses " << enclosed << " m^3");
  CHECK(enclosed < 0);  // normals into the free volume: the divergence theorem counts it negative
  CHECK(std::abs(-enclosed / vessel_volume_closed_form(v) - 1.0) < 2e-3);
}

}  // namespace

TEST_CASE("Bohle tote: voxelised volume within 0.5 percent of the bin plus the cone's frustum", "[geometry]") {
  const BohleToteParams p;
  // 0.25^2 0.155 + pi 0.15 / 3 (0.125^2 + 0.125 0.0375 + 0.0375^2)
  CHECK(vessel_volume_closed_form(p) == Approx(0.0096875 + M_PI * 0.05 * (0.015625 + 0.0046875 + 0.00140625)));
  CHECK(std::abs(relative_volume_error(p, 0.002)) < 0.005);
  check_distance_field(p, 3000);
  const SolidPtr s = make_vessel_walls(p);
  // On the ledge's corner, 10 mm above the floor: the floor is the nearest wall.
  CHECK(s->distance(V(0.115, 0.115, 0.010)) == Approx(0.010));
  // Just above and below the cone's opening, on the axis: the junction is
  // no wall, the distance runs on smoothly through it.
  CHECK(s->distance(V(0.0, 0.0, 0.001)) == Approx(s->distance(V(0.0, 0.0, -0.001))).epsilon(0.02));
  // In the cone on its axis, 50 mm above the outlet: the cone's wall is at
  // r(z) cos(beta) with beta its half angle, nearer than the outlet.
  const double beta = std::atan2(0.125 - 0.0375, 0.15);
  const double r_at = 0.0375 + 0.05 * std::tan(beta);
  CHECK(s->distance(V(0, 0, -0.10)) == Approx(std::min(0.05, r_at * std::cos(beta))).epsilon(1e-12));
}

TEST_CASE("V-blender: voxelised volume within 0.5 percent of 2 pi R^2 L", "[geometry]") {
  const VBlenderParams p;
  CHECK(vessel_volume_closed_form(p) == Approx(2 * M_PI * 0.06 * 0.06 * 0.2).epsilon(1e-14));
  CHECK(std::abs(relative_volume_error(p, 0.002)) < 0.005);
  check_distance_field(p, 3000);
  const SolidPtr s = make_vessel_walls(p);
  const double a = 0.5 * p.angle_deg * M_PI / 180.0;
  const V axis(std::sin(a), 0, std::cos(a));
  // On arm +x's axis, 20 mm below its cap: the cap is nearest (R = 60 mm).
  CHECK(s->distance(0.18 * axis) == Approx(0.02).epsilon(1e-12));
  // On the axis half-way up, 10 mm off it sideways (y): 50 mm from the wall.
  CHECK(s->distance(0.1 * axis + V(0, 0.01, 0)) == Approx(0.05).epsilon(1e-12));
  // The mitre plane is no wall: on it, inside the lens, the distance is the
  // same on both sides (the mirror image) and positive.
  const V on_mitre(0, 0, 0.02);
  CHECK(s->distance(on_mitre) > 0.02);
  CHECK(s->distance(on_mitre + V(1e-4, 0, 0)) == Approx(s->distance(on_mitre - V(1e-4, 0, 0))).epsilon(1e-12));
  // Below the V's lowest point (on the mitre ellipse, z = -R / sin a).
  CHECK(s->distance(V(0, 0, -0.06 / std::sin(a) - 0.01)) == Approx(-0.01).epsilon(1e-9));
  // The ellipse distance of Eberly's method against points on the ellipse's axes.
  CHECK(distance_to_ellipse(0, 0, 2, 1) == Approx(1.0));
  CHECK(distance_to_ellipse(3, 0, 2, 1) == Approx(1.0));
  CHECK(distance_to_ellipse(0, 0.5, 2, 1) == Approx(0.5));
  CHECK(distance_to_ellipse(std::sqrt(2.0), std::sqrt(0.5), 2, 1) == Approx(0.0).margin(1e-12));
}

TEST_CASE("double cone: voxelised volume within 0.5 percent of band plus two frusta", "[geometry]") {
  const DoubleConeParams p;
  CHECK(vessel_volume_closed_form(p) ==
        Approx(M_PI * 0.0144 * 0.05 + 2 * M_PI * 0.1 / 3 * (0.0144 + 0.0036 + 0.0009)).epsilon(1e-14));
  CHECK(std::abs(relative_volume_error(p, 0.002)) < 0.005);
  check_distance_field(p, 3000);
  const SolidPtr s = make_vessel_walls(p);
  CHECK(s->distance(V(0.11, 0, 0)) == Approx(0.01).epsilon(1e-12));   // the band
  CHECK(s->distance(V(0, 0, 0.115)) == Approx(0.01).epsilon(1e-12));  // 10 mm under the top end
}

TEST_CASE("drum with lifters: voxelised volume within 0.5 percent of the cylinder less the bars", "[geometry]") {
  DrumParams p;
  CHECK(vessel_volume_closed_form(p) == Approx(M_PI * 0.01 * 0.15).epsilon(1e-14));
  p.lifters = 6;
  const double a = 0.005, r = 0.1;
  const double bar = a * std::sqrt(r * r - a * a) + r * r * std::asin(a / r) - 2 * a * (r - 0.015);
  CHECK(vessel_volume_closed_form(p) == Approx(M_PI * 0.01 * 0.15 - 6 * 0.15 * bar).epsilon(1e-12));
  CHECK(std::abs(relative_volume_error(p, 0.002)) < 0.005);
  check_distance_field(p, 3000);
  const SolidPtr s = make_vessel_walls(p);
  CHECK(s->distance(V(0, 0, -0.07)) == Approx(0.015).epsilon(1e-12));  // over the bottom lifter's face (at r = 0.085)
  CHECK(s->distance(V(0.0, 0.07, 0)) == Approx(0.03).epsilon(1e-12));  // between lifters, 30 mm from the wall (the caps 75 mm)
}

TEST_CASE("drum with fixed end plates: an open grid whose free volume between the plates is the closed form", "[geometry]") {
  DrumParams p;
  p.lifters = 6;
  DrumParams turning = p;
  p.ends = DrumEnds::fixed;
  // The plates close the same cylinder: the same pi R^2 L - n L A.
  CHECK(vessel_volume_closed_form(p) == vessel_volume_closed_form(turning));
  const std::vector<FacePlane> plates = vessel_fixed_planes(p);
  REQUIRE(plates.size() == 2);
  CHECK(plates[0].point.x() == -0.075);
  CHECK(plates[0].normal == V(1, 0, 0));
  CHECK(plates[1].point.x() == 0.075);
  CHECK(plates[1].normal == V(-1, 0, 0));
  CHECK(vessel_fixed_planes(turning).empty());

  // The turning walls have no ends: on the axis 2 mm inside a plate, and
  // 10 mm beyond it, the nearest wall is a lifter's face (r = 85 mm), where
  // the turning drum's cap is 2 mm away.
  const SolidPtr s = make_vessel_walls(p);
  CHECK(s->distance(V(0.073, 0, 0)) == Approx(0.085).epsilon(1e-12));
  CHECK(s->distance(V(0.085, 0, 0)) == Approx(0.085).epsilon(1e-12));
  CHECK(make_vessel_walls(turning)->distance(V(0.073, 0, 0)) == Approx(0.002).epsilon(1e-12));

  // The grid: its own free volume runs out through the open ends to the
  // node box (5 spacings past each plate: (L + 10 h) / L = 1.13 of the
  // drum), and between the plates it is the closed form within the bound
  // of the turning drum's test (0.5 %).
  const double h = 0.002;
  const SdfGrid g = voxelise_vessel(p, h);
  const double exact = vessel_volume_closed_form(p), open = free_volume(g), between = free_volume(g, plates);
  std::printf("[geometry] drum, fixed ends, at 2 mm: free volume %.5f L between the plates, %.5f L in the whole open "
              "grid, %.5f L closed form, relative error %+.2e\n",
              between * 1e3, open * 1e3, exact * 1e3, (between - exact) / exact);
  CHECK(open > 1.1 * exact);
  CHECK(std::abs(between / exact - 1.0) < 0.005);
  // The turning drum's grid measured with no planes is bitwise the old figure.
  const SdfGrid gt = voxelise_vessel(turning, h);
  CHECK(free_volume(gt, {}) == free_volume(gt));

  // Surfaces: the shell is an open tube and the plates two 96-gon fans at
  // x = +-L/2; together they enclose the closed form (96-gons lose 0.07 %).
  const SurfaceMesh tube = vessel_surface(p), discs = vessel_fixed_surface(p);
  CHECK(discs.triangles.size() == 2 * 96);
  for (const auto& t : discs.triangles)
    for (int c : t) CHECK(std::abs(discs.vertices[c].x()) == Approx(0.075).epsilon(1e-12));
  CHECK(tube.triangles.size() + discs.triangles.size() == vessel_surface(turning).triangles.size());
  const double enclosed = enclosed_volume(tube) + enclosed_volume(discs);
  CHECK(enclosed < 0);  // normals into the free volume
  CHECK(std::abs(-enclosed / exact - 1.0) < 2e-3);
  CHECK(vessel_fixed_surface(turning).triangles.empty());
  // The cache keys differ, and the turning drum's is the one it had.
  CHECK(canonical_text(VesselParams{p}) != canonical_text(VesselParams{turning}));
  CHECK(canonical_text(VesselParams{turning}).find("drum.end_caps=true\n") != std::string::npos);
}

TEST_CASE("vessel parameters out of range name the parameter", "[geometry]") {
  BohleToteParams b;
  b.outlet_diameter = 0.3;
  CHECK_THROWS_WITH(make_vessel_walls(b), Catch::Contains("bohle_tote.outlet_diameter"));
  VBlenderParams v;
  v.arm_length = 0.05;
  CHECK_THROWS_WITH(make_vessel_walls(v), Catch::Contains("v_blender.arm_length"));
  DoubleConeParams d;
  d.end_radius = 0.2;
  CHECK_THROWS_WITH(vessel_volume_closed_form(d), Catch::Contains("double_cone.end_radius"));
  DrumParams r;
  r.lifters = 40;
  r.lifter_width = 0.03;
  CHECK_THROWS_WITH(make_vessel_walls(r), Catch::Contains("drum.lifter_width"));
}

TEST_CASE("each vessel's cache text names its type and changes with every parameter", "[geometry]") {
  CHECK(canonical_text(VesselParams{ToteParams{}}) == canonical_text(ToteParams{}));  // the tote's keys stay
  DrumParams d;
  const std::string base = canonical_text(VesselParams{d});
  CHECK(base.find("vessel.type=drum") != std::string::npos);
  d.lifters = 3;
  CHECK(canonical_text(VesselParams{d}) != base);
  CHECK(canonical_text(VesselParams{VBlenderParams{}}) != canonical_text(VesselParams{DoubleConeParams{}}));
}
