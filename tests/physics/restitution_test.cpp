// Restitution: the calibration e <-> c_n (laws/restitution) and the measured
// rebound of simulated impacts, which must match the requested e within
// 0.5 % at two impact speeds (the dashpot makes e independent of speed).
#include <catch2/catch.hpp>

#include "integration/simulation.hpp"
#include "laws/restitution.hpp"
#include "laws/time_step.hpp"
#include "support/scenarios.hpp"
#include "tumble/backend_list.hpp"

using namespace tumble;

TEST_CASE("restitution calibration inverts and is monotonic", "[unit]") {
  CHECK(laws::restitution_from_damping(0.0) == Approx(1.0).margin(1e-6));
  double previous = 1.0;
  for (double c : {0.05, 0.1, 0.3, 0.6, 1.0}) {
    const double e = laws::restitution_from_damping(c);
    CHECK(e < previous);
    previous = e;
  }
  for (double e : {0.3, 0.6, 0.9}) CHECK(laws::restitution_from_damping(laws::damping_from_restitution(e)) == Approx(e).epsilon(1e-6));
  // The undamped dimensionless contact: maximum overlap (5/4)^(2/5) (energy
  // balance 1/2 = (2/5) s^2.5) and duration 2 * 1.4716 s_max / 1 (Johnson
  // eq. 11.24).
  const auto elastic = laws::dimensionless_impact(0.0);
  CHECK(elastic.duration == Approx(2 * 1.4716 * std::pow(1.25, 0.4)).epsilon(1e-4));
  CHECK(elastic.max_overlap == Approx(std::pow(1.25, 0.4)).epsilon(1e-6));
  CHECK_THROWS(laws::damping_from_restitution(1.5));
}

TEMPLATE_LIST_TEST_CASE("simulated restitution matches the calibration at two speeds", "[physics]",
                        tumble::EnabledBackends) {
  const double r = 0.002;
  const laws::Material glass = test::soft_glass();
  for (double e : {0.3, 0.6, 0.9}) {
    for (double v : {0.1, 2.0}) {
      Model model;
      model.particle_materials = {glass};
      model.wall_materials = {test::rigid()};
      model.particle_particle = test::with_restitution(e, 0.0, 0.0);
      model.particle_wall = model.particle_particle;
      model.gravity = {0, 0, 0};
      const double m = test::sphere_mass(glass, r);
      const double y_star = 0.5 * glass.youngs_modulus / (1 - glass.poisson_ratio * glass.poisson_ratio);
      const double duration = test::hertz_closed_form(y_star, r / 2, m / 2, 2 * v).duration;
      model.dt = duration / 2000;
      model.skin = 0.2 * r;
      model.particles = {test::sphere({-r - 1e-7, 0, 0}, {v, 0, 0}, r), test::sphere({r + 1e-7, 0, 0}, {-v, 0, 0}, r)};
      Simulation<TestType> sim(model);
      sim.run_steps(static_cast<long>(1.5 * duration / model.dt));
      const HostParticles h = sim.download();
      const int a = h.id[0] == 0 ? 0 : 1, b = 1 - a;
      const double separation_speed = h.v[3 * b] - h.v[3 * a];
      INFO("e = " << e << ", v = " << v);
      CHECK(separation_speed / (2 * v) == Approx(e).epsilon(0.005));
    }
  }
}

TEST_CASE("the restitution error of the integrator falls with the step, and the search meets its tolerance", "[unit]") {
  const double c = laws::damping_from_restitution(0.2);
  const double coarse = laws::restitution_step_error(c, 44), fine = laws::restitution_step_error(c, 400);
  CHECK(coarse > 0.01);  // e = 0.2 at 44 steps per contact: more than 1 % off (issue 10, item 7)
  CHECK(fine < coarse / 4);
  const double n = laws::steps_for_restitution(c, 0.005, 30);
  CHECK(laws::restitution_step_error(c, n) <= 0.005);
  CHECK(laws::restitution_step_error(c, 0.9 * n) > 0.004);  // not far finer than needed
  // e = 0.9 needs nothing beyond the Hertz rule of 30 steps.
  CHECK(laws::steps_for_restitution(laws::damping_from_restitution(0.9), 0.005, 30) == 30);
}

TEMPLATE_LIST_TEST_CASE("with the automatic step, low restitutions come out within 0.5 %", "[physics]",
                        tumble::EnabledBackends) {
  // The automatic step takes the contact classes' damping into account
  // (laws/time_step.cpp): the rebound of a simulated pair must then match
  // e within 0.5 % wherever the first touch falls within a step.
  const double r = 0.002, v = 1.0;
  const laws::Material glass = test::soft_glass();
  for (double e : {0.1, 0.2, 0.5}) {
    const double c = laws::damping_from_restitution(e);
    const laws::TimeStepLimits plain = laws::time_step_limits(r, glass.density, glass.youngs_modulus, glass.poisson_ratio, 2 * v);
    const laws::TimeStepLimits l = laws::limits_from_times(plain.rayleigh, plain.hertz, {c});
    REQUIRE(l.recommended < plain.recommended);  // these e need a finer step than the Hertz rule
    for (double phase : {0.0, 0.25, 0.5, 0.75}) {
      Model model;
      model.particle_materials = {glass};
      model.wall_materials = {glass};
      model.particle_particle = test::with_restitution(e, 0.0, 0.0);
      model.particle_wall = model.particle_particle;
      model.gravity = {0, 0, 0};
      model.dt = l.recommended;
      model.skin = 0.2 * r;
      const double gap = 0.5 * phase * 2 * v * model.dt;  // each sphere's share of the gap
      model.particles = {test::sphere({-r - gap, 0, 0}, {v, 0, 0}, r), test::sphere({r + gap, 0, 0}, {-v, 0, 0}, r)};
      Simulation<TestType> sim(model);
      sim.run_steps(static_cast<long>(2.0 * plain.hertz / model.dt));
      const HostParticles h = sim.download();
      const int a = h.id[0] == 0 ? 0 : 1, b = 1 - a;
      INFO("e = " << e << ", phase " << phase << ", " << plain.hertz / model.dt << " steps per contact");
      CHECK((h.v[3 * b] - h.v[3 * a]) / (2 * v) == Approx(e).epsilon(0.005));
    }
  }
}
