// [[body]] in a blender world: the fill lays no bead inside or against a
// mesh body (one turning, one fixed), the free volume is the vessel's less
// the bodies' union (within the grid's accuracy; overlapping bodies counted
// once), each body is one grid wall with its rotating flag, and a body the
// turning walls would pass through (or one wholly in the walls) is refused.
// Host only (toml++, the geometry library).
#include "tumble/source_paths.hpp"
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "app/blender_setup.hpp"
#include "config/case_file.hpp"
#include "core/error.hpp"
#include "geometry/sdf_grid.hpp"
#include "../geometry/mesh_fixtures.hpp"
#include "../unit/case_test_support.hpp"

using namespace tumble;
using tumble::config::testing::line_tag;
using tumble::config::testing::replaced;
using tumble::config::testing::small_blender;

namespace {

// An ASCII STL of a 40 mm cube centred at the origin, in millimetres.
void write_cube_stl(const std::string& path) {
  tumble::geometry::testing::write_ascii_stl(tumble::geometry::testing::cube_mesh(Eigen::Vector3d::Zero(), 20.0), path);
}

// small_blender without its baffle, on a 4 mm grid, with `fill` for its
// [fill] and `bodies` after it, written beside cube.stl in `name`'s folder.
config::CaseConfig body_case(const std::string& name, const std::string& fill, const std::string& bodies,
                             std::string* text_out = nullptr) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(TUMBLE_TEST_TMP) / "mesh_body";
  fs::create_directories(dir);
  write_cube_stl((dir / "cube.stl").string());
  const std::string text =
      replaced(small_blender, "[fill]\ncount = 1000\n", "[baffle]\nenabled = false\n\n[grid]\nspacing = 0.004\n\n" + fill) +
      bodies;
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  if (text_out) *text_out = text;
  config::CaseConfig c = config::read_case(path);
  c.blender->grid_cache = (dir / "grid-cache").string();
  return c;
}

std::string cube_body(const std::string& name, const std::string& translation, bool rotating) {
  return "\n[[body]]\nname = \"" + name + "\"\nmesh = \"cube.stl\"\nscale = 0.001\ntranslation = " + translation +
         (rotating ? "\n" : "\nrotating = false\n");
}

}  // namespace

TEST_CASE("[[body]]: the fill keeps out of turning and fixed mesh bodies; the free volume loses theirs", "[blender][unit]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(TUMBLE_TEST_TMP) / "mesh_body";
  fs::create_directories(dir);
  write_cube_stl((dir / "cube.stl").string());
  // A turning cube low in the hopper, under the bed of 800 beads, and a fixed
  // one at the axis centre (0, 0, 77.5 mm), which the tote's walls turn
  // round without touching.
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
translation = [0.0, 0.0, 0.0775]
rotating = false
)";
  const std::string path = (dir / "bodies.toml").string();
  std::ofstream(path) << text;
  config::CaseConfig c = config::read_case(path);
  c.blender->grid_cache = (dir / "grid-cache").string();
  std::vector<std::string> log;
  const app::BlenderWorld w = app::make_blender_world(c, log);

  REQUIRE(w.model.particles.size() == 800);
  const double centres[2][2] = {{-0.03, -0.09}, {0.0, 0.0775}};  // x, z
  long near_bodies = 0;  // beads in the layer next to a cube: the test sees the cubes among the beads
  for (const ParticleSpec& p : w.model.particles)
    for (const auto& [cx, cz] : centres) {
      // Distance from the bead's centre to the cube [cx +- 0.02] x [+-0.02] x [cz +- 0.02].
      const double dx = std::max(std::abs(p.x.x - cx) - 0.02, 0.0), dy = std::max(std::abs(p.x.y) - 0.02, 0.0),
                   dz = std::max(std::abs(p.x.z - cz) - 0.02, 0.0);
      const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
      CHECK(d > p.radius);
      if (d < 3 * p.radius) ++near_bodies;
    }
  CHECK(near_bodies > 0);

  // The free volume: the vessel grid's less the bodies' union measured on
  // its nodes (app::material_volume); for these two apart, each body grid's
  // material, the cube's 64 cm3 within the grid's accuracy (the 4 mm grid, a
  // tenth of the cube's side, gives 6 % more). The union on the vessel's
  // nodes and the sum on the bodies' own nodes differ only by where the
  // nodes fall on the cubes' edges: within the edge term itself, (pi/4 +
  // 1)/4 h^2 per unit length (docs/geometry.md), 3.4 cm3 a cube.
  const app::VesselGrids g = app::make_vessel_grids(c);
  REQUIRE(g.bodies.size() == 2);
  double bodies = 0;
  for (const geometry::SdfGrid& b : g.bodies) {
    CHECK(geometry::solid_volume(b) == Approx(6.4e-5).epsilon(0.1));
    bodies += geometry::solid_volume(b);
  }
  const double edge_term = (M_PI / 4 + 1) / 4 * 0.004 * 0.004 * 12 * 0.04;
  CHECK(std::abs(app::material_volume(g) - bodies) < 2 * edge_term);
  CHECK(w.free_volume == Approx(geometry::free_volume(g.vessel) - app::material_volume(g)).epsilon(1e-12));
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

