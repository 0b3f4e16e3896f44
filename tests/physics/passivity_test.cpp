// The contact law is passive in simulated impacts (issue 10, items 1 and 2):
//  - an elastic impact (e = 1, no tangential damping) of a slowly spinning
//    sphere on a rigid plane never ends with more kinetic energy, in the
//    tangential-plus-rotational part or in total, than it started with, for
//    spins from 0.1 to 30 rad/s and materials from nylon to steel. Issue 10
//    reported a 3.4 % gain of the old law for aluminium, R = 0.1 m,
//    v_n = 0.2 m/s, spin 0.175 rad/s; in this set-up the old law lost
//    energy too (0.763 of it left), so this test guards the property, and
//    the plain-number test in tests/unit/contact_law_test.cpp is the one
//    that fails without the rescale;
//  - at every step of a damped (e = 0.5) oblique impact with spin, the
//    tangential force never exceeds mu_s times the normal force the contact
//    carries (the old law let it reach 887 N with the total normal force
//    clipped to 0).
// The plane is a rigid wall; the time step is a 4000th of the Hertz contact
// time. The bound 1e-7 is a margin for rounding and the integrator's second-
// order error, far from what is measured: the tangential-plus-rotational
// energy ends at 0.31 to 0.81 of its start (aluminium, docs/physics.md).
#include <catch2/catch.hpp>
#include <cmath>

#include "integration/simulation.hpp"
#include "support/scenarios.hpp"
#include "tumble/backend_list.hpp"
#include "support/precision.hpp"

using namespace tumble;

namespace {

struct Impact {
  Model model;
  double mass, inertia, duration;
};

Impact spinning_impact(const laws::Material& m, double spin, const laws::Interaction& law) {
  const double r = 0.1, v_n = 0.2;
  Impact s;
  laws::Material plane_material{};
  plane_material.rigid = true;
  s.model.particle_materials = {m};
  s.model.wall_materials = {plane_material};
  s.model.particle_particle = law;
  s.model.particle_wall = law;
  s.model.gravity = {0, 0, 0};
  s.mass = test::sphere_mass(m, r);
  s.inertia = 0.4 * s.mass * r * r;
  const double y_star = m.youngs_modulus / (1.0 - m.poisson_ratio * m.poisson_ratio);
  s.duration = test::hertz_closed_form(y_star, r, s.mass, v_n).duration;
  s.model.dt = s.duration / 4000.0;
  s.model.skin = 0.01 * r;
  s.model.walls = {test::plane({0, 0, 0}, {0, 0, 1}, "floor")};
  s.model.particles = {test::sphere({0, 0, r}, {0, 0, -v_n}, r, {0, spin, 0})};
  return s;
}

double tangential_and_rotational(const HostParticles& h, const Impact& s) {
  const double vt2 = h.v[0] * h.v[0] + h.v[1] * h.v[1];
  const double w2 = h.w[0] * h.w[0] + h.w[1] * h.w[1] + h.w[2] * h.w[2];
  return 0.5 * s.mass * vt2 + 0.5 * s.inertia * w2;
}

double total(const HostParticles& h, const Impact& s) {
  return tangential_and_rotational(h, s) + 0.5 * s.mass * h.v[2] * h.v[2];
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("an elastic impact with a small spin never ends with more kinetic energy", "[physics]",
                        tumble::EnabledBackends) {
  const laws::Material nylon{1140.0, 2.5e9, 0.40}, aluminium{2700.0, 70e9, 0.33}, steel{7850.0, 210e9, 0.29};
  const laws::Interaction elastic{0.3, 0.0, 0.0, 0.0};  // mu_s 0.3, no rolling friction, no damping
  for (const laws::Material& m : {nylon, aluminium, steel}) {
    for (double spin : {0.1, 0.175, 0.5, 2.0, 8.0, 30.0}) {
      const Impact s = spinning_impact(m, spin, elastic);
      Simulation<TestType> sim(s.model);
      const HostParticles before = sim.download();
      sim.run_steps(static_cast<long>(1.3 * s.duration / s.model.dt));
      const HostParticles after = sim.download();
      INFO("E = " << m.youngs_modulus << " Pa, spin " << spin << " rad/s");
      REQUIRE(after.x[2] > 0.1);  // it has left the plane
      REQUIRE(after.v[2] > 0.0);
      const double t0 = tangential_and_rotational(before, s), t1 = tangential_and_rotational(after, s);
      CAPTURE(t0, t1, (t1 - t0) / t0);
      CHECK(t1 <= t0 * (1 + 1e-7));
      CHECK(total(after, s) <= total(before, s) * (1 + 1e-7));
    }
  }
}

TEMPLATE_LIST_TEST_CASE("the tangential force never exceeds mu_s times the normal force carried, at every step",
                        "[physics]", tumble::EnabledBackends) {
  const laws::Material aluminium{2700.0, 70e9, 0.33};
  const double mu = 0.3;
  Impact s = spinning_impact(aluminium, 20.0, test::with_restitution(0.5, mu, 0.0));
  s.model.particles[0].v = {0.05, 0.0, -0.2};  // oblique
  Simulation<TestType> sim(s.model);
  int touching = 0;
  for (long k = 0; k < static_cast<long>(1.3 * s.duration / s.model.dt); k += 5) {
    sim.run_steps(5);
    const HostParticles h = sim.download();
    // The plane's normal is z: the force's z part is the normal force, the
    // rest the tangential force (no gravity, one contact).
    const double f_n = h.force[2], f_t = std::hypot(h.force[0], h.force[1]);
    if (f_n > 0.0 || f_t > 0.0) ++touching;
    INFO("step " << sim.step_count() << ": F_n " << f_n << " N, |F_t| " << f_t << " N");
    REQUIRE(f_n >= 0.0);
    REQUIRE(f_t <= mu * f_n * (1 + test::state_tolerance(1e-12)));  // both read back from the stored force
  }
  CHECK(touching > 100);
}
