// The laws a case may choose besides the study's ([contact] law), in
// simulated contacts on every backend, against closed forms; the no-slip
// checks also run the study's law, so the test fails if the choice does not
// reach the kernels. Hertz-Mindlin "no slip":
//  - a sphere resting on a rigid plane under gravity, its contact point
//    set moving by a small tangential speed, rocks with
//    omega^2 = k_t (1/m + R^2/I) = (7/2) k_t / m, k_t = 8 G* sqrt(R delta_0),
//    delta_0 the Hertz static overlap (m g = (4/3) Y* sqrt(R) delta_0^1.5),
//    at any amplitude below sliding (a linear spring); the study's law,
//    with the same initial stiffness, softens and rocks slower at 0.5 of
//    the sliding amplitude;
//  - an oblique impact that slides throughout gives a tangential impulse of
//    exactly mu_s times the normal one (Coulomb on the total normal force),
//    dv_t = -mu_s dv_n and dw = (5/2) mu_s dv_n / R; the study's law caps
//    at mu_s min(F_cn, F_n) and gives less.
// The linear spring-dashpot:
//  - a head-on impact on a rigid plane: the force lasts t* sqrt(m / k_n)
//    and e = -s'(t*) of the clipped damped oscillator (closed form, as in
//    tests/unit/law_choice_test.cpp), the undamped one pi sqrt(m / k_n)
//    with e = 1;
//  - the rocking sphere with k_t = (2/7) k_n: omega^2 = (7/2) k_t / m = k_n / m.
#include <catch2/catch.hpp>
#include <cmath>

#include "integration/simulation.hpp"
#include "support/scenarios.hpp"
#include "tumble/backend_list.hpp"
#include "support/precision.hpp"

using namespace tumble;

