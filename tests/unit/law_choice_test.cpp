// The laws a case may choose besides the study's ([contact] law), on plain
// numbers, each property against a closed form written out here. The
// linear spring-dashpot (laws/linear_spring_dashpot.hpp): antisymmetry, its
// normal force and Coulomb spring, the restitution calibration against the
// clipped damped oscillator, no history rescale. The Hertz-Mindlin
// "no slip" tangential law (laws/no_slip_tangential.hpp):
//  - antisymmetry: F(n, V, delta_t) == -F(-n, -V, -delta_t) bit for bit;
//  - sticking: F_t = -8 G* a delta_t - 2 c_t sqrt(m* k_t) V_t, with G* from
//    the two materials' shear moduli directly (Johnson 1985, eq. 7.31), not
//    from the pair's slip factor; capped at mu_s F_n;
//  - sliding: |k_t delta_t| = mu_s F_n and F_t = -mu_s F_n delta_t_hat,
//    F_n the total (damped, clipped) normal force;
//  - against the study's law: equal force at small displacement, sliding at
//    2/3 of the study's slip displacement without damping;
//  - a linear spring: the period of tangential oscillations of a pressed
//    sphere is 2 pi sqrt(m / k_t) at any amplitude below sliding (the
//    study's law lengthens it as the amplitude grows);
//  - the history rescale on loading never raises (1/2) k_t |delta_t|^2.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

#include "contact_samples.hpp"
#include "laws/hertz_mindlin.hpp"
#include "laws/no_slip_tangential.hpp"
#include "laws/restitution.hpp"

using namespace tumble;
using namespace tumble::laws;
using namespace tumble::test;

namespace {

// 8 G* a from the materials, independently of PairParams::slip_factor.
double mindlin_stiffness(const Material& a, const Material& b, double r_eff, double overlap) {
  const double g_a = a.youngs_modulus / (2.0 * (1.0 + a.poisson_ratio));
  const double g_b = b.youngs_modulus / (2.0 * (1.0 + b.poisson_ratio));
  const double g_star = 1.0 / ((2.0 - a.poisson_ratio) / g_a + (2.0 - b.poisson_ratio) / g_b);
  return 8.0 * g_star * std::sqrt(r_eff * overlap);
}

PairParams no_slip(const Material& a, const Material& b, double mu_s, double c_n, double c_t) {
  return mix(a, b, Interaction{mu_s, 0.0, c_n, c_t, ContactLaw::hertz_mindlin_no_slip});
}

// The elastic and damping parts of the normal force, written out
// (docs/physics.md section 3); the total is max(sum, 0).
std::pair<double, double> normal_parts(const PairParams& p, const ContactGeometry& g) {
  const double a = std::sqrt(g.r_eff * g.overlap);
  const double f_cn = 4.0 / 3.0 * p.y_star * a * g.overlap;
  const double f_dn = p.c_n * std::sqrt(6.0 * g.m_eff * p.y_star * a) * dot(g.velocity, g.normal);
  return {f_cn, f_dn};
}

// The linear law's normal parts (laws/linear_spring_dashpot.hpp).
std::pair<double, double> linear_normal_parts(const PairParams& p, const ContactGeometry& g) {
  return {p.k_n * g.overlap, 2.0 * p.c_n * std::sqrt(g.m_eff * p.k_n) * dot(g.velocity, g.normal)};
}

}  // namespace

