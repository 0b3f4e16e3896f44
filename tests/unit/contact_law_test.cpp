// The contact law on plain numbers (src/laws/, no Kokkos): properties the
// engine relies on, checked over many random contacts, and two closed forms
// measured with a tiny host integrator around the law itself.
//  - antisymmetry: F(n, V, delta_t) == -F(-n, -V, -delta_t) bit for bit
//    (CONTRIBUTING.md "How to add a contact law", step 2; docs/physics.md
//    section 4), and mix(a, b) == mix(b, a);
//  - the damping clip: |F_n| = max(F_cn + F_dn, 0) (SPEC.md section 1);
//  - the slip limit: |F_t| <= mu_s min(F_cn, F_n), history clamped to
//    delta_t,max;
//  - the rolling stop: apply_rolling_resistance never reverses a spin;
//  - the Mindlin stick stiffness k_t / k_n = 2 (1 - nu) / (2 - nu), through
//    the period of small tangential oscillations of a pressed sphere;
//  - the weak-damping limit of restitution, 1 - e = alpha c_n + O(c_n^2),
//    with alpha from first-order energy balance (independent of
//    laws/restitution.cpp).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <utility>

#include "contact_samples.hpp"
#include "laws/hertz_mindlin.hpp"
#include "laws/pair_params.hpp"

using namespace tumble;
using namespace tumble::laws;
using namespace tumble::test;

namespace {

// The contact regimes, judged from the formulas of docs/physics.md
// sections 3-4 written out here rather than taken from the law.
struct Regime {
  double f_cn, f_dn, slip_limit, predicted_length;
  bool clipped() const { return f_cn + f_dn <= 0.0; }
  bool sliding() const { return slip_limit > 0.0 && f_cn > 0.0 && predicted_length >= slip_limit; }
};

Regime regime_of(const RandomContact& c) {
  const PairParams& p = c.params;
  const ContactGeometry& g = c.geometry;
  Regime r{};
  r.f_cn = 4.0 / 3.0 * p.y_star * std::sqrt(g.r_eff) * std::pow(g.overlap, 1.5);
  const double v_n = dot(g.velocity, g.normal);
  r.f_dn = p.c_n * std::sqrt(6.0 * g.m_eff * p.y_star * std::sqrt(g.r_eff * g.overlap)) * v_n;
  r.slip_limit = p.mu_s * g.overlap * p.slip_factor;
  // History turned into the tangent plane with its length kept, then the
  // increment V_t dt (docs/physics.md section 4, steps 1 and 2).
  const Vec3 n = g.normal;
  Vec3 in_plane = c.history - dot(c.history, n) * n;
  if (norm(in_plane) > 0.0) in_plane = (norm(c.history) / norm(in_plane)) * in_plane;
  const Vec3 v_t = g.velocity - v_n * n;
  r.predicted_length = norm(in_plane + c.dt * v_t);
  return r;
}

}  // namespace

