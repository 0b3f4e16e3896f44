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

TEMPLATE_LIST_TEST_CASE("a material pair's own friction replaces the class default for that pair only", "[physics]",
                        tumble::EnabledBackends) {
  // Two spheres of two materials (the same elastic constants) slide on one
  // floor; [[contact.pair]] gives the first material's contact with the
  // floor mu_s = 0.1, the class default is 0.4. Each starts to roll at its
  // own Coulomb time 2 v0 / (7 mu_s g).
  const double v0 = 0.5, mu_pair = 0.1, mu_class = 0.4;
  Model model = sphere_on_plane(mu_class, 0.0, {v0, 0, 0}, {0, 0, 0});
  const laws::Material glass = test::soft_glass();
  model.particle_materials = {glass, glass, glass};  // bead A, bead B, floor
  model.wall_materials = model.particle_materials;   // one list, as a case builds it
  model.walls[0].spec.material = 2;
  model.particle_wall = test::with_restitution(0.5, mu_class, 0.0);
  MaterialPairContact pair;
  pair.a = 2;  // either order
  pair.b = 0;
  pair.particle_particle = model.particle_particle;
  pair.particle_wall = test::with_restitution(0.5, mu_pair, 0.0);
  model.material_pairs = {pair};
  ParticleSpec b = model.particles[0];
  b.x.y += 10 * r;
  b.material = 1;
  model.particles.push_back(b);
  Simulation<TestType> sim(model);
  const double t_a = 2 * v0 / (7 * mu_pair * g), t_b = 2 * v0 / (7 * mu_class * g);
  double found[2] = {-1, -1};
  while (sim.time() < 1.5 * t_a) {
    sim.run_steps(2);
    const HostParticles h = sim.download();
    for (int i = 0; i < 2; ++i) {
      const int id = static_cast<int>(h.id[i]);
      if (found[id] < 0 && h.v[3 * i] - h.w[3 * i + 1] * r < 1e-3 * v0) found[id] = sim.time();
    }
  }
  CHECK(found[0] == Approx(t_a).epsilon(0.02));
  CHECK(found[1] == Approx(t_b).epsilon(0.02));
}