TEST_CASE("no slip and linear: the law is bitwise odd in (n, V, delta_t)", "[unit]") {
  for (const ContactLaw law : {ContactLaw::hertz_mindlin_no_slip, ContactLaw::linear_spring_dashpot}) {
  ContactSampler sample(5, law);
  for (int k = 0; k < 20000; ++k) {
    const RandomContact c = sample.next();
    REQUIRE(c.params.law == law);
    Vec3 d1 = c.history, d2 = -1.0 * c.history;
    ContactGeometry flipped = c.geometry;
    flipped.normal = -1.0 * c.geometry.normal;
    flipped.velocity = -1.0 * c.geometry.velocity;
    const ContactResponse r1 = contact_response(c.params, c.geometry, c.dt, d1);
    const ContactResponse r2 = contact_response(c.params, flipped, c.dt, d2);
    INFO("sample " << k);
    // == per component (a zeroed history is +0 on both sides).
    REQUIRE(exactly_equal(r1.force, -1.0 * r2.force));
    REQUIRE(exactly_equal(d1, -1.0 * d2));
    REQUIRE(exactly_equal(r1.torque, r2.torque));
    REQUIRE(r1.normal == r2.normal);
  }
  }
}

namespace {

// Random contacts of a law with a linear tangential spring (no slip: k_t =
// 8 G* a; linear: the case's k_t), each regime against the formulas.
void check_spring_regimes(ContactLaw law, unsigned seed) {
  ContactSampler sample(seed, law);
  const bool linear = law == ContactLaw::linear_spring_dashpot;
  int sticking = 0, sliding = 0, capped = 0;
  for (int k = 0; k < 20000; ++k) {
    const RandomContact c = sample.next();
    const PairParams& p = c.params;
    const ContactGeometry& g = c.geometry;
    const Vec3 n = g.normal;
    const auto [f_cn, f_dn] = linear ? linear_normal_parts(p, g) : normal_parts(p, g);
    // The history as the law sees it before the increment: turned into the
    // tangent plane with its length kept (no rescale: overlap_before = 0).
    Vec3 in_plane = c.history - dot(c.history, n) * n;
    if (norm(in_plane) > 0.0) in_plane = (norm(c.history) / norm(in_plane)) * in_plane;
    const Vec3 v_t = g.velocity - dot(g.velocity, n) * n;
    const Vec3 predicted = in_plane + c.dt * v_t;
    // k_t from the sampled moduli is not available here (the sampler keeps
    // only the mixed pair); 2 Y* / slip_factor a is checked against the
    // materials in the next test.
    const double k_t = linear ? p.k_t : 2.0 * p.y_star / p.slip_factor * std::sqrt(g.r_eff * g.overlap);
    Vec3 d = c.history;
    const ContactResponse resp = contact_response(p, g, c.dt, d);
    const Vec3 f_t = resp.force + resp.normal * n;
    // The normal force the contact carries, against the written-out one
    // (F_cn + F_dn cancels near the clip: rounding relative to F_cn + |F_dn|).
    REQUIRE(std::fabs(resp.normal - std::max(f_cn + f_dn, 0.0)) <= 1e-12 * (f_cn + std::fabs(f_dn)));
    const double limit = p.mu_s * resp.normal;
    INFO("sample " << k << ": |F_t| " << norm(f_t) << ", mu_s F_n " << limit);
    REQUIRE(norm(f_t) <= limit * (1.0 + 4 * eps) + 8 * eps * resp.normal);
    if (!(limit > 0.0)) {
      REQUIRE(norm(d) == 0.0);
      REQUIRE(norm(f_t) == 0.0);
      continue;
    }
    const double spring = k_t * norm(predicted);
    if (std::fabs(spring - limit) < 1e-9 * limit) continue;  // at the threshold rounding decides
    if (spring > limit) {
      ++sliding;
      REQUIRE(k_t * norm(d) == Approx(limit).epsilon(1e-12));
      REQUIRE(norm(f_t - (-limit / norm(predicted)) * predicted) <= 1e-12 * limit + 8 * eps * resp.normal);
    } else {
      const Vec3 spring_force = -k_t * predicted;
      const Vec3 dashpot = -2.0 * p.c_t * std::sqrt(g.m_eff * k_t) * v_t;
      const Vec3 free = spring_force + dashpot;
      // Rounding is relative to the two terms, which may nearly cancel, and
      // to F_n, which f_t is recovered past (force + F_n n).
      const double terms = norm(spring_force) + norm(dashpot);
      const double recovered = 8 * eps * resp.normal;
      REQUIRE(norm(d - predicted) <= 1e-12 * norm(predicted) + 1e-300);
      if (norm(free) <= limit * (1.0 - 1e-9)) {
        ++sticking;
        REQUIRE(norm(f_t - free) <= 1e-12 * terms + recovered + 1e-300);
      } else if (norm(free) > limit * (1.0 + 1e-9)) {
        ++capped;  // spring below the limit, spring + dashpot above: scaled onto it
        REQUIRE(std::fabs(norm(f_t) - limit) <= 1e-12 * limit + recovered);
        REQUIRE(norm(f_t - (limit / norm(free)) * free) <= 1e-12 * terms * limit / norm(free) + recovered);
      }
    }
  }
  CAPTURE(linear, sticking, sliding, capped);
  CHECK(sticking > 1000);
  CHECK(sliding > 1000);
  CHECK(capped > 100);
}

}  // namespace