TEST_CASE("the contact law is bitwise odd in (n, V, delta_t) and mix is symmetric", "[unit]") {
  // CONTRIBUTING.md step 2: the full neighbour list evaluates each pair from
  // both rows and needs exactly opposite forces and histories. Exact ==, no
  // tolerance: IEEE negation and a - b = -(b - a) are exact. (== rather
  // than a bit compare only so that a zeroed history, +0 on both sides,
  // counts as opposite.)
  ContactSampler sample(20261212);
  int clipped = 0, sliding = 0, sticking = 0, capped = 0, no_stiffness = 0;
  for (int k = 0; k < 20000; ++k) {
    const RandomContact c = sample.next();
    ContactGeometry mirrored = c.geometry;
    mirrored.normal = -c.geometry.normal;
    mirrored.velocity = -c.geometry.velocity;
    Vec3 d_a = c.history, d_b = -c.history;
    const ContactResponse a = contact_response(c.params, c.geometry, c.dt, d_a);
    const ContactResponse b = contact_response(c.params, mirrored, c.dt, d_b);
    INFO("sample " << k);
    REQUIRE(exactly_equal(a.force, -b.force));
    REQUIRE(exactly_equal(d_a, -d_b));
    // Same lever on both sides here, so the torques R n x F_t are equal:
    // (-n) x (-F_t) = n x F_t exactly.
    REQUIRE(exactly_equal(a.torque, b.torque));
    REQUIRE(a.normal == b.normal);
    REQUIRE(a.rolling == b.rolling);

    const Regime r = regime_of(c);
    const double f_t = norm(a.force + a.normal * c.geometry.normal);
    if (r.clipped()) ++clipped;
    if (!(c.params.mu_s > 0.0)) ++no_stiffness;
    else if (r.sliding()) ++sliding;
    else {
      ++sticking;
      if (f_t >= c.params.mu_s * r.f_cn * (1.0 - 1e-12)) ++capped;
    }
  }
  // The sample must cover every branch of the law, or the test proves less
  // than its name says. Counts measured 2026-12-12 (seed 20261212).
  CAPTURE(clipped, sliding, sticking, capped, no_stiffness);
  CHECK(clipped > 1000);
  CHECK(sliding > 1000);
  CHECK(sticking > 1000);
  CHECK(capped > 50);
  CHECK(no_stiffness > 200);

  // mix(a, b) == mix(b, a) bit for bit: a + b == b + a in IEEE arithmetic.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> modulus(1e6, 1e11), ratio(0.0, 0.49);
  for (int k = 0; k < 1000; ++k) {
    const Material a{1000.0, modulus(rng), ratio(rng)}, b{3000.0, modulus(rng), ratio(rng)};
    const Interaction in{0.3, 0.01, 0.1, 0.2};
    const PairParams ab = mix(a, b, in), ba = mix(b, a, in);
    // Field by field: a bit compare of the struct would read its padding.
    REQUIRE(same_bits(ab.y_star, ba.y_star));
    REQUIRE(same_bits(ab.slip_factor, ba.slip_factor));
    REQUIRE(same_bits(ab.mu_s, ba.mu_s));
    REQUIRE(same_bits(ab.mu_r, ba.mu_r));
    REQUIRE(same_bits(ab.c_n, ba.c_n));
    REQUIRE(same_bits(ab.c_t, ba.c_t));
    REQUIRE(ab.law == ba.law);
  }
}

