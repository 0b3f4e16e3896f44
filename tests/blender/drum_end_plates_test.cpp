// A drum with end_caps = "fixed": the set-up gives it two plane walls at
// rest in the lab frame at its ends, the fill keeps clear of them, and a
// bead pressed against a plate while the drum turns feels only the plate's
// normal push, no friction (its contact has no tangential force and the
// bead no velocity across the axis); the same plate turning with the drum
// drags it round. Host only (toml++, Eigen): every enabled backend through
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
#include "integration/device_info.hpp"
#include "integration/engine.hpp"

using namespace tumble;

namespace {

// cases/drum_fixed_ends_small.toml at 4 mm and 200 beads (the test needs
// the walls, not the bed).
config::CaseConfig fixed_drum_case() {
  std::ifstream in(std::string(TUMBLE_SOURCE_DIR) + "/cases/drum_fixed_ends_small.toml");
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  const auto replace = [&](const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), to);
  };
  replace("fill_fraction = 0.3", "count = 200");
  replace("spacing = 0.002", "spacing = 0.004");
  config::CaseConfig c = config::read_case_text(text, "drum_fixed_ends_small(test)", {});
  c.blender->grid_cache = std::string(TUMBLE_TEST_TMP) + "/grid-cache";
  return c;
}

}  // namespace

TEST_CASE("a drum's fixed end plates are lab-frame planes; a bead against one feels no friction from it while the drum turns",
          "[blender]") {
  const config::CaseConfig c = fixed_drum_case();
  std::vector<std::string> log;
  app::BlenderWorld world = app::make_blender_world(c, log);
  const double l = 0.075;  // half the 150 mm length
  std::vector<int> plates;
  for (std::size_t k = 0; k < world.model.walls.size(); ++k) {
    const WallSpec& w = world.model.walls[k].spec;
    if (world.model.walls[k].name.rfind("end plate", 0) != 0) continue;
    plates.push_back(static_cast<int>(k));
    CHECK(w.kind == WallKind::plane);
    CHECK_FALSE(w.rotating);
    CHECK(std::abs(w.point.x) == l);
    CHECK(w.normal.x == (w.point.x < 0 ? 1.0 : -1.0));  // into the drum
  }
  REQUIRE(plates.size() == 2);
  // The fill: 0.55 of a diameter (plus 2 % of it) clear of either plate.
  REQUIRE(world.model.particles.size() == 200);
  for (const ParticleSpec& p : world.model.particles) CHECK(l - std::abs(p.x.x) > 0.5 * 0.01 + 0.002);
  // The grid's free volume between the plates is the drum's (the 4 mm grid: 1 %).
  CHECK(world.free_volume == Approx(world.closed_form_volume).epsilon(0.01));

  // One bead of 10 mm, 0.1 mm into the +x plate, 50 mm off the axis (clear
  // of the lifters, whose faces are at 85 mm), at rest; no gravity; the
  // drum turning at full speed from the start.
  const std::string backend = GENERATE(from_range(tumble::enabled_backends()));
  INFO("backend " << backend);
  for (bool plate_turns : {false, true}) {
    INFO((plate_turns ? "the plate turning with the drum" : "the plate fixed"));
    Model m = world.model;
    m.particles.assign(1, world.model.particles[0]);
    m.particles[0].x = {l - 0.005 + 1e-4, 0.05, 0.0};
    m.particles[0].v = {0, 0, 0};
    m.gravity = {0, 0, 0};
    m.record_contacts = true;
    for (int k : plates) m.walls[k].spec.rotating = plate_turns;
    m.rotation.enabled = true;
    m.rotation.ramp_time = 0.0;
    m.rotation.start_time = -1.0;  // already at full speed at t = 0 (speed_at is 0 up to the start)
    const std::unique_ptr<Engine> sim = make_engine(backend, m);
    sim->run_steps(1);
    bool touched = false;
    for (const ContactRecord& r : sim->contacts()) {
      if (r.wall != plates[1]) continue;
      touched = true;
      const double ft = std::sqrt(r.tangential[0] * r.tangential[0] + r.tangential[1] * r.tangential[1] +
                                  r.tangential[2] * r.tangential[2]);
      INFO("normal force " << r.normal_force << " N, tangential " << ft << " N");
      CHECK(r.normal_force > 0.0);
      CHECK(r.normal[0] == 1.0);  // towards the plate, along the axis
      if (plate_turns) {
        CHECK(ft > 0.0);  // the turning plate slides under the bead: friction drags it
      } else {
        CHECK(ft == 0.0);  // the plate's surface is at rest: no relative sliding, no friction
      }
    }
    CHECK(touched);
    sim->run_steps(200);
    const HostParticles h = sim->download();
    INFO("velocity " << h.v[0] << ", " << h.v[1] << ", " << h.v[2] << " m/s");
    CHECK(h.v[0] < 0.0);  // pushed off the plate
    if (plate_turns) {
      CHECK(std::hypot(h.v[1], h.v[2]) > 0.0);
    } else {
      CHECK(h.v[1] == 0.0);  // nothing across the axis: the plate does not turn
      CHECK(h.v[2] == 0.0);
    }
  }
}