TEST_CASE("no slip: a sticking contact is Mindlin's linear spring and dashpot, a sliding one Coulomb on F_n",
          "[unit]") {
  check_spring_regimes(ContactLaw::hertz_mindlin_no_slip, 17);
}

TEST_CASE("linear: F_n = max(k_n delta + 2 zeta_n sqrt(m* k_n) V_n, 0); the tangential spring k_t with Coulomb on F_n",
          "[unit]") {
  check_spring_regimes(ContactLaw::linear_spring_dashpot, 23);
}

TEST_CASE("no slip: k_t = 8 G* a of the mixed shear moduli, and the study's law's initial slope", "[unit]") {
  const Material glass{2500.0, 2.16e6, 0.30}, steel{7850.0, 210e9, 0.29}, nylon{1140.0, 2.5e9, 0.40};
  const double r_eff = 0.002, overlap = 1e-5, m_eff = 3e-4, dt = 1e-7;
  for (const auto& [a, b] : {std::pair{glass, glass}, std::pair{glass, steel}, std::pair{nylon, steel}}) {
    const PairParams p = no_slip(a, b, 0.4, 0.0, 0.0);
    const double k_t = mindlin_stiffness(a, b, r_eff, overlap);
    CHECK(no_slip_stiffness(p, overlap, r_eff) == Approx(k_t).epsilon(1e-13));
    // A tiny displacement, no velocity, no damping: F = -k_t delta_t.
    ContactGeometry g{{0, 0, 1}, overlap, {0, 0, 0}, r_eff, m_eff, 0.002, 0.002};
    const double f_cn = 4.0 / 3.0 * p.y_star * std::sqrt(r_eff * overlap) * overlap;
    const double small = 1e-6 * p.mu_s * f_cn / k_t;
    Vec3 d{small, 0, 0};
    const ContactResponse r = contact_response(p, g, dt, d);
    CHECK(r.force.x == Approx(-k_t * small).epsilon(1e-12));
    // The study's law at the same displacement: the same force to O(xi).
    PairParams zhou = p;
    zhou.law = ContactLaw::zhou2002;
    Vec3 dz{small, 0, 0};
    CHECK(contact_response(zhou, g, dt, dz).force.x == Approx(r.force.x).epsilon(2e-6));
    // Without damping the no-slip spring reaches mu_s F_cn at
    // mu_s F_cn / k_t = (2/3) delta_t,max: it slides there, the study's
    // law only at delta_t,max.
    const double slip_limit = p.mu_s * overlap * p.slip_factor;
    CHECK(p.mu_s * f_cn / k_t == Approx(2.0 / 3.0 * slip_limit).epsilon(1e-12));
    Vec3 before{0.66 * slip_limit, 0, 0}, after{0.67 * slip_limit, 0, 0};
    contact_response(p, g, dt, before);
    contact_response(p, g, dt, after);
    CHECK(before.x == 0.66 * slip_limit);                                  // kept: sticking
    CHECK(after.x == Approx(2.0 / 3.0 * slip_limit).epsilon(1e-12));       // clamped: sliding
  }
}