TEST_CASE("the normal force is clipped at zero and never attractive", "[unit]") {
  // |F_n| = max(F_cn + F_dn, 0), F_cn = (4/3) Y* sqrt(R*) delta^1.5,
  // F_dn = c_n sqrt(6 m* Y* sqrt(R* delta)) V_n (Zhou et al. 2002; SPEC.md
  // section 1). Where unclipped the law must give this sum; it computes
  // F_cn as (4/3) Y* a delta with a = sqrt(R* delta), a different rounding
  // path, so the comparison allows 8 ulp of the larger term (each side is a
  // handful of correctly rounded operations). Where the dashpot outweighs the
  // spring, the total must be exactly 0 and so must the rolling magnitude.
  ContactSampler sample(5);
  int clipped = 0, pushing = 0;
  for (int k = 0; k < 20000; ++k) {
    const RandomContact c = sample.next();
    const Regime r = regime_of(c);
    const ContactGeometry& g = c.geometry;
    const double scale = r.f_cn + std::fabs(r.f_dn);
    const NormalForce fn = hertz_normal(c.params, g.overlap, dot(g.velocity, g.normal), g.r_eff, g.m_eff);
    INFO("sample " << k << ": F_cn " << r.f_cn << ", F_dn " << r.f_dn);
    REQUIRE(fn.total >= 0.0);
    REQUIRE(std::fabs(fn.elastic - r.f_cn) <= 8 * eps * r.f_cn);
    Vec3 d = c.history;
    const ContactResponse resp = contact_response(c.params, g, c.dt, d);
    REQUIRE(same_bits(resp.normal, fn.total));
    // The force along n (towards the other body) is the tangential part's
    // rounding at most: the law never pulls.
    const Vec3 f_t = resp.force + resp.normal * g.normal;
    REQUIRE(dot(resp.force, g.normal) <= 1e-12 * norm(f_t) + 8 * eps * resp.normal);
    if (r.f_cn + r.f_dn < -8 * eps * scale) {
      ++clipped;
      REQUIRE(fn.total == 0.0);
      REQUIRE(resp.rolling == 0.0);
    } else if (r.f_cn + r.f_dn > 8 * eps * scale) {
      ++pushing;
      REQUIRE(std::fabs(fn.total - (r.f_cn + r.f_dn)) <= 8 * eps * scale);
      REQUIRE(std::fabs(resp.rolling - c.params.mu_r * g.radius * fn.total) <= 2 * eps * resp.rolling);
    }
  }
  CAPTURE(clipped, pushing);
  CHECK(clipped > 1000);
  CHECK(pushing > 1000);

  // One contact walked through the threshold V_n* = -F_cn / (c_n sqrt(6 m* Y* a)):
  // at half of it the dashpot cancels half the spring, beyond it nothing is left.
  const PairParams p = mix(soft_glass, soft_glass, {0.3, 0.01, 0.2, 0.2});
  const double r_eff = 0.001, m_eff = 0.5 * sphere_mass(soft_glass, 0.002), delta = 2e-5;
  const double f_cn = 4.0 / 3.0 * p.y_star * std::sqrt(r_eff) * std::pow(delta, 1.5);
  const double v_star = -f_cn / (p.c_n * std::sqrt(6.0 * m_eff * p.y_star * std::sqrt(r_eff * delta)));
  CHECK(hertz_normal(p, delta, 0.5 * v_star, r_eff, m_eff).total == Approx(0.5 * f_cn).epsilon(1e-13));
  CHECK(hertz_normal(p, delta, 1.000001 * v_star, r_eff, m_eff).total == 0.0);
  CHECK(hertz_normal(p, delta, 10.0 * v_star, r_eff, m_eff).total == 0.0);
  CHECK(hertz_normal(p, delta, 0.999999 * v_star, r_eff, m_eff).total > 0.0);
}

