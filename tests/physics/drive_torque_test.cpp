// The drive torque (Simulation::drive_torque): the torque about the rotation
// axis that the turning walls exert on the particles, which the drive must
// supply. Two closed forms, on every backend:
//  - statics: a sphere resting on a turning floor (rotation enabled at zero
//    speed) at horizontal distance d from the axis is held by the normal
//    force m g at its contact, so the drive holds m g d (sign: positive
//    along the axis when the sphere lies on the +y side of an x axis); a
//    second sphere at -d cancels it; the same floor not turning gives 0;
//  - sliding friction: a sphere put at rest on a turntable (vertical axis,
//    Omega from t = 0) slides, and the floor drags it with mu_s m g along
//    the floor's velocity, a torque mu_s m g r0 about the axis, until the
//    contact sticks (moving_wall_test checks that motion).
#include <catch2/catch.hpp>

#include <cmath>

#include "integration/simulation.hpp"
#include "support/precision.hpp"
#include "support/scenarios.hpp"
#include "tumble/backend_list.hpp"

using namespace tumble;

namespace {

constexpr double g = 9.81, r = 0.002;

Model floor_model(double mu, bool rotating, Vec3 axis, Vec3 centre, double omega) {
  Model model = test::one_material_model(test::soft_glass(), mu);
  WallInput floor = test::plane({0, 0, 0}, {0, 0, 1}, "floor");
  floor.spec.rotating = rotating;
  model.walls = {floor};
  model.rotation.enabled = true;
  model.rotation.axis = axis;
  model.rotation.centre = centre;
  model.rotation.omega = omega;
  model.rotation.ramp_time = 0.0;
  model.rotation.start_time = 0.0;
  model.dt = 1e-5;
  model.skin = 0.2 * r;
  return model;
}

// Height of a sphere resting on the floor at its static Hertz overlap:
// m g = (4/3) Y* sqrt(R) delta^1.5, Y* = Y / (2 (1 - nu^2)) glass on glass.
double resting_height() {
  const laws::Material glass = test::soft_glass();
  const double m = test::sphere_mass(glass, r);
  const double y_star = 0.5 * glass.youngs_modulus / (1 - glass.poisson_ratio * glass.poisson_ratio);
  return r - std::pow(m * g / (4.0 / 3.0 * y_star * std::sqrt(r)), 2.0 / 3.0);
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("a sphere resting on a turning floor needs the drive torque m g d", "[physics]",
                        tumble::EnabledBackends) {
  const double d = 0.03, m = test::sphere_mass(test::soft_glass(), r), z = resting_height();
  const Vec3 axis{1, 0, 0}, centre{0, 0, 0.05};
  {
    Model model = floor_model(0.3, true, axis, centre, 0.0);
    model.particles = {test::sphere({0, d, z}, {0, 0, 0}, r)};
    Simulation<TestType> sim(model);
    sim.run_steps(200);
    // At rest under its weight (the sphere starts at the static overlap):
    // the contact force is m g; measured 2026-12-15 (OpenMP, Serial): equal
    // to below 1e-10 relative; with the law in float 4.6e-8 relative, 0.4 of
    // a float rounding (2026-12-24, OpenMP and Serial), against the 16 that
    // law_tolerance allows.
    CHECK(sim.drive_torque() == Approx(m * g * d).epsilon(test::law_tolerance(1e-9)));
  }
  {
    Model model = floor_model(0.3, true, axis, centre, 0.0);
    model.particles = {test::sphere({0, d, z}, {0, 0, 0}, r), test::sphere({0.01, -d, z}, {0, 0, 0}, r)};
    Simulation<TestType> sim(model);
    sim.run_steps(200);
    CHECK(std::abs(sim.drive_torque()) < 1e-9 * m * g * d);
  }
  {
    Model model = floor_model(0.3, false, axis, centre, 0.0);  // the floor does not turn with the body
    model.particles = {test::sphere({0, d, z}, {0, 0, 0}, r)};
    Simulation<TestType> sim(model);
    sim.run_steps(200);
    CHECK(sim.drive_torque() == 0.0);
  }
}

TEMPLATE_LIST_TEST_CASE("a turntable dragging a sliding sphere needs the drive torque mu m g r0", "[physics]",
                        tumble::EnabledBackends) {
  const double mu = 0.3, omega = 2.0, r0 = 0.05, m = test::sphere_mass(test::soft_glass(), r);
  Model model = floor_model(mu, true, {0, 0, 1}, {0, 0, 0}, omega);
  model.particles = {test::sphere({r0, 0, resting_height()}, {0, 0, 0}, r)};
  Simulation<TestType> sim(model);
  // Sliding lasts t = 2 Omega r0 / (7 mu g) = 9.7 ms; the tangential spring
  // reaches the Coulomb limit within about 0.1 ms. Sampled at 3 to 7 ms:
  // the friction force is mu m g along the slip, which stays along the
  // floor's velocity, and the sphere's distance from the axis changes by
  // far less than 1e-5 of r0 (it is dragged along the circle). Measured
  // 2026-12-15 (OpenMP, Serial): within 7e-7 of mu m g r0.
  sim.run_steps(200);
  for (int k = 0; k < 5; ++k) {
    sim.run_steps(100);
    CHECK(sim.drive_torque() == Approx(mu * m * g * r0).epsilon(1e-5));
  }
}