namespace {

laws::Material rigid_plane() {
  laws::Material m{};
  m.rigid = true;
  return m;
}

Model on_plane(const laws::Material& mat, const laws::Interaction& in, double r, double dt, Vec3 gravity) {
  Model model;
  model.particle_materials = {mat};
  model.wall_materials = {rigid_plane()};
  model.particle_particle = in;
  model.particle_wall = in;
  model.gravity = gravity;
  model.dt = dt;
  model.skin = 0.01 * r;
  model.walls = {test::plane({0, 0, 0}, {0, 0, 1}, "floor")};
  return model;
}

struct Rocking {
  double period;            // measured, from the contact point's speed
  double expected;          // 2 pi / omega of the linear spring
};

// The sphere at its static overlap, at rest but for a tangential speed of
// its centre chosen so that the contact point's amplitude is `share` of the
// no-slip sliding displacement mu_s m g / k_t.
// The linear law's stiffness here: a static overlap like soft glass's.
constexpr double linear_k_n = 1000.0;  // N/m

template <class Backend>
Rocking rocking(laws::ContactLaw law, double share) {
  const laws::Material glass = test::soft_glass();
  const double r = 0.005, g = 9.81, mu = 0.3;
  const double m = test::sphere_mass(glass, r), inertia = 0.4 * m * r * r;
  const double y_star = glass.youngs_modulus / (1.0 - glass.poisson_ratio * glass.poisson_ratio);
  const double shear = glass.youngs_modulus / (2.0 * (1.0 + glass.poisson_ratio));
  const double g_star = shear / (2.0 - glass.poisson_ratio);  // rigid plane: 1/G* = (2 - nu)/G
  const bool linear = law == laws::ContactLaw::linear_spring_dashpot;
  const double delta_0 =
      linear ? m * g / linear_k_n : std::pow(m * g / (4.0 / 3.0 * y_star * std::sqrt(r)), 2.0 / 3.0);
  const double k_t = linear ? 2.0 / 7.0 * linear_k_n : 8.0 * g_star * std::sqrt(r * delta_0);
  const double omega = std::sqrt(k_t * (1.0 / m + r * r / inertia));
  const double period = 2.0 * M_PI / omega;
  const double speed = share * mu * m * g / k_t * omega;
  // No tangential damping: the undamped frequency is the closed form.
  const laws::NormalLaw normal = linear ? laws::NormalLaw::linear : laws::NormalLaw::hertz;
  laws::Interaction in{mu, 0.0, laws::damping_from_restitution(0.5, normal), 0.0, law};
  in.k_n = linear ? linear_k_n : 0.0;
  in.k_t = linear ? k_t : 0.0;
  Model model = on_plane(glass, in, r, period / 2000.0, {0, 0, -g});
  model.particles = {test::sphere({0, 0, r - delta_0}, {speed, 0, 0}, r)};
  Simulation<Backend> sim(model);
  // Contact-point speed u' = v_x - R w_y (the contact point is at -R z).
  double previous = speed, first = -1.0, last = -1.0;
  int crossings = 0;
  const int every = 5;
  for (int k = 0; k < 2000 * 4 / every; ++k) {
    sim.run_steps(every);
    const HostParticles h = sim.download();
    const double u = h.v[0] - r * h.w[1];
    if (previous > 0.0 && u <= 0.0) {
      const double t = (sim.step_count() - every * u / (u - previous)) * model.dt;
      if (first < 0.0) first = t;
      last = t;
      ++crossings;
    }
    previous = u;
  }
  REQUIRE(crossings >= 3);
  return {(last - first) / (crossings - 1), period};
}

struct Slide {
  double dv_t, dv_n, dw;  // changes of v_x, v_z and w_y over the impact
};

template <class Backend>
Slide sliding_impact(laws::ContactLaw law, double mu) {
  const laws::Material aluminium{2700.0, 70e9, 0.33};
  const double r = 0.1, v_n = 0.2;
  const double m = test::sphere_mass(aluminium, r);
  const double y_star = aluminium.youngs_modulus / (1.0 - aluminium.poisson_ratio * aluminium.poisson_ratio);
  const double duration = test::hertz_closed_form(y_star, r, m, v_n).duration;
  const laws::Interaction in{mu, 0.0, laws::damping_from_restitution(0.5), laws::damping_from_restitution(0.5), law};
  Model model = on_plane(aluminium, in, r, duration / 4000.0, {0, 0, 0});
  // The contact point's tangential speed 2 m/s falls by (7/2) mu (1 + e) v_n
  // = 0.32 m/s at most: it slides throughout.
  model.particles = {test::sphere({0, 0, r}, {2.0, 0.0, -v_n}, r)};
  Simulation<Backend> sim(model);
  const HostParticles before = sim.download();
  sim.run_steps(static_cast<long>(1.3 * duration / model.dt));
  const HostParticles after = sim.download();
  REQUIRE(after.v[2] > 0.0);  // it has bounced
  REQUIRE(after.x[2] > r);    // and left
  return {after.v[0] - before.v[0], after.v[2] - before.v[2], after.w[1] - before.w[1]};
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("no slip: a sphere rocking on a plane has the Mindlin frequency at any amplitude",
                        "[physics]", tumble::EnabledBackends) {
  // Sampling every 5 of 2000 steps a period, with linear interpolation of
  // the crossings. Measured 2026-12-17 on Serial and OpenMP: 4.1e-7 short at
  // both amplitudes; the study's law 4.1 % long at 0.5.
  for (double share : {0.05, 0.5}) {
    const Rocking no_slip = rocking<TestType>(laws::ContactLaw::hertz_mindlin_no_slip, share);
    CAPTURE(share, no_slip.period, no_slip.expected, no_slip.period / no_slip.expected - 1.0);
    CHECK(no_slip.period == Approx(no_slip.expected).epsilon(1e-5));
  }
  const Rocking study = rocking<TestType>(laws::ContactLaw::zhou2002, 0.5);
  CAPTURE(study.period / study.expected);
  CHECK(study.period > 1.01 * study.expected);
}

TEMPLATE_LIST_TEST_CASE("no slip: a sliding impact's tangential impulse is exactly mu_s times the normal one",
                        "[physics]", tumble::EnabledBackends) {
  const double mu = 0.3, r = 0.1;
  const Slide s = sliding_impact<TestType>(laws::ContactLaw::hertz_mindlin_no_slip, mu);
  CAPTURE(s.dv_t, s.dv_n, s.dw);
  // The impulses are sums of forces stored in the state's precision.
  CHECK(s.dv_t == Approx(-mu * s.dv_n).epsilon(test::state_tolerance(1e-9)));
  CHECK(s.dw == Approx(2.5 * mu * s.dv_n / r).epsilon(test::state_tolerance(1e-9)));
  // Measured 2026-12-17: the study's law gives 0.759 of the Coulomb impulse.
  const Slide study = sliding_impact<TestType>(laws::ContactLaw::zhou2002, mu);
  CAPTURE(study.dv_t / (-mu * study.dv_n));
  CHECK(-study.dv_t < 0.99 * mu * study.dv_n);
}

namespace {

// The clipped linear impact in closed form (see tests/unit/law_choice_test):
// the force ends at w t* = pi - atan2(2 zeta w, 1 - 2 zeta^2), e = -s'(t*).
struct LinearImpact {
  double restitution, force_duration;  // e; the force's duration in units of sqrt(m*/k_n)
};
LinearImpact linear_closed_form(double zeta) {
  const double w = std::sqrt(1.0 - zeta * zeta);
  const double t = (M_PI - std::atan2(2.0 * zeta * w, 1.0 - 2.0 * zeta * zeta)) / w;
  return {-std::exp(-zeta * t) * (std::cos(w * t) - zeta / w * std::sin(w * t)), t};
}

struct Bounce {
  double restitution, force_duration, time_unit;
};

template <class Backend>
Bounce linear_bounce(double zeta) {
  const laws::Material aluminium{2700.0, 70e9, 0.33};
  const double r = 0.1, v_n = 0.2, k_n = 1e6;
  const double m = test::sphere_mass(aluminium, r);
  const double unit = std::sqrt(m / k_n);
  laws::Interaction in{0.3, 0.0, zeta, zeta, laws::ContactLaw::linear_spring_dashpot};
  in.k_n = k_n;
  in.k_t = 2.0 / 7.0 * k_n;
  Model model = on_plane(aluminium, in, r, M_PI * unit / 4000.0, {0, 0, 0});
  model.particles = {test::sphere({0, 0, r + 0.25 * model.dt * v_n}, {0.0, 0.0, -v_n}, r)};
  Simulation<Backend> sim(model);
  long pushing = 0;
  for (long k = 0; k < 6000; ++k) {
    sim.run_steps(1);
    if (sim.download().force[2] > 0.0) ++pushing;
  }
  const HostParticles after = sim.download();
  REQUIRE(after.x[2] > r);  // it has left
  return {after.v[2] / v_n, pushing * model.dt, unit};
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("linear: a head-on impact lasts and rebounds as the clipped damped oscillator",
                        "[physics]", tumble::EnabledBackends) {
  // 4000 steps per undamped contact: the force's duration is counted in
  // whole steps (1/4000 of it), the restitution is Verlet's to O(dt^2) with
  // the dashpot at half-step velocities (first order in dt, about 1e-4 of
  // e at zeta = 0.3 here).
  for (double zeta : {0.0, 0.3}) {
    const Bounce b = linear_bounce<TestType>(zeta);
    const LinearImpact exact = linear_closed_form(zeta);
    CAPTURE(zeta, b.restitution, exact.restitution, b.force_duration / b.time_unit, exact.force_duration);
    CHECK(b.restitution == Approx(exact.restitution).epsilon(1e-3));
    CHECK(b.force_duration / b.time_unit == Approx(exact.force_duration).epsilon(1e-3));
  }
}

TEMPLATE_LIST_TEST_CASE("linear: a sphere rocking on a plane has omega^2 = (7/2) k_t / m", "[physics]",
                        tumble::EnabledBackends) {
  for (double share : {0.05, 0.5}) {
    const Rocking linear = rocking<TestType>(laws::ContactLaw::linear_spring_dashpot, share);
    CAPTURE(share, linear.period, linear.expected, linear.period / linear.expected - 1.0);
    CHECK(linear.period == Approx(linear.expected).epsilon(1e-5));
  }
}
