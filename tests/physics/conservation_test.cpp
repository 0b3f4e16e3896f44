// Conservation in particle-particle impacts: linear momentum is conserved to
// rounding at every moment (the pair forces are exactly opposite), and the
// kinetic energy (translational + rotational) after an impact never exceeds
// the energy before, head-on, oblique or grazing, with spin and friction.
// (During contact part of it is stored in the springs, so it is compared
// once the spheres have separated.)
#include <catch2/catch.hpp>

#include "integration/simulation.hpp"
#include "support/scenarios.hpp"
#include "tumble/backend_list.hpp"

using namespace tumble;

namespace {

double kinetic(const HostParticles& h, double m, double inertia) {
  double e = 0;
  for (int i = 0; i < h.n; ++i)
    for (int k = 0; k < 3; ++k)
      e += 0.5 * m * h.v[3 * i + k] * h.v[3 * i + k] + 0.5 * inertia * h.w[3 * i + k] * h.w[3 * i + k];
  return e;
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("impacts conserve momentum and never create kinetic energy", "[physics]",
                        tumble::EnabledBackends) {
  const double r = 0.002, v = 0.5;
  const laws::Material glass = test::soft_glass();
  const double m = test::sphere_mass(glass, r);
  const double inertia = 0.4 * m * r * r;
  for (auto mode : {Accumulation::deterministic, Accumulation::atomic}) {
    // Impact parameter b / (2R): 0 head-on ... 0.99 grazing.
    for (double b : {0.0, 0.3, 0.7, 0.95, 0.99}) {
      for (double e : {0.5, 1.0}) {
        Model model;
        model.accumulation = mode;
        model.particle_materials = {glass};
        model.wall_materials = {glass};
        model.particle_particle = e < 1.0 ? test::with_restitution(e, 0.3, 0.01) : laws::Interaction{0.3, 0.0, 0.0, 0.0};
        model.particle_wall = model.particle_particle;
        model.gravity = {0, 0, 0};
        model.dt = 2e-6;
        model.skin = 0.4 * r;
        const double offset = b * 2 * r;
        model.particles = {test::sphere({-r - 1e-5, 0, 0}, {v, 0, 0}, r, {0, 0, 30.0}),
                           test::sphere({r + 1e-5, offset, 0}, {-v, 0.0, 0.05}, r, {10.0, -5.0, 0})};
        Simulation<TestType> sim(model);
        const HostParticles before = sim.download();
        double p0[3] = {0, 0, 0};
        for (int i = 0; i < 2; ++i)
          for (int k = 0; k < 3; ++k) p0[k] += m * before.v[3 * i + k];
        const double e0 = kinetic(before, m, inertia);
        for (int s = 0; s < 60; ++s) {
          sim.run_steps(50);
          const HostParticles h = sim.download();
          INFO("b = " << b << ", e = " << e << ", atomic = " << (mode == Accumulation::atomic));
          for (int k = 0; k < 3; ++k) {
            const double pk = m * (h.v[k] + h.v[3 + k]);
            CHECK(pk == Approx(p0[k]).margin(1e-12 * m * v));
          }
        }
        // After the impact (the spheres have separated) the kinetic energy,
        // translation and rotation, is at most what it was before.
        const HostParticles after = sim.download();
        const double dx = after.x[3] - after.x[0], dy = after.x[4] - after.x[1], dz = after.x[5] - after.x[2];
        REQUIRE(std::sqrt(dx * dx + dy * dy + dz * dz) > 2 * r);
        INFO("b = " << b << ", e = " << e << ", atomic = " << (mode == Accumulation::atomic));
        CHECK(kinetic(after, m, inertia) <= e0 * (1 + 1e-12));
        if (e < 1.0) CHECK(kinetic(after, m, inertia) < e0);
      }
    }
  }
}