TEST_CASE("the tangential force never exceeds mu_s min(F_cn, F_n) and sliding clamps the history to the slip limit",
          "[unit]") {
  // Coulomb: |F_t| <= mu_s min(F_cn, F_n), F_cn the elastic part and F_n
  // the total (damped, clipped) normal force (docs/physics.md section 4;
  // zero while the total is clipped). The cap rescales by limit / |F|,
  // which can land 2 ulp above the limit.
  // Sliding, |delta_t| >= delta_t,max = mu_s delta_n (2 - nu)/(2 (1 - nu)),
  // must leave |delta_t| = delta_t,max (4 ulp: a rescale by
  // limit / length), along the predicted displacement, and F_t =
  // -mu_s F_cn delta_t_hat. The history always ends in the tangent plane.
  ContactSampler sample(11);
  int sliding = 0, sliding_clipped = 0, sticking = 0;
  for (int k = 0; k < 20000; ++k) {
    const RandomContact c = sample.next();
    const Regime r = regime_of(c);
    Vec3 d = c.history;
    const ContactResponse resp = contact_response(c.params, c.geometry, c.dt, d);
    const Vec3 n = c.geometry.normal;
    const Vec3 f_t = resp.force + resp.normal * n;
    const double total = std::max(r.f_cn + r.f_dn, 0.0);
    const double limit = c.params.mu_s * std::min(r.f_cn, total);
    // F_n = F_cn + F_dn cancels near the clip: its rounding is relative to
    // F_cn + |F_dn|, not to F_n.
    const double slack = 8 * eps * c.params.mu_s * (r.f_cn + std::fabs(r.f_dn));
    INFO("sample " << k << ": |F_t| " << norm(f_t) << ", mu_s min(F_cn, F_n) " << limit);
    REQUIRE(norm(f_t) <= limit * (1.0 + 4 * eps) + slack + 4 * eps * resp.normal);
    REQUIRE(std::fabs(dot(d, n)) <= 1e-12 * norm(d) + 1e-300);
    if (!(c.params.mu_s > 0.0)) {
      REQUIRE(same_bits(d, Vec3{0.0, 0.0, 0.0}));
      continue;
    }
    // Skip the few samples within 1e-9 of the slip threshold, where the
    // independent rounding of predicted_length may decide differently.
    if (std::fabs(r.predicted_length - r.slip_limit) < 1e-9 * r.slip_limit) continue;
    if (r.sliding()) {
      ++sliding;
      if (r.clipped()) ++sliding_clipped;
      REQUIRE(std::fabs(norm(d) - r.slip_limit) <= 4 * eps * r.slip_limit);
      const Vec3 coulomb = (-limit / norm(d)) * d;
      REQUIRE(norm(f_t - coulomb) <= 1e-12 * limit + slack + 8 * eps * resp.normal);
    } else {
      ++sticking;
      REQUIRE(norm(d) < r.slip_limit);
    }
  }
  CAPTURE(sliding, sliding_clipped, sticking);
  CHECK(sliding > 1000);
  CHECK(sliding_clipped > 100);
  CHECK(sticking > 1000);

  // Sustained sliding: a contact dragged at constant V_t for 1000 steps keeps
  // |delta_t| at delta_t,max and |F_t| at mu_s F_cn in every step.
  const PairParams p = mix(soft_glass, soft_glass, {0.3, 0.01, 0.1, 0.1});
  ContactGeometry g{{0, 0, -1}, 2e-5, {0.05, 0.02, 0.0}, 0.002, sphere_mass(soft_glass, 0.002), 0.002, 0.002};
  const double slip_limit = p.mu_s * g.overlap * p.slip_factor;
  const double limit = p.mu_s * 4.0 / 3.0 * p.y_star * std::sqrt(g.r_eff) * std::pow(g.overlap, 1.5);
  Vec3 d{0.0, 0.0, 0.0};
  int steps_sliding = 0;
  for (int s = 0; s < 1000; ++s) {
    const ContactResponse resp = contact_response(p, g, 1e-5, d);
    const double f_t = norm(resp.force + resp.normal * g.normal);
    REQUIRE(norm(d) <= slip_limit * (1.0 + 4 * eps));
    REQUIRE(f_t <= limit * (1.0 + 4 * eps));
    if (norm(d) >= slip_limit * (1.0 - 4 * eps)) {
      ++steps_sliding;
      REQUIRE(f_t == Approx(limit).epsilon(1e-14));
    }
  }
  // |V_t| dt = 5.4e-7 m per step against delta_t,max = 7.3e-6 m: sticking
  // for the first 13 steps, sliding after.
  CHECK(steps_sliding >= 1000 - static_cast<int>(std::ceil(slip_limit / (norm(g.velocity) * 1e-5))));
}

