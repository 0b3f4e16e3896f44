// With the axis not offset (0 degrees) and no baffle the tote is mirror
// symmetric about the plane through the centre perpendicular to the axis
// (x = 0, axis along x), so the bed's motion is symmetric about it: the
// centre of mass of the bed in the body frame stays on that plane, within
// 2 % of the bin width (the lattice fill and its jitter are only nearly
// symmetric, and the flow is chaotic), over two revolutions; whereas the bed
// does move: its centre of mass in the perpendicular directions travels by
// more than that. Host-only (toml++, Eigen): it runs every enabled backend
// through make_engine.
#include "tumble/source_paths.hpp"
#include <catch2/catch.hpp>

#include <algorithm>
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

TEST_CASE("without offset and baffle the bed stays symmetric about the mid plane", "[blender]") {
  const std::string backend = GENERATE(from_range(tumble::enabled_backends()));
  INFO("backend " << backend);
  std::ifstream in(std::string(TUMBLE_SOURCE_DIR) + "/cases/tote_small.toml");
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  text.replace(text.find("fill_fraction = 0.3"), std::string("fill_fraction = 0.3").size(), "count = 800");
  config::CaseConfig c = config::read_case_text(text, "tote_small(symmetry)", {"blender.rpm=60", "blender.axis_offset_deg=0",
                                                                                "baffle.enabled=false"});
  c.blender->grid_cache = std::string(TUMBLE_TEST_TMP) + "/grid-cache";
  std::vector<std::string> log;
  app::BlenderWorld world = app::make_blender_world(c, log);
  const std::unique_ptr<Engine> sim = make_engine(backend, world.model);
  sim->run_steps(static_cast<long>(0.3 / sim->dt()));
  RotationSchedule r = world.model.rotation;
  r.enabled = true;
  r.start_time = sim->time();
  sim->set_rotation(r);
  const double width = c.blender->tote()->bin_width;  // the case is the Gallay tote
  double worst = 0, travel = 0;
  double y0 = 0, z0 = 0;
  bool first = true;
  while (r.angle_at(sim->time()) < 4 * M_PI) {
    sim->run_steps(static_cast<long>(world.revolution_time / 32 / sim->dt()) + 1);
    const HostParticles h = sim->download();
    const auto body = app::to_body_frame(h.x, sim->body_motion().rotation, world.model.rotation.centre);
    double cx = 0, cy = 0, cz = 0;
    for (const auto& p : body) {
      cx += p[0];
      cy += p[1];
      cz += p[2];
    }
    cx /= body.size();
    cy /= body.size();
    cz /= body.size();
    if (first) {
      y0 = cy;
      z0 = cz;
      first = false;
    }
    worst = std::max(worst, std::fabs(cx));
    travel = std::max(travel, std::hypot(cy - y0, cz - z0));
  }
  INFO("largest |x_com| " << worst << " m, largest travel across the axis " << travel << " m");
  CHECK(worst < 0.02 * width);
  CHECK(travel > 0.02 * width);
}
