// A moving wall drags a particle: a sphere at rest on a turntable (a plane
// wall driven by RotationSchedule about the vertical axis, turning at
// constant Omega from t = 0) is accelerated by sliding friction until its
// contact point moves with the floor, and then rolls with it.
//  - Sliding phase (rigid-body mechanics, as for a sphere put on a moving
//    belt of speed U = Omega r0): the slip u = v + w x (-R z) - v_floor
//    decays as d|u|/dt = -(1 + m R^2 / I) mu_s g = -(7/2) mu_s g, so the
//    contact point reaches the floor's surface speed at t = 2 U / (7 mu_s g),
//    when the centre moves at 2/7 U along the floor's velocity.
//  - Rolling phase: without rolling resistance, a rolling sphere on a
//    turntable obeys dv/dt = (2/7) Omega z x v (Routh 1905; Weckesser,
//    Am. J. Phys. 65 (1997) 736), so its velocity keeps its length and turns
//    at 2 Omega / 7, while the contact point keeps the floor's speed.
// This checks the wall velocity omega a x (s - c) at the contact point
// (docs/physics.md section 7) in size, direction and sign.
#include <catch2/catch.hpp>

#include <cmath>

#include "integration/simulation.hpp"
#include "support/scenarios.hpp"
#include "tumble/backend_list.hpp"

using namespace tumble;

TEMPLATE_LIST_TEST_CASE("a sphere on a turning floor reaches the floor's surface speed and then rolls with it",
                        "[physics]", tumble::EnabledBackends) {
  const double g = 9.81, r = 0.002, mu = 0.3, omega = 2.0, r0 = 0.05;
  const laws::Material glass = test::soft_glass();
  Model model = test::one_material_model(glass, mu);
  // Resting at its static Hertz overlap: m g = (4/3) Y* sqrt(R) delta^1.5,
  // Y* = Y / (2 (1 - nu^2)) for the glass-glass contact.
  const double m = test::sphere_mass(glass, r);
  const double y_star = 0.5 * glass.youngs_modulus / (1 - glass.poisson_ratio * glass.poisson_ratio);
  const double overlap = std::pow(m * g / (4.0 / 3.0 * y_star * std::sqrt(r)), 2.0 / 3.0);
  model.particles = {test::sphere({r0, 0, r - overlap}, {0, 0, 0}, r)};
  WallInput floor = test::plane({0, 0, 0}, {0, 0, 1}, "turntable");
  floor.spec.rotating = true;
  model.walls = {floor};
  model.rotation.enabled = true;
  model.rotation.axis = {0, 0, 1};
  model.rotation.centre = {0, 0, 0};
  model.rotation.omega = omega;
  model.rotation.ramp_time = 0.0;
  model.rotation.start_time = 0.0;
  model.dt = 1e-5;
  model.skin = 0.2 * r;
  Simulation<TestType> sim(model);

  const double u0 = omega * r0;  // floor speed under the sphere, 0.1 m/s
  // Slip of the contact point against the floor below it.
  auto slip_of = [&](const HostParticles& h) {
    const Vec3 x{h.x[0], h.x[1], h.x[2]}, v{h.v[0], h.v[1], h.v[2]}, w{h.w[0], h.w[1], h.w[2]};
    const Vec3 contact{x.x, x.y, 0.0};
    const Vec3 floor_speed = omega * cross(Vec3{0, 0, 1}, contact);
    return v + cross(w, Vec3{0, 0, -r}) - floor_speed;
  };
  const double t_stick = 2 * u0 / (7 * mu * g);  // 9.7 ms
  double t_found = -1;
  Vec3 v_found{0, 0, 0};
  while (sim.time() < 2 * t_stick) {
    sim.run_steps(1);
    const HostParticles h = sim.download();
    if (t_found < 0 && norm(slip_of(h)) < 1e-3 * u0) {
      t_found = sim.time();
      v_found = {h.v[0], h.v[1], h.v[2]};
    }
  }
  REQUIRE(t_found > 0);
  // The sphere moves 0.15 mm while sliding, 0.3 % of r0: the floor speed
  // under it changes in size by less than 1e-5 and turns by 3e-3 rad, so
  // the belt formulas hold to about 1e-3. Time within 0.2 % (two steps of
  // 1e-5 s: the 1e-3 u0 threshold is crossed within one step of the end of
  // slip); speed along the floor's velocity (+y) within 0.1 %; across it
  // (x) less than 2e-3 u0 (the turn of the floor's velocity). Measured
  // 2026-12-15 (OpenMP, Serial): t 1.8e-4 late, v_y 3.3e-4 low,
  // v_x = -7e-4 u0.
  CHECK(t_found == Approx(t_stick).epsilon(2e-3));
  CHECK(v_found.y == Approx(2.0 / 7.0 * u0).epsilon(1e-3));
  CHECK(std::fabs(v_found.x) < 2e-3 * u0);

  // Rolling: 0.15 s at 2 Omega / 7 turns the velocity by 0.086 rad.
  const HostParticles h1 = sim.download();
  const double t1 = sim.time();
  const Vec3 v1{h1.v[0], h1.v[1], 0.0};
  double worst_slip = 0.0;
  while (sim.time() < t1 + 0.15) {
    sim.run_steps(100);
    worst_slip = std::max(worst_slip, norm(slip_of(sim.download())));
  }
  const HostParticles h2 = sim.download();
  const Vec3 v2{h2.v[0], h2.v[1], 0.0};
  const double turned = std::atan2(cross(v1, v2).z, dot(v1, v2));
  CAPTURE(t_found, t_stick, v_found.x, v_found.y, worst_slip, turned, norm(v1), norm(v2));
  // Sticking: the contact point keeps the floor's speed. The friction that
  // turns the velocity, (2/7) m Omega |v|, is 0.6 % of mu_s m g, so the
  // Mindlin spring holds it with a deflection of 1e-10 m; what slip is left
  // is the spring's decaying transient. Measured 2026-12-15: 2.9e-6 u0;
  // bound 1e-5 u0.
  CHECK(worst_slip < 1e-5 * u0);
  // Angle and speed of the rolling motion: exact for rolling without slip
  // and without rolling resistance; Verlet at 1e-5 s conserves both to far
  // better than the 1e-5 asked (measured 2026-12-15: angle 4e-8, speed
  // 8e-7 relative).
  CHECK(turned == Approx(2.0 / 7.0 * omega * (sim.time() - t1)).epsilon(1e-5));
  CHECK(norm(v2) == Approx(norm(v1)).epsilon(1e-5));
}
