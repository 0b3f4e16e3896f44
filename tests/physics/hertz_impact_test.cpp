// Elastic head-on impacts against the Hertz closed forms (SPEC.md section 1):
// maximum overlap, maximum force and contact time within 1 %.
#include <catch2/catch.hpp>

#include "integration/simulation.hpp"
#include "support/scenarios.hpp"
#include "tumble/backend_list.hpp"

using namespace tumble;

namespace {

struct Measured {
  double max_overlap = 0, max_force = 0, duration = 0;
};

// Runs step by step, reading the overlap of particle 0 with particle 1 (or
// with the plane z = 0) and the force magnitude on particle 0.
template <class Space>
Measured run_impact(const Model& model, bool against_plane, double t_end) {
  Simulation<Space> sim(model);
  Measured m;
  double first = -1, last = -1;
  const long steps = static_cast<long>(t_end / model.dt);
  for (long s = 0; s < steps; ++s) {
    sim.run_steps(1);
    const HostParticles h = sim.download();
    const int a = h.id[0] == 0 ? 0 : 1;
    double overlap;
    if (against_plane) {
      overlap = h.radius[a] - h.x[3 * a + 2];
    } else {
      const int b = 1 - a;
      const double dx = h.x[3 * b] - h.x[3 * a], dy = h.x[3 * b + 1] - h.x[3 * a + 1], dz = h.x[3 * b + 2] - h.x[3 * a + 2];
      overlap = h.radius[a] + h.radius[b] - std::sqrt(dx * dx + dy * dy + dz * dz);
    }
    const double f = std::sqrt(h.force[3 * a] * h.force[3 * a] + h.force[3 * a + 1] * h.force[3 * a + 1] +
                               h.force[3 * a + 2] * h.force[3 * a + 2]);
    if (overlap > 0) {
      if (first < 0) first = sim.time();
      last = sim.time();
    }
    m.max_overlap = std::max(m.max_overlap, overlap);
    m.max_force = std::max(m.max_force, f);
  }
  m.duration = last - first + model.dt;
  return m;
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("elastic impact of two glass spheres matches Hertz theory", "[physics]",
                        tumble::EnabledBackends) {
  const double r = 0.010, v = 10.0;  // each sphere at 10 m/s towards the other
  Model model;
  model.particle_materials = {test::glass_10mm()};
  model.wall_materials = {test::rigid()};
  model.particle_particle = test::frictionless_elastic();
  model.particle_wall = test::frictionless_elastic();
  model.gravity = {0, 0, 0};
  model.dt = 2e-8;  // 2000 steps per contact
  model.skin = 0.002;
  model.particles = {test::sphere({-r - 1e-5, 0, 0}, {v, 0, 0}, r), test::sphere({r + 1e-5, 0, 0}, {-v, 0, 0}, r)};
  const double m = test::sphere_mass(test::glass_10mm(), r);
  const double y_star = 0.5 * 48e9 / (1 - 0.2 * 0.2);
  const auto expected = test::hertz_closed_form(y_star, r / 2, m / 2, 2 * v);
  // The SPEC.md numbers, to check the closed form itself.
  CHECK(expected.max_overlap == Approx(274e-6).epsilon(0.005));
  CHECK(expected.max_force == Approx(10.7e3).epsilon(0.005));
  CHECK(expected.duration == Approx(40.3e-6).epsilon(0.005));

  const auto got = run_impact<TestType>(model, false, 60e-6);
  CHECK(got.max_overlap == Approx(expected.max_overlap).epsilon(0.01));
  CHECK(got.max_force == Approx(expected.max_force).epsilon(0.01));
  CHECK(got.duration == Approx(expected.duration).epsilon(0.01));
}

TEMPLATE_LIST_TEST_CASE("elastic impact of an aluminium sphere on a rigid plane matches Hertz theory", "[physics]",
                        tumble::EnabledBackends) {
  const double r = 0.1, v = 0.2;  // SPEC.md: a 0.1 m (radius) aluminium sphere
  Model model;
  model.particle_materials = {test::aluminium()};
  model.wall_materials = {test::rigid()};
  model.particle_particle = test::frictionless_elastic();
  model.particle_wall = test::frictionless_elastic();
  model.gravity = {0, 0, 0};
  model.dt = 4e-7;  // about 1800 steps per contact
  model.skin = 0.01;
  model.particles = {test::sphere({0, 0, r + 1e-6}, {0, 0, -v}, r)};
  model.walls = {test::plane({0, 0, 0}, {0, 0, 1})};
  const double m = test::sphere_mass(test::aluminium(), r);
  const double y_star = 70e9 / (1 - 0.3 * 0.3);
  const auto expected = test::hertz_closed_form(y_star, r, m, v);
  CHECK(expected.max_overlap == Approx(49.7e-6).epsilon(0.005));
  CHECK(expected.max_force == Approx(11.4e3).epsilon(0.005));
  CHECK(expected.duration == Approx(732e-6).epsilon(0.005));

  const auto got = run_impact<TestType>(model, true, 1000e-6);
  CHECK(got.max_overlap == Approx(expected.max_overlap).epsilon(0.01));
  CHECK(got.max_force == Approx(expected.max_force).epsilon(0.01));
  CHECK(got.duration == Approx(expected.duration).epsilon(0.01));
}
