// The contact law in float against the law in double (src/laws/, plain
// numbers): a mixed-precision build runs the law in float on a geometry
// computed in double and rounded once (LawReal, core/precision.hpp;
// docs/physics.md section 9), so the float law must follow the double one
// to float's precision over every regime the samples cover (clipped,
// sticking, capped, sliding, no stiffness) and for every law. Runs in every
// build: the float instantiation exists in all of them.
//
// The bound is relative to the contact's force scale S = (1 + mu_s) F_s,
// F_s the unclipped |F_cn| + |F_dn| (the linear law: k_n delta + its
// dashpot): a clipped or capped force is a difference of parts of that
// size, so its error is a rounding of S, not of the small result.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "contact_samples.hpp"
#include "laws/hertz_mindlin.hpp"
#include "laws/linear_spring_dashpot.hpp"

using namespace tumble;
using namespace tumble::laws;
using tumble::test::ContactSampler;
using tumble::test::RandomContact;

namespace {

// The force scale S of a sample (see above), in double.
double force_scale(const RandomContact& c) {
  const ContactGeometry& g = c.geometry;
  const double approach = norm(g.velocity);
  const double f_s = c.params.law == ContactLaw::linear_spring_dashpot
                         ? linear_normal(c.params, g.overlap, approach, g.m_eff).total
                         : hertz_normal(c.params, g.overlap, approach, g.r_eff, g.m_eff).total;
  return (1.0 + c.params.mu_s) * f_s;
}

// mu_s S / k_t: a sliding history's length at the force scale S, for the
// laws whose slip limit is a force (the study's law limits the
// displacement itself, mu_s delta_n slip_factor, set by the geometry: 0).
double sliding_length(const RandomContact& c, double s) {
  const ContactGeometry& g = c.geometry;
  double k_t = 0.0;
  if (c.params.law == ContactLaw::hertz_mindlin_no_slip) k_t = no_slip_stiffness(c.params, g.overlap, g.r_eff);
  if (c.params.law == ContactLaw::linear_spring_dashpot) k_t = c.params.k_t;
  return k_t > 0.0 ? c.params.mu_s * s / k_t : 0.0;
}

}  // namespace

TEST_CASE("the contact law in float follows the law in double to float's precision", "[unit]") {
  const double eps_f = std::numeric_limits<float>::epsilon();
  for (const ContactLaw law :
       {ContactLaw::zhou2002, ContactLaw::hertz_mindlin_no_slip, ContactLaw::linear_spring_dashpot}) {
    ContactSampler sample(20261224u + static_cast<unsigned>(law), law);
    for (int k = 0; k < 20000; ++k) {
      const RandomContact c = sample.next();
      Vec3 d_double = c.history;
      Vec3T<float> d_float = vec_cast<float>(c.history);
      const ContactResponse a = contact_response(c.params, c.geometry, c.dt, d_double);
      const ContactResponseT<float> b =
          contact_response(c.params, in_precision<float>(c.geometry), static_cast<float>(c.dt), d_float);
      // The projection of the history into the tangent plane amplifies a
      // rounding by kappa = |delta_t| / |its in-plane part| (the samples'
      // histories point anywhere; in a run the history is already in the
      // plane and the normal turns a little a step, kappa ~ 1).
      const Vec3 n = c.geometry.normal;
      const double in_plane = norm(c.history - dot(c.history, n) * n);
      const double kappa = in_plane > 0.0 ? norm(c.history) / in_plane : 1.0;
      // 64 roundings: over 500 000 contacts of each law (five other seeds,
      // 2026-12-24) the worst force error was 15, 19 and 9.5 roundings of
      // S (1 + kappa) for the three laws, the history's below 1.
      const double bound = 64.0 * eps_f * (1.0 + kappa);
      const double s = force_scale(c);
      INFO("law " << static_cast<int>(law) << ", sample " << k << ", force scale " << s << ", kappa " << kappa);
      REQUIRE(std::isfinite(norm(vec_cast<double>(b.force))));
      CHECK(norm(vec_cast<double>(b.force) - a.force) <= bound * s + 1e-37);
      CHECK(norm(vec_cast<double>(b.torque) - a.torque) <= bound * s * c.geometry.lever + 1e-37);
      CHECK(std::abs(double(b.normal) - a.normal) <= bound * s + 1e-37);
      CHECK(std::abs(double(b.rolling) - a.rolling) <= bound * s * c.params.mu_r * c.geometry.radius + 1e-37);
      // The history against its scale: its length before and after the step,
      // the increment V dt, and where a sliding contact's history is set by
      // the normal force (the no-slip and linear laws clamp it to
      // mu_s |F_n| / k_t), that length at the force scale S.
      const double h = norm(c.history) + norm(d_double) + c.dt * norm(c.geometry.velocity) + sliding_length(c, s);
      CHECK(norm(vec_cast<double>(d_float) - d_double) <= bound * h + 1e-40);
    }
  }
}
