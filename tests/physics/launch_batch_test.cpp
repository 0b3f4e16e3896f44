// The steps of a run are launched in batches, with the neighbour-list flag
// read once per batch (integration/simulation_impl.hpp, run_steps). A step
// that finds the list stale stops the rest of its batch; the run must be
// bitwise the one that reads the flag after every step, in both
// accumulation modes, with rebuilds and re-orderings inside batches and a
// health-check stretch boundary in the middle.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "integration/simulation.hpp"
#include "support/bed.hpp"
#include "tumble/backend_list.hpp"

using namespace tumble;

TEMPLATE_LIST_TEST_CASE("batched launches give bitwise the run that checks the list after every step", "[physics]",
                        tumble::EnabledBackends) {
  for (auto mode : {Accumulation::deterministic, Accumulation::atomic}) {
    auto bed = test::poured_box(300, 0.004, 0.03, 11, mode);
    bed.model.check_every = 37;  // stretches end off the batch grid
    bed.model.reorder_every = 2;
    Simulation<TestType> every(bed.model), batched(bed.model);
    every.set_max_launch_batch(1);
    batched.set_max_launch_batch(16);
    for (long chunk : {1L, 5L, 250L, 3L, 400L}) {
      every.run_steps(chunk);
      batched.run_steps(chunk);
    }
    REQUIRE(every.counters().list_builds > 10);  // rebuilds happened inside batches
    REQUIRE(every.step_count() == batched.step_count());
    REQUIRE(every.time() == batched.time());
    const HostParticles a = every.download(), b = batched.download();
    REQUIRE(a.n == b.n);
    if (mode == Accumulation::deterministic) {
      REQUIRE(every.counters().list_builds == batched.counters().list_builds);
      CHECK(a.id == b.id);
      CHECK(a.x == b.x);
      CHECK(a.v == b.v);
      CHECK(a.w == b.w);
      CHECK(a.force == b.force);
    } else {
      // Atomic adds land in whatever order the threads reach them, so only
      // agreement to rounding can be asked. Measured on 2 OpenMP threads
      // (2026-12-15): 0 m after these 659 steps; 1e-9 m (a millionth of
      // the skin) is a margin for other interleavings.
      std::vector<int> row_of(b.n);
      for (int i = 0; i < b.n; ++i) row_of[b.id[i]] = i;
      double worst = 0;
      for (int i = 0; i < a.n; ++i)
        for (int k = 0; k < 3; ++k) worst = std::max(worst, std::fabs(a.x[3 * i + k] - b.x[3 * row_of[a.id[i]] + k]));
      CHECK(worst < 1e-9);
    }
  }
}

// The deterministic kernel with several vector lanes per particle (the GPU
// default, contacts/pair_forces.hpp) sums a row in another order than one
// thread does: the same run to rounding, and bitwise the same run to run.
TEMPLATE_LIST_TEST_CASE("pair lanes: the same forces to rounding, bitwise repeatable", "[physics]",
                        tumble::EnabledBackends) {
  auto bed = test::poured_box(300, 0.004, 0.03, 5, Accumulation::deterministic);
  Simulation<TestType> one(bed.model), four(bed.model), again(bed.model);
  one.set_pair_lanes(1);
  four.set_pair_lanes(4);
  again.set_pair_lanes(4);
  one.run_steps(300);
  four.run_steps(300);
  again.run_steps(300);
  const HostParticles a = one.download(), b = four.download(), c = again.download();
  CHECK(b.x == c.x);
  CHECK(b.force == c.force);
  REQUIRE(a.id == b.id);
  double worst = 0, scale = 0;
  for (std::size_t k = 0; k < a.force.size(); ++k) {
    worst = std::max(worst, std::fabs(a.force[k] - b.force[k]));
    scale = std::max(scale, std::fabs(a.force[k]));
  }
  // A reordered sum differs by ulps per step, and differences grow in a
  // granular flow (chaotic). Measured on the CPU backends (2026-12-15): 0,
  // the host runs the lanes in order; 1e-6 of the largest force is a margin
  // for the GPU's shuffle-tree order, not a derived bound. A lanes kernel
  // that drops or repeats entries is off by whole contact forces.
  CHECK(worst <= 1e-6 * scale);
  CHECK_THROWS_AS(one.set_pair_lanes(3), InputError);
}