TEST_CASE("rolling resistance stops a spin exactly and never reverses any component of it", "[unit]") {
  // docs/physics.md section 5: |w| is reduced by dt T / I along w_hat and
  // never below 0; a reduction of at least |w| gives exactly w = 0.
  std::mt19937_64 rng(3);
  std::normal_distribution<double> gauss(0.0, 10.0);
  std::uniform_real_distribution<double> share(0.0, 2.0);
  int stopped = 0, slowed = 0;
  for (int k = 0; k < 20000; ++k) {
    const Vec3 w{gauss(rng), gauss(rng), gauss(rng)};
    const double inv_inertia = 1.0 / (0.4 * 8.4e-5 * 4e-6), dt = 1e-5;  // 4 mm bead, I = 2/5 m R^2
    const double reduction = share(rng) * norm(w);                      // dt T / I
    const double torque = reduction / (dt * inv_inertia);
    const Vec3 out = apply_rolling_resistance(w, torque, inv_inertia, dt);
    const double applied = dt * torque * inv_inertia;  // the law's own rounding of the reduction
    INFO("sample " << k << ": |w| " << norm(w) << ", reduction " << applied);
    for (const auto& [before, after] : {std::pair{w.x, out.x}, std::pair{w.y, out.y}, std::pair{w.z, out.z}}) {
      REQUIRE(before * after >= 0.0);
      REQUIRE(std::fabs(after) <= std::fabs(before));
    }
    if (applied >= norm(w)) {
      ++stopped;
      REQUIRE(same_bits(out, Vec3{0.0, 0.0, 0.0}));
    } else {
      ++slowed;
      // |w'| = |w| - reduction; the rescale (|w| - r)/|w| times w rounds
      // each component once more (4 ulp of |w|).
      REQUIRE(std::fabs(norm(out) - (norm(w) - applied)) <= 4 * eps * norm(w));
    }
  }
  CAPTURE(stopped, slowed);
  CHECK(stopped > 5000);
  CHECK(slowed > 5000);

  // A constant torque applied step after step: the spin falls linearly and
  // is exactly 0 from step ceil(|w0| / (dt T / I)) on.
  const Vec3 w0{3.0, -4.0, 12.0};  // |w0| = 13 rad/s
  const double per_step = 0.7;     // dt T / I, rad/s
  Vec3 w = w0;
  int zero_from = -1;
  for (int s = 1; s <= 40; ++s) {
    w = apply_rolling_resistance(w, per_step, 1.0, 1.0);
    if (zero_from < 0 && same_bits(w, Vec3{0.0, 0.0, 0.0})) zero_from = s;
    if (zero_from > 0) REQUIRE(same_bits(w, Vec3{0.0, 0.0, 0.0}));
    else REQUIRE(norm(w) == Approx(13.0 - 0.7 * s).epsilon(1e-12));
  }
  CHECK(zero_from == static_cast<int>(std::ceil(13.0 / 0.7)));  // 19
}

namespace {

// A sphere of mass m pressed on a plane of its own material at a fixed
// overlap, free to move along x only, started at x = 0, no damping,
// integrated as the engine does (tangential_oscillation, contact_samples.hpp).
double tangential_period(const Material& mat, double radius, double overlap, double amplitude_share,
                         double* k_t_law, double* k_n_law) {
  const PairParams p = mix(mat, mat, {0.3, 0.0, 0.0, 0.0});
  const double m = sphere_mass(mat, radius);
  // Plane: R* = R, m* = m (docs/physics.md section 7).
  const double f_cn = 4.0 / 3.0 * p.y_star * std::sqrt(radius) * std::pow(overlap, 1.5);
  const double slip_limit = p.mu_s * overlap * p.slip_factor;
  // Small-displacement stiffnesses: k_t = dF_ct/d delta_t at 0 =
  // 1.5 mu_s F_cn / delta_t,max (from 1 - (1 - xi)^1.5 ~ 1.5 xi);
  // k_n = dF_cn/d delta_n = 2 Y* sqrt(R* delta_n) = 1.5 F_cn / delta_n.
  *k_t_law = 1.5 * p.mu_s * f_cn / slip_limit;
  *k_n_law = 1.5 * f_cn / overlap;
  const double omega = std::sqrt(*k_t_law / m);
  const double h = 2.0 * M_PI / omega / 4000.0;
  ContactGeometry g{{0, 0, -1}, overlap, {0, 0, 0}, radius, m, radius - overlap, radius};
  const TangentialOscillation o = tangential_oscillation(p, g, h, amplitude_share * slip_limit * omega);
  REQUIRE(o.crossings >= 7);
  return o.period;
}

}  // namespace