namespace {

// Undamped tangential oscillation of a sphere pressed on a rigid plane with
// overlap `overlap`, the contact point displaced at amplitude `share` of the
// sliding displacement, integrated with the engine's kick-drift-kick scheme
// (the sphere does not rotate: x is the contact point). Mean period from
// upward zero crossings.
double oscillation_period(ContactLaw law, const Material& mat, double radius, double overlap, double share) {
  const PairParams p = mix(mat, mat, Interaction{0.3, 0.0, 0.0, 0.0, law});
  const double m = sphere_mass(mat, radius);
  const double k_t = 2.0 * p.y_star / p.slip_factor * std::sqrt(radius * overlap);
  const double f_cn = 4.0 / 3.0 * p.y_star * std::sqrt(radius) * std::pow(overlap, 1.5);
  const double omega = std::sqrt(k_t / m);
  const double h = 2.0 * M_PI / omega / 4000.0;
  ContactGeometry g{{0, 0, -1}, overlap, {0, 0, 0}, radius, m, radius, radius};
  const double sliding_at = p.mu_s * f_cn / k_t;  // no-slip spring at the Coulomb limit
  const TangentialOscillation o = tangential_oscillation(p, g, h, share * sliding_at * omega);
  REQUIRE(o.crossings >= 7);
  return o.period;
}

}  // namespace

TEST_CASE("no slip: tangential oscillations keep the period 2 pi sqrt(m / k_t) at every amplitude below sliding",
          "[unit]") {
  // A linear spring: the period does not depend on the amplitude. At 0.9 of
  // the sliding amplitude Verlet's phase error (omega h)^2 / 24 = 1e-7
  // remains. The study's law softens: its period at the same amplitude is
  // longer (checked, so that the test tells the laws apart).
  const Material glass{2500.0, 2.16e6, 0.30};
  const double radius = 0.005, overlap = 0.01 * radius;
  const double m = sphere_mass(glass, radius);
  const double k_t = mindlin_stiffness(glass, glass, radius, overlap);
  const double expected = 2.0 * M_PI * std::sqrt(m / k_t);
  for (double share : {1e-4, 0.3, 0.9}) {
    const double t = oscillation_period(ContactLaw::hertz_mindlin_no_slip, glass, radius, overlap, share);
    CAPTURE(share, t, expected);
    CHECK(t == Approx(expected).epsilon(1e-6));
  }
  const double zhou = oscillation_period(ContactLaw::zhou2002, glass, radius, overlap, 0.9);
  CAPTURE(zhou / expected);
  CHECK(zhou > 1.02 * expected);
}

TEST_CASE("no slip: the history rescale on loading never raises the stored energy (1/2) k_t |delta_t|^2", "[unit]") {
  const Material glass{2500.0, 2.16e6, 0.30};
  const PairParams p = no_slip(glass, glass, 0.4, 0.0, 0.0);
  const double r_eff = 0.001;
  for (double delta_0 : {1e-6, 2e-5}) {
    for (double ratio : {0.5, 0.999, 1.0 + 1e-6, 1.1, 2.0, 10.0}) {
      const double delta_1 = delta_0 * ratio;
      const double l0 = 1e-7;
      Vec3 d{l0, 0, 0};
      rescale_history_for_loading(delta_1, delta_0, d);
      const double k_0 = no_slip_stiffness(p, delta_0, r_eff), k_1 = no_slip_stiffness(p, delta_1, r_eff);
      CAPTURE(delta_0, ratio);
      CHECK(0.5 * k_1 * d.x * d.x <= 0.5 * k_0 * l0 * l0 * (1 + 1e-12));
      if (ratio > 1.0) CHECK(k_1 * d.x == Approx(k_0 * l0).epsilon(1e-12));  // the sticking force is kept
      if (ratio < 1.0) CHECK(d.x == l0);
    }
  }
}

