// The rotating tote holds its beads as the exact geometry says, not only as
// the grid says: a small bed (tests/support/tote_world: 300 beads of 10 mm
// in the default tote with the baffle, grids of 2.5 mm) is settled for
// 0.2 s and turned through one revolution at 60 rpm (after the 0.2 s
// ramp), and at every 1/32 revolution every
// centre, taken into the body frame (x_b = Rot^T (x - c) + c,
// docs/physics.md section 7), must be at least R - tol from the exact
// vessel walls and from the exact baffle (geometry solids' distance(), host
// side; both exact in the free volume, geometry/solid.hpp). The grid-based
// check of rotating_blender_test only asks for phi > 0 at the centre.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "integration/simulation.hpp"
#include "support/tote_world.hpp"
#include "tumble/backend_list.hpp"

using namespace tumble;

TEMPLATE_LIST_TEST_CASE("in the rotating blender every bead stays a radius inside the exact walls", "[blender]",
                        tumble::EnabledBackends) {
  const double diameter = 0.010, radius = 0.5 * diameter;
  // tol: a bead presses into a wall by its contact overlap (the grid's own
  // error near the walls is checked in tests/geometry/test_grid_accuracy).
  // The deepest overlap is that of the hardest impact.
  // docs/physics.md section 8 takes 2 m/s as the upper bound of impact
  // speeds (characteristic_speed); on a wall (R* = R, m* = m) Hertz gives
  // delta = (15 m v^2 / (16 Y* sqrt(R)))^(2/5) (Johnson 1985, section 11.4)
  // = 1.28 mm = 0.26 R for these soft beads (Y = 2.16 MPa). At 60 rpm the
  // outlet corner moves at 1.5 m/s and the Froude number omega^2 r / g is
  // about 1, so impacts near that bound happen: measured 2026-12-15
  // (OpenMP, Serial; deterministic, so both alike) deepest 1.10 mm into
  // the vessel, 0.83 mm into the baffle. And beyond it: a bead dropping
  // 5 cm onto the outlet corner meets it at 1.5 + 1 m/s. The same bed
  // settled 0 to 5 steps longer (mixed-precision build, 2026-12-17, five
  // realizations of one chaotic flow) went 1.13 to 1.32 mm into the vessel
  // (impacts up to 2.2 m/s), so the bound takes 2.5 m/s: 1.53 mm. A
  // transform or grid error of a grid cell (2.5 mm) would be caught, one of
  // a few tenths of a mm not.
  const double m = 2500.0 * 4.0 / 3.0 * M_PI * radius * radius * radius;
  const double y_star = 0.5 * 2.16e6 / (1.0 - 0.3 * 0.3);
  const double v_max = 2.5;
  const double tol = std::pow(15.0 * m * v_max * v_max / (16.0 * y_star * std::sqrt(radius)), 0.4);
  {
    const bool baffle = true;  // the baffle run checks the vessel and the baffle
    const test::ToteWorld world = test::tote_world(300, diameter, baffle, 60.0, 0.0025);
    REQUIRE(world.model.particles.size() == 300);
    Simulation<TestType> sim(world.model);
    sim.run_steps(static_cast<long>(0.2 / sim.dt()));  // settle
    RotationSchedule r = world.model.rotation;
    r.enabled = true;
    r.start_time = sim.time();
    sim.set_rotation(r);
    double worst_vessel = 1.0, worst_baffle = 1.0;
    int checks = 0;
    for (int k = 1; r.angle_at(sim.time()) < 2 * M_PI; ++k) {
      sim.run_steps(static_cast<long>(world.revolution_time / 32 / sim.dt()) + 1);
      INFO("baffle " << baffle << ", output step " << k);
      REQUIRE_NOTHROW(sim.check_health());
      const HostParticles h = sim.download();
      const BodyMotion body = sim.body_motion();
      std::vector<Vec3> points(h.n);
      for (int i = 0; i < h.n; ++i)
        points[i] = transpose_times(body.rotation, Vec3{h.x[3 * i], h.x[3 * i + 1], h.x[3 * i + 2]} - r.centre) + r.centre;
      const auto clear = test::exact_clearance(points, baffle);
      for (int i = 0; i < h.n; ++i) {
        INFO("particle id " << h.id[i] << " at body (" << points[i].x << ", " << points[i].y << ", " << points[i].z
                            << "), vessel clearance " << clear[i].vessel << ", baffle clearance " << clear[i].baffle);
        REQUIRE(clear[i].vessel >= h.radius[i] - tol);
        REQUIRE(clear[i].baffle >= h.radius[i] - tol);
        worst_vessel = std::min(worst_vessel, clear[i].vessel - h.radius[i]);
        worst_baffle = std::min(worst_baffle, clear[i].baffle - h.radius[i]);
      }
      ++checks;
    }
    CAPTURE(tol, worst_vessel, worst_baffle, checks);
    CHECK(checks >= 32);
    // The bed must really touch the walls, or the check saw nothing: the
    // deepest bead is pressed in by more than its static Hertz overlap on
    // a flat floor (m g = (4/3) Y* sqrt(R) delta^1.5: 24 um).
    CHECK(worst_vessel < -2.4e-5);
  }
}
