// The device-memory bound checked before a GPU engine allocates
// (integration/memory_estimate) against what a Simulation really holds
// (Simulation::device_bytes, wall_grid_bytes) on every backend: a poured
// bed in a box of planes (no grids) in both list layouts and the atomic
// mode, and the default tote with its baffle as two grid walls, in the
// backend's own layout and in the full list a GPU uses (the bound counts
// the layout the model gets on the backend). The bound
// must hold (a refusal must never be needed later) and not be loose by more
// than 2.5x for the particles (or cases that fit would be refused).
#include <catch2/catch.hpp>

#include "core/backend.hpp"
#include "integration/memory_estimate.hpp"
#include "integration/simulation.hpp"
#include "support/bed.hpp"
#include "support/tote_world.hpp"
#include "tumble/backend_list.hpp"

using namespace tumble;

namespace {

template <class Space>
void check_bound(const Model& model, int steps, const char* what) {
  Simulation<Space> sim(model);
  sim.run_steps(steps);
  const DeviceMemoryEstimate e = estimate_device_memory(model, runs_on_host<Space>);
  const double grids = static_cast<double>(sim.wall_grid_bytes());
  const double particles = static_cast<double>(sim.device_bytes()) - grids;
  INFO(what << ": " << (sim.half_list() ? "half" : "full") << " list, " << sim.neighbour_entries()
            << " entries; particles " << particles << " B held, " << e.particle_bytes << " B bound; grids " << grids
            << " B held, " << e.grid_bytes << " B bound");
  CHECK(e.particle_bytes >= particles);
  CHECK(e.particle_bytes <= 2.5 * particles);
  CHECK(e.grid_bytes >= grids);
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("the device-memory bound holds what a simulation allocates", "[physics]",
                        tumble::EnabledBackends) {
  for (const PairList layout : {PairList::half, PairList::full}) {
    Model bed = test::poured_box(1500, 0.004, 0.04, 11, Accumulation::deterministic).model;
    bed.pair_list = layout;
    check_bound<TestType>(bed, 12000, "poured bed");
  }
  check_bound<TestType>(test::poured_box(1500, 0.004, 0.04, 11, Accumulation::atomic).model, 12000, "poured bed, atomic");
  check_bound<TestType>(test::tote_world(600, 0.008, true, 20.0, 0.004).model, 2000, "tote with baffle");
  // The GPU's layout on every backend (on an H100 the bound taken as the
  // larger layout's was 2.57 times what this full list held).
  Model tote = test::tote_world(600, 0.008, true, 20.0, 0.004).model;
  tote.pair_list = PairList::full;
  check_bound<TestType>(tote, 2000, "tote with baffle, full list");
}

TEST_CASE("a case larger than the device's free memory is refused with its size", "[unit]") {
  const Model bed = test::poured_box(1500, 0.004, 0.04, 11, Accumulation::deterministic).model;
  const double need = estimate_device_memory(bed, false).total();
  CHECK_NOTHROW(require_device_memory(bed, "test GPU", 2.0 * need));
  CHECK_NOTHROW(require_device_memory(bed, "test GPU", 0.0));  // unknown: not checked
  CHECK_THROWS_WITH(require_device_memory(bed, "test GPU", 0.5 * need),
                    Catch::Matchers::Contains("test GPU has ") && Catch::Matchers::Contains("1500 particles") &&
                        Catch::Matchers::Contains("coarser grid.spacing"));
}