TEST_CASE("small tangential oscillations of a pressed sphere have the Mindlin stiffness 2(1-nu)/(2-nu) k_n",
          "[unit]") {
  // Mindlin (1949): the initial tangential stiffness of a Hertz contact is
  // k_t = 8 G* a with 1/G* = 2 (2 - nu)(1 + nu)/E per side, against
  // k_n = 2 Y* a, so k_t / k_n = 2 (1 - nu)/(2 - nu) for equal materials.
  // The law's F_ct gives it through delta_t,max (SPEC.md section 1). The
  // undamped spring-mass period is T = 2 pi sqrt(m / k_t).
  //
  // Tolerances: the amplitude A is 1e-4 delta_t,max, and the softening
  // F_ct = k_t x (1 - |x| / (4 delta_t,max) + ...) lengthens T by a relative
  // (4 / (3 pi)) (A / (4 delta_t,max)) = 1.06e-5 (first-order averaging of
  // the |x| x term); Verlet's phase error is (omega h)^2 / 24 = 1e-7 at 4000
  // steps a period. Measured 2026-12-12: T 1.05e-5 long for nu = 0.3 and
  // 0.2, so k_t / k_n 2.1e-5 low (k ~ 1/T^2). Tolerances 2e-5 on T and
  // 4e-5 on the ratio. An inverted slip_factor would be 20 % off.
  for (const Material& mat : {soft_glass, stiff_glass}) {
    const double nu = mat.poisson_ratio, radius = 0.005;
    double k_t = 0.0, k_n = 0.0;
    const double period = tangential_period(mat, radius, 0.01 * radius, 1e-4, &k_t, &k_n);
    const double m = sphere_mass(mat, radius);
    const double measured_k_t = m * std::pow(2.0 * M_PI / period, 2);
    const double mindlin_ratio = 2.0 * (1.0 - nu) / (2.0 - nu);
    CAPTURE(nu, period, measured_k_t, k_t, k_n, measured_k_t / k_n, mindlin_ratio);
    CHECK(period == Approx(2.0 * M_PI * std::sqrt(m / k_t)).epsilon(2e-5));
    CHECK(measured_k_t / k_n == Approx(mindlin_ratio).epsilon(4e-5));
  }
}

namespace {

// Head-on impact of two equal spheres on the normal law alone (the overlap x
// obeys m* x'' = -|F_n|(x, x')), integrated with the kick-drift-kick scheme
// of the engine at `steps` steps per Hertz contact time. Returns the
// separation speed over the approach speed.
double impact_restitution(double c_n, int steps) {
  const Material mat = soft_glass;
  const double radius = 0.002, v0 = 0.5;
  const PairParams p = mix(mat, mat, {0.3, 0.0, c_n, c_n});
  const double r_eff = 0.5 * radius, m_eff = 0.5 * sphere_mass(mat, radius);
  // Johnson (1985) eq. 11.24: t_c = 2.868 (m*^2 / (R* Y*^2 v0))^(1/5).
  const double t_c = 2.868 * std::pow(m_eff * m_eff / (r_eff * p.y_star * p.y_star * v0), 0.2);
  const double h = t_c / steps;
  double x = 0.0, v = v0, a = 0.0;  // x: overlap, v = dx/dt: approach speed
  for (int s = 0; s < 4 * steps; ++s) {
    v += 0.5 * h * a;
    x += h * v;
    a = x > 0.0 ? -hertz_normal(p, x, v, r_eff, m_eff).total / m_eff : 0.0;
    v += 0.5 * h * a;
    if (x <= 0.0 && v < 0.0) return -v / v0;
  }
  FAIL("the spheres did not separate");
  return 0.0;
}

}  // namespace

