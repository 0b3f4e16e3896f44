// The rotating tote blender holds its particles: a small bed (800 beads of
// 10 mm, with and without the baffle) is settled, then turned through two
// revolutions; at every output step (every 1/16 revolution) no particle may
// be outside the vessel or inside the baffle (Engine::check_health throws
// RunAborted then), and the centres must lie in the vessel grid's free
// volume. Host-only (toml++, Eigen): it runs every enabled backend through
// make_engine.
#include "tumble/source_paths.hpp"
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "app/blender_setup.hpp"
#include "config/case_file.hpp"
#include "geometry/grid_sampling.hpp"
#include "integration/device_info.hpp"
#include "integration/engine.hpp"
#include "support/tote_world.hpp"

using namespace tumble;

namespace {

std::string small_case_text(bool baffle) {
  std::ifstream in(std::string(TUMBLE_SOURCE_DIR) + "/cases/tote_small.toml");
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  auto replace = [&](const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), to);
  };
  replace("fill_fraction = 0.3", "count = 800");
  replace("rpm = 20.0", "rpm = 60.0");
  if (!baffle) replace("enabled = true", "enabled = false");
  return text;
}

}  // namespace

TEST_CASE("a rotating blender loses no particle and lets none into the baffle", "[blender]") {
  const std::string backend = GENERATE(from_range(tumble::enabled_backends()));
  INFO("backend " << backend);
  for (bool baffle : {true, false}) {
    config::CaseConfig c = config::read_case_text(small_case_text(baffle), "tote_small(test)", {});
    c.blender->grid_cache = std::string(TUMBLE_TEST_TMP) + "/grid-cache";
    std::vector<std::string> log;
    app::BlenderWorld world = app::make_blender_world(c, log);
    const std::unique_ptr<Engine> sim = make_engine(backend, world.model);
    sim->run_steps(static_cast<long>(0.3 / sim->dt()));  // settle
    sim->check_health();
    RotationSchedule r = world.model.rotation;
    r.enabled = true;
    r.start_time = sim->time();
    sim->set_rotation(r);
    const double revolution = world.revolution_time;
    const auto& vessel = world.model.walls[0];
    for (int k = 1; r.angle_at(sim->time()) < 4 * M_PI; ++k) {
      sim->run_steps(static_cast<long>(revolution / 16 / sim->dt()) + 1);
      INFO("baffle " << baffle << ", output step " << k);
      REQUIRE_NOTHROW(sim->check_health());
      const HostParticles h = sim->download();
      const auto body = app::to_body_frame(h.x, sim->body_motion().rotation, world.model.rotation.centre);
      for (int i = 0; i < h.n; ++i) {
        const auto s = geometry::sample_grid(vessel.spec.grid, vessel.phi.data(), vessel.grad.data(),
                                             Vec3{body[i][0], body[i][1], body[i][2]});
        REQUIRE(s.inside);
        REQUIRE(s.phi > 0.0);
        if (baffle) {
          const auto& b = world.model.walls[1];
          const auto sb = geometry::sample_grid(b.spec.grid, b.phi.data(), b.grad.data(), Vec3{body[i][0], body[i][1], body[i][2]});
          REQUIRE((!sb.inside || sb.phi > 0.0));
        }
      }
    }
  }
}

// The same with the vessel as its exact face planes and the baffle as exact
// solids (`vessel_walls = "planes"`, `[baffle] walls = "solids"`): 16
// walls; after one revolution every centre is in the free volume by the
// exact distances of the host geometry (tests/support: exact_clearance),
// at least half a radius from the vessel and the baffle: the largest
// overlap of a Hertz impact, (15 m v^2 / (16 Y* sqrt(R)))^(2/5), is 0.73 mm
// for these soft 10 mm beads at 1 m/s (about the speed of the avalanche at
// 60 rpm); 2.5 mm would need about 20 m/s.
TEST_CASE("with the vessel as planes and the baffle as solids a rotating blender holds its particles", "[blender]") {
  const std::string backend = GENERATE(from_range(tumble::enabled_backends()));
  INFO("backend " << backend);
  std::string text = small_case_text(true);
  text += "\n";
  const auto at = text.find("[baffle]");
  REQUIRE(at != std::string::npos);
  text.insert(at + 9, "walls = \"solids\"\n");
  const auto b = text.find("[blender]");
  REQUIRE(b != std::string::npos);
  text.insert(b + 10, "vessel_walls = \"planes\"\n");
  config::CaseConfig c = config::read_case_text(text, "tote_small(test)", {});
  c.blender->grid_cache = std::string(TUMBLE_TEST_TMP) + "/grid-cache";
  std::vector<std::string> log;
  app::BlenderWorld world = app::make_blender_world(c, log);
  REQUIRE(world.model.walls.size() == 16);
  CHECK(world.model.walls[10].name == "baffle blade 0");
  CHECK(world.model.walls[15].name == "baffle shaft");
  const std::unique_ptr<Engine> sim = make_engine(backend, world.model);
  sim->run_steps(static_cast<long>(0.3 / sim->dt()));  // settle
  RotationSchedule r = world.model.rotation;
  r.enabled = true;
  r.start_time = sim->time();
  sim->set_rotation(r);
  for (int k = 1; r.angle_at(sim->time()) < 2 * M_PI; ++k) {
    sim->run_steps(static_cast<long>(world.revolution_time / 8 / sim->dt()) + 1);
    INFO("output step " << k);
    REQUIRE_NOTHROW(sim->check_health());
    const HostParticles h = sim->download();
    const auto body = app::to_body_frame(h.x, sim->body_motion().rotation, world.model.rotation.centre);
    std::vector<Vec3> points;
    for (int i = 0; i < h.n; ++i) points.push_back(Vec3{body[i][0], body[i][1], body[i][2]});
    const auto clear = test::exact_clearance(points, true);
    for (int i = 0; i < h.n; ++i) {
      REQUIRE(clear[i].vessel > 0.5 * h.radius[i]);
      REQUIRE(clear[i].baffle > 0.5 * h.radius[i]);
    }
  }
}
