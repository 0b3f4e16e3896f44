// [[body]] in a blender world: the fill lays no bead inside or against a
// mesh body (one turning, one fixed), the free volume is the vessel's less
// the bodies' (within the grid's accuracy), and each body is one grid wall
// with its rotating flag. Host only (toml++, the geometry library).
#include "tumble/source_paths.hpp"
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "app/blender_setup.hpp"
#include "config/case_file.hpp"
#include "geometry/sdf_grid.hpp"
#include "../geometry/mesh_fixtures.hpp"
#include "../unit/case_test_support.hpp"

using namespace tumble;
using tumble::config::testing::replaced;
using tumble::config::testing::small_blender;

namespace {

// An ASCII STL of a 40 mm cube centred at the origin, in millimetres.
void write_cube_stl(const std::string& path) {
  tumble::geometry::testing::write_ascii_stl(tumble::geometry::testing::cube_mesh(Eigen::Vector3d::Zero(), 20.0), path);
}

}  // namespace

TEST_CASE("[[body]]: the fill keeps out of turning and fixed mesh bodies; the free volume loses theirs", "[blender][unit]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(TUMBLE_TEST_TMP) / "mesh_body";
  fs::create_directories(dir);
  write_cube_stl((dir / "cube.stl").string());
  // Cubes low in the hopper, under the bed of 800 beads: one turning, one fixed.
  const std::string text = replaced(small_blender, "[fill]\ncount = 1000\n",
                                     "[baffle]\nenabled = false\n\n[grid]\nspacing = 0.004\n\n"
                                     "[fill]\ncount = 800\ndiameter = 0.01\n") +
                            R"(
[[body]]
mesh = "cube.stl"
scale = 0.001
translation = [-0.03, 0.0, -0.09]

[[body]]
name = "fixed cube"
mesh = "cube.stl"
scale = 0.001
translation = [0.03, 0.0, -0.09]
rotating = false
)";
  const std::string path = (dir / "bodies.toml").string();
  std::ofstream(path) << text;
  config::CaseConfig c = config::read_case(path);
  c.blender->grid_cache = (dir / "grid-cache").string();
  std::vector<std::string> log;
  const app::BlenderWorld w = app::make_blender_world(c, log);

  REQUIRE(w.model.particles.size() == 800);
  const double centres[2] = {-0.03, 0.03};
  long near_bodies = 0;  // beads in the layer next to a cube: the test sees the cubes among the beads
  for (const ParticleSpec& p : w.model.particles)
    for (double cx : centres) {
      // Distance from the bead's centre to the cube [cx +- 0.02] x [+-0.02] x [-0.09 +- 0.02].
      const double dx = std::max(std::abs(p.x.x - cx) - 0.02, 0.0), dy = std::max(std::abs(p.x.y) - 0.02, 0.0),
                   dz = std::max(std::abs(p.x.z + 0.09) - 0.02, 0.0);
      const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
      CHECK(d > p.radius);
      if (d < 3 * p.radius) ++near_bodies;
    }
  CHECK(near_bodies > 0);

  // The free volume: the vessel grid's less each body grid's material, which
  // is the cube's 64 cm3 within the grid's accuracy (the 4 mm grid, a tenth
  // of the cube's side, gives 6 % more).
  const app::VesselGrids g = app::make_vessel_grids(c);
  REQUIRE(g.bodies.size() == 2);
  double bodies = 0;
  for (const geometry::SdfGrid& b : g.bodies) {
    CHECK(geometry::solid_volume(b) == Approx(6.4e-5).epsilon(0.1));
    bodies += geometry::solid_volume(b);
  }
  CHECK(w.free_volume == Approx(geometry::free_volume(g.vessel) - bodies).epsilon(1e-12));
  CHECK(g.closed_form_volume == Approx(geometry::vessel_volume_closed_form(c.blender->vessel) - 2 * 6.4e-5).epsilon(1e-9));
  int grid_walls = 0;
  for (const WallInput& wall : w.model.walls)
    if (wall.name == "body 0" || wall.name == "fixed cube") {
      CHECK(wall.spec.rotating == (wall.name == "body 0"));
      CHECK(wall.spec.kind == WallKind::grid);
      ++grid_walls;
    }
  CHECK(grid_walls == 2);
}
