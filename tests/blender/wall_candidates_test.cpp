// The wall candidate masks (walls/wall_candidates.hpp) leave out only walls
// that cannot touch: a run with them is bitwise the run that evaluates every
// wall of every particle, on every backend, in both accumulation modes:
//  - in the rotating tote with its grid walls (the vessel, a containment
//    grid, and the baffle) and with the vessel's 10 face planes and the
//    baffle's box and cylinder solids, through the settling and the ramp;
//  - after a checkpoint and restore in the middle of the rotation, the
//    rotation set after the restore as a resumed run sets it (the masks
//    are made at the next force evaluation's angle, not at the angle the
//    schedule in force during the restore gave);
//  - where a wall sweeps towards beads at rest (a paddle turning about the
//    z axis through beads lying on a floor), which only the re-marking
//    after a turn catches: the beads do not move, so the list is not
//    rebuilt until the paddle has pushed them. Without the re-marking the
//    masks made at the start would leave the paddle out and it would pass
//    through them.
// And the masks do leave walls out: in the planes tote a bead is tested
// against a few of the 16 walls, not all of them; a case of more walls than
// a mask has bits evaluates them all.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "integration/simulation.hpp"
#include "support/same_particles.hpp"
#include "support/scenarios.hpp"
#include "support/tote_world.hpp"
#include "tumble/backend_list.hpp"

using namespace tumble;

