// Contact history survives neighbour-list rebuilds and particle re-ordering:
// a row of spheres pressed onto a plane and sheared; forcing a rebuild with
// re-ordering in the middle of the tangential loading must leave the
// trajectory unchanged (the history is carried by global ids). A run that
// lost the history would see the tangential spring reset to zero.
#include <catch2/catch.hpp>

#include "integration/simulation.hpp"
#include "support/scenarios.hpp"
#include "tumble/backend_list.hpp"

using namespace tumble;

namespace {

Model sheared_row(Accumulation mode) {
  const double r = 0.002;
  const laws::Material glass = test::soft_glass();
  Model model;
  model.accumulation = mode;
  model.particle_materials = {glass};
  model.wall_materials = {glass};
  model.particle_particle = test::with_restitution(0.5, 0.5, 0.0);
  model.particle_wall = model.particle_particle;
  model.dt = 1e-5;
  model.skin = 0.5 * r;
  model.reorder_every = 1;
  // Five spheres in touching contact along x, in reverse id order along x so
  // that re-ordering by cell really permutes them; moving sideways slowly
  // (tangential loading on the plane, no sliding at first).
  for (int i = 0; i < 5; ++i)
    model.particles.push_back(test::sphere({(4 - i) * (2 * r - 2e-6), 0, r - 4e-6}, {0, 0.002, 0}, r, {0, 0, 0.3 * i}));
  model.walls = {test::plane({0, 0, 0}, {0, 0, 1})};
  return model;
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("contact history survives a list rebuild and a re-ordering", "[physics]",
                        tumble::EnabledBackends) {
  for (auto mode : {Accumulation::deterministic, Accumulation::atomic}) {
    Simulation<TestType> reference(sheared_row(mode));
    Simulation<TestType> disturbed(sheared_row(mode));
    reference.run_steps(30);
    disturbed.run_steps(30);
    // Mid-loading: the tangential springs are loaded now.
    const HostParticles mid = disturbed.download();
    double tangential = 0;
    for (int i = 0; i < mid.n; ++i) tangential += std::fabs(mid.force[3 * i + 1]);
    REQUIRE(tangential > 0);
    disturbed.rebuild_now(true);
    disturbed.rebuild_now(true);
    reference.run_steps(30);
    disturbed.run_steps(30);
    const HostParticles a = reference.download(), b = disturbed.download();
    for (int i = 0; i < a.n; ++i) {
      int j = 0;
      while (b.id[j] != a.id[i]) ++j;
      for (int k = 0; k < 3; ++k) {
        INFO("id " << a.id[i] << " component " << k << " atomic " << (mode == Accumulation::atomic));
        CHECK(b.force[3 * j + k] == Approx(a.force[3 * i + k]).margin(1e-12));
        CHECK(b.x[3 * j + k] == Approx(a.x[3 * i + k]).margin(1e-15));
      }
    }
  }
}