TEST_CASE("for weak damping 1 - e is proportional to c_n with the energy-balance slope", "[unit]") {
  // First order in c_n (energy balance on the elastic Hertz trajectory,
  // dimensionless form of docs/physics.md section 3, beta = sqrt(4.5) c_n):
  //   1 - e = Delta E / E0 = 2 beta int_0^s_max s^(1/4) sqrt(1 - 0.8 s^2.5) ds
  //         = 2 beta (5/4)^(1/2) (2/5) B(1/2, 3/2)       (u = (s/s_max)^2.5)
  //         = (2 pi / 5) sqrt(45 / 8) c_n = 2.98038 c_n
  // with B(1/2, 3/2) = pi/2 (Abramowitz & Stegun 6.2.2). Measured 1 - e is
  // taken relative to the integrator's elastic e (c_n = 0), which removes
  // its own O(h^2) energy error. The O(c_n^2) term is removed by the
  // two-point (Richardson) slope 2 s(c) - s(2c), s = (1 - e)/c_n.
  const double alpha = 2.0 * M_PI / 5.0 * std::sqrt(45.0 / 8.0);
  const int steps = 20000;
  const double e_elastic = impact_restitution(0.0, steps);
  const double c1 = 1e-3, c2 = 2e-3;
  const double loss1 = 1.0 - impact_restitution(c1, steps) / e_elastic;
  const double loss2 = 1.0 - impact_restitution(c2, steps) / e_elastic;
  const double slope = 2.0 * loss1 / c1 - loss2 / c2;
  CAPTURE(e_elastic, loss1, loss2, loss2 / loss1, slope, alpha);
  // The integrator's elastic e: Verlet at 20000 steps a contact loses
  // almost nothing (measured 1 - e_elastic, see CAPTURE).
  CHECK(std::fabs(1.0 - e_elastic) < 1e-6);
  // Proportional: doubling c_n doubles 1 - e up to the O(c_n) relative
  // second-order term, about 2e-3 at these c_n (from e = 0.9 at
  // c_n = 0.0361: (0.1 - alpha 0.0361)/(alpha 0.0361) = -7 %, i.e. about
  // -2 c_n). Measured 2026-12-12: ratio 1.99583 (-2.1e-3), so 3e-3.
  CHECK(loss2 / loss1 == Approx(2.0).epsilon(3e-3));
  // The extrapolated slope is left with O(c_n^2) ~ 1e-5 and the
  // integrator's dissipation error. Measured 2026-12-12: 2.98034 against
  // 2.98038 (-1.2e-5), so 5e-5. A dashpot off by a factor sqrt(2) (the
  // ^0.5 SPEC.md warns about) or a wrong power of delta would be far out.
  CHECK(slope == Approx(alpha).epsilon(5e-5));
}

namespace {
// Stored energy of the tangential spring at displacement length l and
// overlap delta, written out from the law's formula (docs/physics.md
// section 4): E = integral_0^l mu_s F_cn g(s / delta_t,max) ds with
// g(xi) = 1 - (1 - xi)^1.5, i.e. mu_s F_cn delta_t,max (xi - (2/5)(1 - (1 - xi)^2.5)),
// integrated here numerically (Simpson) so that the closed form is checked too.
double spring_energy(const PairParams& p, double r_eff, double delta, double l) {
  const double f_cn = 4.0 / 3.0 * p.y_star * std::sqrt(r_eff) * std::pow(delta, 1.5);
  const double limit = p.mu_s * delta * p.slip_factor;
  const int n = 2000;
  double sum = 0;
  for (int k = 0; k <= n; ++k) {
    const double s = l * k / n;
    const double xi = std::min(s / limit, 1.0);
    const double w = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
    sum += w * p.mu_s * f_cn * (1.0 - std::pow(1.0 - xi, 1.5));
  }
  return sum * l / (3.0 * n);
}
}  // namespace

