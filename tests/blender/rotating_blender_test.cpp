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
