// tests/support/scenarios: small Models for the physics tests, built the way
// a case file would build them (plain host data).
#pragma once
#include <cmath>
#include <vector>

#include "model/model.hpp"
#include "laws/restitution.hpp"

namespace tumble::test {

inline laws::Material glass_10mm() { return {2800.0, 48e9, 0.20}; }    // SPEC.md section 1 check case
inline laws::Material aluminium() { return {2699.0, 70e9, 0.30}; }
// A wall material that makes Y* of a particle-wall contact equal to that of a
// rigid plane: 1/Y* = (1 - nu^2)/Y + 0 when the wall's modulus is huge.
inline laws::Material rigid() { return {1.0, 1e30, 0.0}; }
inline laws::Material soft_glass() { return {2500.0, 2.16e6, 0.30}; }  // SPEC.md section 3 default

inline laws::Interaction frictionless_elastic() { return {0.0, 0.0, 0.0, 0.0}; }

inline laws::Interaction with_restitution(double e, double mu_s, double mu_r) {
  const double c = laws::damping_from_restitution(e);
  return {mu_s, mu_r, c, c};
}

inline double sphere_mass(const laws::Material& m, double r) { return m.density * 4.0 / 3.0 * M_PI * r * r * r; }

// Elastic Hertz impact closed forms (Johnson 1985, section 11.4): relative
// approach speed v, K = (4/3) Y* sqrt(R*).
struct HertzImpact {
  double max_overlap, max_force, duration;
};
inline HertzImpact hertz_closed_form(double y_star, double r_eff, double m_eff, double v) {
  const double k = 4.0 / 3.0 * y_star * std::sqrt(r_eff);
  const double d = std::pow(15.0 * m_eff * v * v / (16.0 * y_star * std::sqrt(r_eff)), 0.4);
  // Contact duration 2 * 1.4716 * d / v (Johnson eq. 11.24 with the exact
  // Beta-function constant 1.4716).
  return {d, k * std::pow(d, 1.5), 2.0 * 1.4716 * d / v};
}

inline ParticleSpec sphere(Vec3 x, Vec3 v, double r, Vec3 w = {0, 0, 0}, int material = 0) {
  ParticleSpec s;
  s.x = x;
  s.v = v;
  s.w = w;
  s.radius = r;
  s.material = material;
  return s;
}

// One material for particles and walls, restitution 0.5, sliding
// friction mu, no rolling resistance: the model of the floor and turntable
// tests (moving_wall_test, drive_torque_test), without particles or walls.
inline Model one_material_model(const laws::Material& m, double mu) {
  Model model;
  model.particle_materials = {m};
  model.wall_materials = {m};
  model.particle_particle = with_restitution(0.5, mu, 0.0);
  model.particle_wall = model.particle_particle;
  return model;
}

// One soft-glass sphere of radius r at rest at x among the given walls,
// no gravity (one_material_model, mu 0.3): the model of the tests that
// compare the force of a sphere pressed into edges, corners and junctions
// with the summed Hertz forces (edge_contact_test, baffle_junction_test).
inline Model still_sphere_model(const std::vector<WallInput>& walls, Vec3 x, double r, double dt) {
  Model model = one_material_model(soft_glass(), 0.3);
  model.walls = walls;
  model.gravity = {0, 0, 0};
  model.dt = dt;
  model.skin = 0.2 * r;
  model.particles = {sphere(x, {0, 0, 0}, r)};
  return model;
}

inline WallInput plane(Vec3 point, Vec3 normal, const char* name = "plane") {
  WallInput w;
  w.spec.kind = WallKind::plane;
  w.spec.point = point;
  w.spec.normal = normal;
  w.spec.material = 0;
  w.name = name;
  return w;
}

}  // namespace tumble::test