namespace {

// Two runs from the same start, bitwise: particles, list builds, drive.
template <class Space>
void require_same_state(const Simulation<Space>& a, const Simulation<Space>& b) {
  REQUIRE(a.counters().list_builds == b.counters().list_builds);
  test::require_same_particles(a, b);
  CHECK(a.drive_torque() == b.drive_torque());
}

// Settles `world` for 0.1 s, then turns it for `turning` s (the first 0.2 s
// are the ramp), with and without the masks; returns the masked one's walls
// per particle in the settled bed.
template <class Space>
double compare_tote(test::ToteWorld world, Accumulation mode, double turning) {
  world.model.accumulation = mode;
  Simulation<Space> masked(world.model), every(world.model);
  every.set_wall_candidates(false);
  const long settle = static_cast<long>(0.1 / masked.dt());
  masked.run_steps(settle);
  every.run_steps(settle);
  const double per_particle = masked.wall_candidates_per_particle();
  CHECK(every.wall_candidates_per_particle() == static_cast<double>(world.model.walls.size()));
  RotationSchedule r = world.model.rotation;
  r.enabled = true;
  r.start_time = masked.time();
  masked.set_rotation(r);
  every.set_rotation(r);
  const long steps = static_cast<long>(turning / masked.dt());
  for (long chunk : {steps / 3, steps - steps / 3}) {
    masked.run_steps(chunk);
    every.run_steps(chunk);
    require_same_state(masked, every);
  }
  REQUIRE(masked.body_motion().omega > 0.0);
  return per_particle;
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("wall candidate masks give bitwise the run that evaluates every wall", "[blender]",
                        tumble::EnabledBackends) {
  const test::ToteWorld grids = test::tote_world(300, 0.010, true, 60.0, 0.0025);
  test::ToteWorld solids = grids;
  solids.model.walls = test::tote_plane_walls();
  for (WallInput& w : test::baffle_solid_walls()) solids.model.walls.push_back(w);
  REQUIRE(solids.model.walls.size() == 16);
  for (auto mode : {Accumulation::deterministic, Accumulation::atomic}) {
    if (mode == Accumulation::atomic && !runs_on_host<TestType>) continue;  // atomic adds: bitwise only on the CPU
    INFO("mode " << (mode == Accumulation::atomic ? "atomic" : "deterministic"));
    {
      INFO("grid vessel and baffle");
      const double walls = compare_tote<TestType>(grids, mode, 0.25);
      // Some beads lie deep enough in the thin bed to leave a grid out
      // (measured 1.86 of the 2 walls, OpenMP and Serial, 2026-12-25).
      CAPTURE(walls);
      CHECK(walls < 2.0);
    }
    {
      INFO("vessel planes and baffle solids");
      const double walls = compare_tote<TestType>(solids, mode, 0.25);
      CAPTURE(walls);
      // Beads lie on the floor and against a wall or two; the mean must be
      // far below the 16 walls of the case (measured 0.52, OpenMP and
      // Serial, 2026-12-25; more than 0 shows the walls are still tested).
      CHECK(walls > 0.25);
      CHECK(walls < 4.0);
    }
  }
}

TEMPLATE_LIST_TEST_CASE("with wall candidate masks a restored run continues bit for bit", "[blender]",
                        tumble::EnabledBackends) {
  test::ToteWorld world = test::tote_world(300, 0.010, true, 60.0, 0.0025);
  if (GENERATE(0, 1) == 1) {
    world.model.walls = test::tote_plane_walls();
    for (WallInput& w : test::baffle_solid_walls()) world.model.walls.push_back(w);
  }
  Simulation<TestType> whole(world.model), first(world.model), second(world.model);
  const long settle = static_cast<long>(0.1 / whole.dt());
  RotationSchedule r = world.model.rotation;
  r.enabled = true;
  r.start_time = settle * whole.dt();
  whole.set_rotation(r);
  first.set_rotation(r);
  const long part = static_cast<long>(0.25 / whole.dt());
  whole.run_steps(settle + 2 * part);
  first.run_steps(settle + part);
  // As `tumble run --resume` does: the state first, with the case's
  // schedule (not turning), then the rotation.
  second.restore(first.checkpoint());
  second.set_rotation(r);
  second.run_steps(part);
  test::require_same_particles(whole, second);
}

TEMPLATE_LIST_TEST_CASE("a paddle sweeping onto beads at rest is caught by re-marking the masks", "[blender]",
                        tumble::EnabledBackends) {
  const double r = 0.005;
  Model model = test::one_material_model(test::soft_glass(), 0.3);
  model.dt = 2e-5;
  model.skin = 0.4 * r;  // the masks allow the paddle 1 mm of turn at the outer bead
  WallInput paddle = test::plane({0, 0, 0}, {0, 1, 0}, "paddle");
  paddle.spec.rotating = true;  // free side y > 0 in the body frame
  model.walls = {test::plane({0, 0, 0}, {0, 0, 1}, "floor"), paddle};
  // Beads resting on the floor, 6 mm ahead of the paddle, from 5 to 11 cm
  // off the axis.
  for (int k = 0; k < 6; ++k) model.particles.push_back(test::sphere({0.05 + 0.012 * k, r + 0.006, r}, {0, 0, 0}, r));
  model.rotation.enabled = true;
  model.rotation.axis = {0, 0, 1};
  model.rotation.centre = {0, 0, 0};
  model.rotation.omega = 2.0;  // rad/s: the paddle reaches the outer bead after 0.027 s, the inner after 0.06 s
  Simulation<TestType> masked(model), every(model);
  every.set_wall_candidates(false);
  // For 0.025 s the paddle turns towards the beads, which lie still: one
  // list build, and the masks made again as the paddle turned.
  const long before = static_cast<long>(0.025 / model.dt), after = static_cast<long>(0.075 / model.dt);
  masked.run_steps(before);
  every.run_steps(before);
  require_same_state(masked, every);
  // In 0.025 s the paddle turns 0.05 rad, 5.5 mm at the outer bead (0.11
  // m off the axis) against the masks' 1 mm allowance: 5 re-markings at
  // least besides the build.
  CHECK(masked.counters().list_builds == 1);
  CHECK(masked.counters().wall_markings >= 5);
  // Then it reaches them and pushes them round.
  masked.run_steps(after);
  every.run_steps(after);
  require_same_state(masked, every);
  const HostParticles h = masked.download();
  double fastest = 0.0;
  for (int i = 0; i < h.n; ++i) fastest = std::max(fastest, std::hypot(h.v[3 * i], h.v[3 * i + 1]));
  CHECK(fastest > 0.05);  // the paddle moves at omega r = 0.10 to 0.22 m/s where the beads are
}

// A case with more walls than a mask has bits evaluates every wall.
TEMPLATE_LIST_TEST_CASE("a case of more than 32 walls evaluates every wall", "[blender]", tumble::EnabledBackends) {
  const double r = 0.005;
  Model model = test::one_material_model(test::soft_glass(), 0.3);
  model.dt = 2e-5;
  model.walls = {test::plane({0, 0, 0}, {0, 0, 1}, "floor")};
  for (int k = 0; k < 32; ++k) model.walls.push_back(test::plane({0, 0, 1.0 + k}, {0, 0, -1}, "far ceiling"));
  for (int k = 0; k < 4; ++k) model.particles.push_back(test::sphere({0.03 * k, 0, r + 0.001}, {0, 0, 0}, r));
  Simulation<TestType> sim(model);
  sim.run_steps(200);
  CHECK(sim.wall_candidates_per_particle() == 33.0);
  const HostParticles h = sim.download();
  for (int i = 0; i < h.n; ++i) CHECK(h.x[3 * i + 2] < r + 0.001);  // falling towards the floor, none held up
}