namespace {

// The clipped linear impact in closed form (units of T = sqrt(m*/k_n) and
// v0): s = exp(-zeta t) sin(w t) / w, w = sqrt(1 - zeta^2), until the force
// s + 2 zeta s' first reaches zero, at w t* = pi - atan2(2 zeta w,
// 1 - 2 zeta^2); from there the bodies part at constant speed, so
// e = -s'(t*) (Schwager & Poeschel 2007). Underdamped zeta < 1 only.
struct LinearImpact {
  double restitution, force_duration;
};
LinearImpact linear_closed_form(double zeta) {
  const double w = std::sqrt(1.0 - zeta * zeta);
  const double t = (M_PI - std::atan2(2.0 * zeta * w, 1.0 - 2.0 * zeta * zeta)) / w;
  const double speed = std::exp(-zeta * t) * (std::cos(w * t) - zeta / w * std::sin(w * t));
  return {-speed, t};
}

}  // namespace

TEST_CASE("linear: the restitution calibration matches the clipped damped oscillator in closed form", "[unit]") {
  // laws/restitution integrates s'' = -max(s + 2 zeta s', 0) numerically;
  // the closed form is independent of it. The contact ends at s = 0, after
  // the force has ended at t*: the duration is longer than t* for zeta > 0.
  CHECK(dimensionless_impact(0.0, NormalLaw::linear).duration == Approx(M_PI).epsilon(1e-6));
  CHECK(dimensionless_impact(0.0, NormalLaw::linear).max_overlap == Approx(1.0).epsilon(1e-8));
  CHECK(restitution_from_damping(0.0, NormalLaw::linear) == Approx(1.0).epsilon(1e-8));
  for (double zeta : {0.01, 0.05, 0.2, 0.5, 0.7, 0.9, 0.99}) {
    const LinearImpact exact = linear_closed_form(zeta);
    const double e = restitution_from_damping(zeta, NormalLaw::linear);
    CAPTURE(zeta, e, exact.restitution);
    CHECK(e == Approx(exact.restitution).epsilon(1e-9));
    CHECK(dimensionless_impact(zeta, NormalLaw::linear).duration >= exact.force_duration);
    // The inverse returns zeta.
    CHECK(damping_from_restitution(exact.restitution, NormalLaw::linear) == Approx(zeta).epsilon(1e-8));
  }
  // The unclipped oscillator's exp(-pi zeta / w) is not the answer: the
  // clip makes e larger (the attractive end of the dashpot is cut off).
  const double zeta = 0.3;
  CHECK(restitution_from_damping(zeta, NormalLaw::linear) >
        1.01 * std::exp(-M_PI * zeta / std::sqrt(1.0 - zeta * zeta)));
  // The whole range a case may ask for is reachable.
  CHECK(restitution_from_damping(damping_from_restitution(0.01, NormalLaw::linear), NormalLaw::linear) ==
        Approx(0.01).epsilon(1e-5));
}

TEST_CASE("linear: the tangential history is not rescaled on loading (the stiffness does not change)", "[unit]") {
  const Material glass{2500.0, 2.16e6, 0.30};
  Interaction in{0.4, 0.0, 0.0, 0.0, ContactLaw::linear_spring_dashpot};
  in.k_n = 1e5;
  in.k_t = 2.0 / 7.0 * in.k_n;
  const PairParams p = mix(glass, glass, in);
  ContactGeometry g{{0, 0, 1}, 2e-5, {0, 0, 0}, 0.002, 3e-4, 0.002, 0.002};
  g.overlap_before = 1e-5;  // loading
  Vec3 d{1e-7, 0, 0};
  const ContactResponse r = contact_response(p, g, 1e-6, d);
  CHECK(d.x == 1e-7);
  CHECK(r.force.x == Approx(-in.k_t * 1e-7).epsilon(1e-14));
  CHECK(r.normal == Approx(in.k_n * 2e-5).epsilon(1e-14));
}