TEST_CASE("the history rescale on loading never raises the stored energy and keeps a sticking force", "[unit]") {
  // docs/physics.md section 4, passivity: when the overlap grows from
  // delta_0 to delta_1 the displacement is scaled by sqrt(delta_0/delta_1),
  // which keeps k_t |delta_t| (k_t ~ a ~ sqrt(delta_n), Thornton & Yin 1991);
  // when it shrinks the displacement is kept. Either way the stored energy
  // cannot rise. Without the rescale it does rise on loading (checked, so
  // that this test can fail).
  const Material glass{2500.0, 2.16e6, 0.30};
  const PairParams p = mix(glass, glass, Interaction{0.4, 0.0, 0.0, 0.0});
  const double r_eff = 0.001;
  int raised_without = 0;
  for (double delta_0 : {1e-6, 2e-5}) {
    for (double ratio : {0.5, 0.9, 0.999, 1.0 + 1e-6, 1.001, 1.1, 2.0, 10.0}) {
      for (double xi : {1e-6, 0.01, 0.3, 0.7, 0.9, 0.99, 0.999, 1.0}) {
        const double delta_1 = delta_0 * ratio;
        const double l0 = xi * p.mu_s * delta_0 * p.slip_factor;
        Vec3 d{l0, 0, 0};
        rescale_history_for_loading(delta_1, delta_0, d);
        CAPTURE(delta_0, ratio, xi);
        REQUIRE(d.y == 0.0);
        REQUIRE(d.z == 0.0);
        REQUIRE(d.x > 0.0);
        const double limit_1 = p.mu_s * delta_1 * p.slip_factor;
        const double e_before = spring_energy(p, r_eff, delta_0, l0);
        const double e_after = spring_energy(p, r_eff, delta_1, std::min(d.x, limit_1));
        CHECK(e_after <= e_before * (1 + 1e-9));
        if (spring_energy(p, r_eff, delta_1, std::min(l0, limit_1)) > e_before * (1 + 1e-9)) ++raised_without;
        if (ratio < 1.0) {
          CHECK(d.x == l0);  // unloading: kept
        } else if (xi <= 0.01) {
          // Sticking: F_cn g(xi) is kept to O(xi).
          const double f_0 = std::pow(delta_0, 1.5) * (1 - std::pow(1 - xi, 1.5));
          const double f_1 = std::pow(delta_1, 1.5) * (1 - std::pow(1 - d.x / limit_1, 1.5));
          CHECK(f_1 == Approx(f_0).epsilon(xi));
        }
      }
    }
  }
  CHECK(raised_without > 10);
  // No history, or a first touch: nothing to do.
  Vec3 zero{0, 0, 0};
  rescale_history_for_loading(2e-5, 1e-5, zero);
  CHECK(exactly_equal(zero, Vec3{0, 0, 0}));
  Vec3 first{1e-9, 0, 0};
  rescale_history_for_loading(2e-5, -1e-6, first);
  CHECK(first.x == 1e-9);
}

TEST_CASE("the slip factor is Y*/(4 G*) of the exact mixed moduli, rigid walls included", "[unit]") {
  const Interaction in{0.5, 0.0, 0.0, 0.0};
  // One material: SPEC.md section 1's (2 - nu) / (2 (1 - nu)).
  for (double nu : {0.0, 0.2, 0.33, 0.45}) {
    const Material m{2700.0, 70e9, nu};
    CHECK(mix(m, m, in).slip_factor == Approx((2 - nu) / (2 * (1 - nu))).epsilon(1e-14));
  }
  // A rigid wall: the particle's own ratio, whatever the wall says.
  const Material aluminium{2700.0, 70e9, 0.33};
  Material wall{0.0, 0.0, 0.0};
  wall.rigid = true;
  const PairParams pw = mix(aluminium, wall, in);
  CHECK(pw.slip_factor == Approx((2 - 0.33) / (2 * (1 - 0.33))).epsilon(1e-14));
  CHECK(pw.y_star == Approx(70e9 / (1 - 0.33 * 0.33)).epsilon(1e-14));
  // A very stiff wall with nu = 0 gives the rigid result (the mean-nu form
  // of the old mix gave 1.099 here, a spring 13 % too stiff).
  const Material stiff{1.0, 1e30, 0.0};
  CHECK(mix(aluminium, stiff, in).slip_factor == Approx(pw.slip_factor).epsilon(1e-12));
  // Two different materials: 1/G* = sum (2 - nu_i) / G_i, G = Y / (2 (1 + nu)).
  const Material steel{7850.0, 210e9, 0.29}, nylon{1140.0, 2.5e9, 0.40};
  const double gs = 210e9 / (2 * 1.29), gn = 2.5e9 / (2 * 1.40);
  const double g_star = 1.0 / ((2 - 0.29) / gs + (2 - 0.40) / gn);
  const double y_star = 1.0 / ((1 - 0.29 * 0.29) / 210e9 + (1 - 0.40 * 0.40) / 2.5e9);
  CHECK(mix(steel, nylon, in).slip_factor == Approx(y_star / (4 * g_star)).epsilon(1e-13));
  CHECK(mix(steel, nylon, in).slip_factor == mix(nylon, steel, in).slip_factor);
}