TEST_CASE("overlapping [[body]]s take their union from the free volume once", "[blender][unit]") {
  // Two turning 40 mm cubes low in the hopper, their centres 20 mm apart
  // along x: 64 cm3 each, 32 cm3 shared, 96 cm3 together. The free volume
  // loses 96 cm3 within the smoothed union's edge term (560 mm of edges at
  // 4 mm: 4.0 cm3; bound twice that), not the 128 cm3 of the two apart.
  const config::CaseConfig c = body_case("overlap.toml", "[fill]\ncount = 100\ndiameter = 0.01\n",
                                         cube_body("a", "[-0.03, 0.0, -0.09]", true) +
                                             cube_body("b", "[-0.01, 0.0, -0.09]", true));
  const app::VesselGrids g = app::make_vessel_grids(c);
  const double edge_term = (M_PI / 4 + 1) / 4 * 0.004 * 0.004 * 0.56;
  const double taken = app::material_volume(g);
  CHECK(std::abs(taken - 96e-6) < 2 * edge_term);
  CHECK(geometry::solid_volume(g.bodies[0]) + geometry::solid_volume(g.bodies[1]) - taken ==
        Approx(32e-6).margin(4 * edge_term));
  std::vector<std::string> log;
  const app::BlenderWorld w = app::make_blender_world(c, log);
  CHECK(w.free_volume == Approx(geometry::free_volume(g.vessel) - taken).epsilon(1e-12));
}

TEST_CASE("a fixed [[body]] the turning walls would reach is refused, naming the body, angle, point and depth",
          "[blender][unit]") {
  // The fixed cube low in the hopper, where the turning tote's lid passes
  // (the axis is 77.5 mm below the lid and the cube 147 to 187 mm below the
  // axis centre): the walls go through it.
  std::string text;
  const config::CaseConfig low = body_case("fixed_low.toml", "[fill]\ncount = 100\ndiameter = 0.01\n",
                                           cube_body("low cube", "[0.03, 0.0, -0.09]", false), &text);
  const std::string where = low.path + line_tag(text, "[[body]]") + " [[body]] #0 mesh (\"low cube\", fixed in the lab frame";
  CHECK_THROWS_WITH(app::make_vessel_grids(low), Catch::Contains(where) &&
                                                    Catch::Contains("the turning vessel's walls pass through the body") &&
                                                    Catch::Contains("mm into the walls") &&
                                                    Catch::Contains("deg about its axis") &&
                                                    Catch::Contains("the body's point (") &&
                                                    Catch::Contains("rotating = true"));
  std::vector<std::string> log;
  CHECK_THROWS_AS(app::make_blender_world(low, log), InputError);
  // Turning with the vessel, the same cube is accepted.
  CHECK_NOTHROW(app::make_vessel_grids(body_case("turning_low.toml", "[fill]\ncount = 100\ndiameter = 0.01\n",
                                                 cube_body("low cube", "[0.03, 0.0, -0.09]", true))));

  // At the axis centre it clears the walls by the lid's 77.5 mm less its
  // corners' distance from the axis (30 degrees from x in the xy-plane):
  // sqrt(3 * 20^2 - (20 (cos 30 - sin 30))^2) = 33.86 mm, so 43.64 mm; with
  // beads of 100 mm (radius 50 mm) it is refused, naming that gap. The lid
  // is flat (the grid exact there) and the corners are vertices; the
  // angular step of 4 mm misses the extreme by 33.86 (1 - cos(2 / 33.86)) =
  // 0.06 mm.
  const config::CaseConfig centred = body_case("fixed_centre.toml", "[fill]\ncount = 10\ndiameter = 0.1\n",
                                               cube_body("centre cube", "[0.0, 0.0, 0.0775]", false));
  try {
    app::make_vessel_grids(centred);
    FAIL("a fixed body 43.6 mm from the walls is accepted with beads of radius 50 mm");
  } catch (const InputError& e) {
    const std::string msg = e.what();
    INFO(msg);
    std::smatch m;
    REQUIRE(std::regex_search(msg, m, std::regex("comes within ([0-9.]+) mm of the walls")));
    CHECK(std::stod(m[1]) == Approx(77.5 - std::sqrt(1200 - std::pow(20 * (std::sqrt(3.0) / 2 - 0.5), 2))).margin(0.1));
    CHECK(msg.find("largest bead radius (50 mm)") != std::string::npos);
  }
  // With beads of 10 mm it is accepted (the first test case's fixed cube).
}

TEST_CASE("a [[body]] wholly in the vessel's walls is refused", "[blender][unit]") {
  // A cube in the tote's box beside the hopper: at z = -120 mm the hopper
  // is 55 mm from the centre line, the cube 80 to 120 mm along x and y.
  std::string text;
  const config::CaseConfig c = body_case("in_walls.toml", "[fill]\ncount = 100\ndiameter = 0.01\n",
                                         cube_body("buried", "[0.1, 0.1, -0.12]", true), &text);
  CHECK_THROWS_WITH(app::make_vessel_grids(c),
                    Catch::Contains(c.path + line_tag(text, "[[body]]") + " [[body]] #0 mesh (\"buried\"") &&
                        Catch::Contains("no point of the body lies in the vessel's free volume"));
}
