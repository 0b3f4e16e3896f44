// A mesh vessel whose mesh is the vessel's material (inside = "walls",
// geometry/mesh_vessel.hpp): a thick-walled hollow cube written as an ASCII
// STL, its cavity found on the grid by the flood fill, the cavity's volume
// and the node distances against the exact ones; a mesh without a cavity
// and one with two are refused.
#include "tumble/source_paths.hpp"
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "core/error.hpp"
#include "geometry/sdf_grid.hpp"
#include "geometry/vessel.hpp"
#include "mesh_fixtures.hpp"

using namespace tumble::geometry;
using V = Eigen::Vector3d;

namespace {

// The inner cube turned inside out (its triangles face into the cavity, as
// a CAD export of a hollow body has them) appended to `outer`.
TriangleMesh with_hole(TriangleMesh outer, const TriangleMesh& hole) {
  const int base = static_cast<int>(outer.vertices.size());
  outer.vertices.insert(outer.vertices.end(), hole.vertices.begin(), hole.vertices.end());
  for (const auto& t : hole.triangles) outer.triangles.push_back({base + t[0], base + t[2], base + t[1]});
  return outer;
}

MeshVesselParams walls_mesh(const TriangleMesh& m, const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(TUMBLE_TEST_TMP) / "mesh_walls";
  fs::create_directories(dir);
  const std::string path = (dir / name).string();
  testing::write_ascii_stl(m, path);
  MeshVesselParams p = load_mesh_vessel(path, MeshPlacement{});
  p.walls_inside = true;
  return p;
}

// Distance from x to the axis-aligned cube of half side a about the origin,
// outside it (0 inside), and inside it to its faces (0 outside).
double outside_cube(const V& x, double a) { return (x.cwiseAbs().array() - a).max(0.0).matrix().norm(); }
double inside_cube(const V& x, double a) { return std::max(a - x.cwiseAbs().maxCoeff(), 0.0); }

}  // namespace

TEST_CASE("inside = walls: a hollow cube's cavity is the free volume, with exact distances beside it", "[geometry]") {
  // Outer cube 120 mm, cavity 100 mm: walls 10 mm thick, the cavity 1 L.
  const double a_out = 0.06, a_in = 0.05;
  const MeshVesselParams p =
      walls_mesh(with_hole(testing::cube_mesh(V::Zero(), a_out), testing::cube_mesh(V::Zero(), a_in)), "hollow_cube.stl");
  testing::write_ascii_stl(testing::cube_mesh(V::Zero(), a_in),
                           (std::filesystem::path(TUMBLE_TEST_TMP) / "mesh_walls" / "inner_cube.stl").string());
  // The closed form is the inner shell's volume, not the material's 0.728 L.
  // (assimp reads the STL in single precision: 1e-7.)
  CHECK(std::abs(p.report.signed_volume) == Approx(8 * (a_out * a_out * a_out - a_in * a_in * a_in)).epsilon(1e-6));
  CHECK(vessel_volume_closed_form(VesselParams{p}) == Approx(1e-3).epsilon(1e-6));
  CHECK_THROWS_AS(make_vessel_walls(VesselParams{p}), std::logic_error);

  // 2 mm: the walls are 5 spacings thick. The cube's edges and corners
  // cost the erf step c h^2 per unit of edge (sdf_grid.hpp), the same for
  // the cavity as for the inner cube alone as an inside = "free" mesh: the
  // two agree within 0.1 %, and the closed form within 0.5 %.
  const double h = 0.002;
  const SdfGrid g = voxelise_vessel(VesselParams{p}, h);
  const double cavity = free_volume(g);
  const MeshVesselParams free_cube = load_mesh_vessel(
      (std::filesystem::path(TUMBLE_TEST_TMP) / "mesh_walls" / "inner_cube.stl").string(), MeshPlacement{});
  const double alone = free_volume(voxelise_vessel(VesselParams{free_cube}, h));
  std::printf("[geometry] hollow cube mesh, inside = walls, at 2 mm: cavity %.5f L from the grid, the inner cube alone "
              "(inside = free) %.5f L, 1 L closed form (%+.2e)\n", cavity * 1e3, alone * 1e3, cavity / 1e-3 - 1.0);
  CHECK(std::abs(cavity / alone - 1.0) < 1e-3);
  CHECK(std::abs(cavity / 1e-3 - 1.0) < 0.005);

  // Every node against the exact distances (nodes within 1e-8 m of a face
  // left out: their side is a matter of rounding; the STL holds floats).
  const GridShape& s = g.shape;
  long in_cavity = 0, beside = 0, beyond = 0;
  for (int k = 0; k < s.n[2]; ++k)
    for (int j = 0; j < s.n[1]; ++j)
      for (int i = 0; i < s.n[0]; ++i) {
        const V x(s.origin[0] + h * i, s.origin[1] + h * j, s.origin[2] + h * k);
        const double m = x.cwiseAbs().maxCoeff();
        if (std::abs(m - a_in) < 1e-8 || std::abs(m - a_out) < 1e-8) continue;
        const double phi = g.phi[grid_node_index(s, i, j, k)];
        const double to_cavity = outside_cube(x, a_in);   // the wall's exact distance outside the cavity
        const double to_outer = m < a_out ? inside_cube(x, a_out) : outside_cube(x, a_out);
        INFO("node (" << x.x() << ", " << x.y() << ", " << x.z() << "), phi " << phi);
        if (m < a_in) {
          // In the cavity: the distance to the inner faces, exact.
          ++in_cavity;
          REQUIRE(phi == Approx(inside_cube(x, a_in)).margin(1e-8));
        } else if (m < a_out && to_cavity < to_outer) {
          // In the material, nearer the inner wall: minus the exact distance to the cavity.
          ++beside;
          REQUIRE(phi == Approx(-to_cavity).margin(1e-8));
        } else {
          // Nearer the outer skin or outside: never above minus the
          // distance to the mesh nor more than a spacing below minus the
          // distance to the cavity, and exactly that off the cavity's
          // faces (the tangent plane at the nearest cavity node is the face).
          ++beyond;
          REQUIRE(phi <= -std::min(to_cavity, to_outer) + 1e-8);  // float vertices: 1e-9
          REQUIRE(-phi <= to_cavity + h);
          if (std::abs(x.y()) < a_in - h && std::abs(x.z()) < a_in - h) REQUIRE(-phi == Approx(to_cavity).margin(1e-6));
        }
      }
  CHECK(in_cavity > 30000);
  CHECK(beside > 1000);
  CHECK(beyond > 1000);
}

