// Random contacts for the plain-number tests of the contact laws
// (contact_law_test.cpp, law_choice_test.cpp): geometry, history and
// constants spread over decades, and exact comparisons of results.
#pragma once
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "laws/hertz_mindlin.hpp"
#include "laws/pair_params.hpp"

namespace tumble::test {

using namespace tumble::laws;

inline const double eps = std::numeric_limits<double>::epsilon();

// SPEC.md section 3 beads (Y = 2.16 MPa, nu = 0.3) and the SPEC.md section 1
// check glass (48 GPa, nu = 0.2).
inline const Material soft_glass{2500.0, 2.16e6, 0.30};
inline const Material stiff_glass{2800.0, 48e9, 0.20};

inline double sphere_mass(const Material& m, double r) { return m.density * 4.0 / 3.0 * M_PI * r * r * r; }

// One random contact: geometry, history and constants spread over decades so
// that the sample holds clipped, sticking, capped and sliding contacts.
struct RandomContact {
  PairParams params;
  ContactGeometry geometry;
  Vec3 history;
  double dt;
};

class ContactSampler {
 public:
  explicit ContactSampler(unsigned seed, ContactLaw law = ContactLaw::zhou2002) : rng_(seed), law_(law) {}

  RandomContact next() {
    RandomContact c;
    const Material a{2500.0, decade(1e6, 1e11), uniform(0.0, 0.45)};
    const Material b{2500.0, decade(1e6, 1e11), uniform(0.0, 0.45)};
    const double mu_s = pick() < 0.05 ? 0.0 : uniform(0.05, 1.0);  // mu_s = 0: the no-stiffness branch
    Interaction in{mu_s, uniform(0.0, 0.05), decade(1e-4, 1.0), decade(1e-4, 1.0), law_};
    if (law_ == ContactLaw::linear_spring_dashpot) {
      in.k_n = decade(1e1, 1e8);  // N/m
      in.k_t = in.k_n * uniform(0.0, 1.0);
    }
    c.params = mix(a, b, in);
    const double r_i = decade(1e-4, 1e-1), r_j = decade(1e-4, 1e-1);
    ContactGeometry& g = c.geometry;
    g.normal = unit();
    g.overlap = r_i * decade(1e-7, 1e-1);
    g.r_eff = r_i * r_j / (r_i + r_j);
    g.m_eff = 1.0 / (1.0 / sphere_mass(a, r_i) + 1.0 / sphere_mass(b, r_j));
    g.lever = r_i - 0.5 * g.overlap;
    g.radius = r_i;
    const double speed = decade(1e-6, 10.0);
    g.velocity = speed * unit();
    c.dt = decade(1e-7, 1e-4);
    const double slip_limit = c.params.mu_s * g.overlap * c.params.slip_factor;
    const double size = slip_limit > 0.0 ? slip_limit * uniform(0.0, 2.0) : g.overlap * uniform(0.0, 0.1);
    c.history = pick() < 0.1 ? Vec3{0.0, 0.0, 0.0} : size * unit();
    return c;
  }

 private:
  std::mt19937_64 rng_;
  ContactLaw law_;
  double pick() { return std::uniform_real_distribution<double>(0.0, 1.0)(rng_); }
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  double decade(double lo, double hi) { return std::exp(uniform(std::log(lo), std::log(hi))); }
  Vec3 unit() {
    std::normal_distribution<double> gauss;
    for (;;) {
      const Vec3 v{gauss(rng_), gauss(rng_), gauss(rng_)};
      const double l = norm(v);
      if (l > 1e-3) return (1.0 / l) * v;
    }
  }
};

inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
inline bool same_bits(Vec3 a, Vec3 b) { return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z); }
// Exact IEEE equality per component (so +0 == -0: a history reset to zero
// is the same contact state whatever the sign of its zeros).
inline bool exactly_equal(Vec3 a, Vec3 b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

// Undamped tangential oscillation of a sphere (mass g.m_eff, not rotating)
// pressed on a plane with the geometry g, started at the rest position with
// speed v0 along x: 8 periods of 4000 kick-drift-kick steps of h, as the
// engine integrates (the law sees the half-step velocity). Returns the mean
// period from upward zero crossings of x (linear interpolation: at a
// crossing of a sine the curvature is zero, so the error is third order in
// the step) and how many crossings there were.
struct TangentialOscillation {
  double period;
  int crossings;
};
inline TangentialOscillation tangential_oscillation(const PairParams& p, ContactGeometry g, double h, double v0) {
  const double m = g.m_eff;
  double x = 0.0, v = v0, f = 0.0;
  Vec3 d{0.0, 0.0, 0.0};
  double first = -1.0, last = -1.0;
  int crossings = 0;
  for (int s = 0; s < 4000 * 8 + 10; ++s) {
    v += 0.5 * h * f / m;
    const double x_old = x;
    x += h * v;
    g.velocity = {v, 0.0, 0.0};
    f = contact_response(p, g, h, d).force.x;
    v += 0.5 * h * f / m;
    if (x_old < 0.0 && x >= 0.0) {
      const double t = (s + x_old / (x_old - x)) * h;
      if (first < 0.0) first = t;
      last = t;
      ++crossings;
    }
  }
  return {crossings > 1 ? (last - first) / (crossings - 1) : 0.0, crossings};
}

}  // namespace tumble::test
