// Sliding and rolling friction against closed forms of rigid-body mechanics
// for a sphere on a horizontal plane (gravity g, friction mu_s, rolling mu_r):
//  - sliding without spin: rolling starts at v = 5/7 v0, after t = 2 v0 / (7 mu_s g);
//  - rolling without slip under rolling resistance mu_r R m g: the centre
//    decelerates at a = mu_r R^2 m g / (I + m R^2) = (5/7) mu_r g;
//  - spinning about the vertical axis: w decreases at mu_r R m g / I and
//    stops at t = w0 I / (mu_r R m g), never reversing.
#include <catch2/catch.hpp>

#include "integration/simulation.hpp"
#include "support/scenarios.hpp"
#include "tumble/backend_list.hpp"

using namespace tumble;

namespace {

const double g = 9.81;
const double r = 0.002;

// A sphere resting on the plane z = 0 at its static Hertz overlap.
Model sphere_on_plane(double mu_s, double mu_r, Vec3 v, Vec3 w) {
  const laws::Material glass = test::soft_glass();
  Model model;
  model.particle_materials = {glass};
  model.wall_materials = {glass};
  model.particle_particle = test::with_restitution(0.5, mu_s, mu_r);
  model.particle_wall = model.particle_particle;
  const double m = test::sphere_mass(glass, r);
  const double y_star = 0.5 * glass.youngs_modulus / (1 - glass.poisson_ratio * glass.poisson_ratio);
  const double overlap = std::pow(m * g / (4.0 / 3.0 * y_star * std::sqrt(r)), 2.0 / 3.0);
  model.particles = {test::sphere({0, 0, r - overlap}, v, r, w)};
  model.walls = {test::plane({0, 0, 0}, {0, 0, 1})};
  model.dt = 1e-5;
  model.skin = 0.2 * r;
  return model;
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("a sliding sphere starts to roll at 5/7 of its speed at the Coulomb time", "[physics]",
                        tumble::EnabledBackends) {
  const double mu = 0.3, v0 = 0.5;
  Simulation<TestType> sim(sphere_on_plane(mu, 0.0, {v0, 0, 0}, {0, 0, 0}));
  const double t_roll = 2 * v0 / (7 * mu * g);
  double t_found = -1, v_found = 0;
  while (sim.time() < 2 * t_roll) {
    sim.run_steps(1);
    const HostParticles h = sim.download();
    const double slip = h.v[0] - h.w[1] * r;  // contact point speed; w_y > 0 rolls towards +x
    if (t_found < 0 && slip < 1e-3 * v0) {
      t_found = sim.time();
      v_found = h.v[0];
    }
  }
  REQUIRE(t_found > 0);
  CHECK(v_found == Approx(5.0 / 7.0 * v0).epsilon(0.01));
  CHECK(t_found == Approx(t_roll).epsilon(0.02));
}

TEMPLATE_LIST_TEST_CASE("rolling resistance decelerates a rolling sphere at (5/7) mu_r g", "[physics]",
                        tumble::EnabledBackends) {
  const double mu_r = 0.01, v0 = 0.2;
  Simulation<TestType> sim(sphere_on_plane(0.3, mu_r, {v0, 0, 0}, {0, v0 / r, 0}));
  sim.run_steps(2000);  // let the contact settle
  const double t1 = sim.time();
  const double v1 = sim.download().v[0];
  sim.run_steps(20000);
  const double t2 = sim.time();
  const double v2 = sim.download().v[0];
  const double deceleration = (v1 - v2) / (t2 - t1);
  CHECK(deceleration == Approx(5.0 / 7.0 * mu_r * g).epsilon(0.02));
}

TEMPLATE_LIST_TEST_CASE("a spinning sphere on a plane stops spinning and never reverses", "[physics]",
                        tumble::EnabledBackends) {
  const double mu_r = 0.01, w0 = 20.0;
  Simulation<TestType> sim(sphere_on_plane(0.3, mu_r, {0, 0, 0}, {0, 0, w0}));
  const double t_stop = w0 * 0.4 * r / (mu_r * g);  // I / (mu_r R m g) = 0.4 R / (mu_r g)
  double stopped_at = -1;
  while (sim.time() < 1.5 * t_stop) {
    sim.run_steps(20);
    const double wz = sim.download().w[2];
    REQUIRE(wz >= 0.0);
    if (stopped_at < 0 && wz == 0.0) stopped_at = sim.time();
  }
  REQUIRE(stopped_at > 0);
  CHECK(stopped_at == Approx(t_stop).epsilon(0.02));
  CHECK(sim.download().w[2] == 0.0);
}