TEST_CASE("inside = walls: a mesh with no cavity, or with two, is refused", "[geometry]") {
  const MeshVesselParams solid = walls_mesh(testing::cube_mesh(V::Zero(), 0.05), "solid_cube.stl");
  CHECK_THROWS_WITH(voxelise_vessel(VesselParams{solid}, 0.004),
                    Catch::Contains("geometry: mesh vessel: the mesh encloses no cavity") &&
                        Catch::Contains("inside = \"free\" was meant"));
  // A 200 mm block with two 60 mm cavities, centred 50 mm either side of x = 0.
  TriangleMesh two = with_hole(testing::cube_mesh(V::Zero(), 0.1), testing::cube_mesh(V(-0.05, 0, 0), 0.03));
  two = with_hole(two, testing::cube_mesh(V(0.05, 0, 0), 0.03));
  const MeshVesselParams both = walls_mesh(two, "two_cavities.stl");
  CHECK_THROWS_WITH(voxelise_vessel(VesselParams{both}, 0.004),
                    Catch::Contains("the mesh encloses 2 separate cavities") && Catch::Contains("about (-50.0, ") &&
                        Catch::Contains("about (50.0, "));
  // A pocket of a few nodes is not a second cavity: a 2 mm void in the
  // wall of a hollow cube, about the node (48, 0, 0) mm of the 4 mm grid
  // (the only node it holds), becomes wall like the material round it.
  TriangleMesh pocket = with_hole(testing::cube_mesh(V::Zero(), 0.06), testing::cube_mesh(V::Zero(), 0.04));
  pocket = with_hole(pocket, testing::cube_mesh(V(0.048, 0, 0), 0.001));
  const SdfGrid g = voxelise_vessel(VesselParams{walls_mesh(pocket, "pocket.stl")}, 0.004);
  CHECK(sample(g, V(0.048, 0, 0)).phi < 0.0);
  CHECK(sample(g, V(0.036, 0, 0)).phi == Approx(0.004).margin(1e-12));
  const SdfGrid without = voxelise_vessel(
      VesselParams{walls_mesh(with_hole(testing::cube_mesh(V::Zero(), 0.06), testing::cube_mesh(V::Zero(), 0.04)),
                              "no_pocket.stl")},
      0.004);
  CHECK(free_volume(g) == Approx(free_volume(without)).epsilon(1e-3));
}
