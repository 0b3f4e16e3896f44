// laws/tangential_force: simplified Mindlin-Deresiewicz spring with slip
// limit and dashpot (SPEC.md section 1; Zhou et al. 2002 / Di Renzo &
// Di Maio 2004):
//   delta_t,max = mu_s delta_n (2 - nu) / (2 (1 - nu))
//   xi   = min(|delta_t|, delta_t,max) / delta_t,max
//   F_ct = -mu_s |F_cn| (1 - (1 - xi)^1.5) delta_t_hat
//   F_dt = -c_t (6 m* mu_s |F_cn| sqrt(1 - xi) / delta_t,max)^0.5 V_t
// delta_t is the contact's history: kept in the current tangent plane
// (rotated, magnitude preserved, when the normal turns) and clamped to
// delta_t,max while sliding, where |F_t| = mu_s |F_cn| and the dashpot is off.
// The sum spring + dashpot is also capped at mu_s min(|F_cn|, |F_n|), the
// smaller of the elastic and the total (damped, clipped) normal force, so
// that |F_t| <= mu_s |F_n| holds for the force the contact really carries
// (Coulomb), also while the dashpot pulls the total below the elastic part.
//
// Passivity. The law is a function of the total displacement delta_t and of
// the current overlap; its stored energy at fixed delta_t grows with the
// overlap (k_t ~ sqrt(delta_n)), so an impact with a small spin would gain
// energy during loading. Following the loading/unloading rule of Thornton &
// Yin (1991, Powder Technol. 65, 153-166) and Thornton, Cummins & Cleary
// (2011, Powder Technol. 210, 189-197) for Mindlin-Deresiewicz contacts
// under a varying normal force: when the overlap grows, the history is
// scaled by sqrt(delta_0 / delta_n) so that k_t |delta_t|, the force of a
// sticking contact, is what it was at the old overlap (the incremental
// form: the new stiffness acts only on new displacement); when it shrinks,
// the displacement is kept and the force falls with the stiffness. In both
// cases the stored energy
// E = mu_s F_cn delta_t,max (xi - (2/5)(1 - (1 - xi)^2.5)) can only fall.
//
// Every operation is odd in (n, V_t, delta_t): evaluating the pair from the
// other side gives exactly the negated force and history, which the full
// (deterministic) neighbour list relies on.
#pragma once
#include <cmath>

#include "core/host_device.hpp"
#include "core/vec3.hpp"
#include "laws/pair_params.hpp"

namespace tumble::laws {

// Rotates the stored displacement into the plane normal to n, keeping its length.
template <class R>
TUMBLE_HD Vec3T<R> project_history(Vec3T<R> delta_t, Vec3T<R> n) {
  const R before = norm2(delta_t);
  Vec3T<R> in_plane = delta_t - dot(delta_t, n) * n;
  const R after = norm2(in_plane);
  if (after > R(0)) in_plane = std::sqrt(before / after) * in_plane;
  return in_plane;
}

// Before the displacement increment of a step: the history rescaled for
// the change of overlap from `overlap_before` (the previous step's) to
// `overlap` (see Passivity above). Mindlin's tangential stiffness is
// k_t = 8 G* a with a = sqrt(R* delta_n); scaling delta_t by
// sqrt(delta_0 / delta_n) keeps k_t |delta_t|, the force of a sticking
// contact (exactly for small xi; near full slip the force may rise by up to
// the concavity of g, the stored energy never: checked for every xi and
// overlap ratio in tests/unit/contact_law_test). One square root: an exact
// inversion of g(xi) cost a cube root and doubled the pair time.
template <class R>
TUMBLE_HD void rescale_history_for_loading(scalar_t<R> overlap, scalar_t<R> overlap_before, Vec3T<R>& delta_t) {
  if (!(overlap_before > R(0)) || !(overlap > overlap_before)) return;
  delta_t = std::sqrt(overlap_before / overlap) * delta_t;
}

// Updates delta_t (already projected and rescaled) by V_t dt and returns the
// tangential force on the particle whose relative contact-point velocity is
// v_t. f_cn: the elastic normal force; f_n: the total (damped, clipped) one.
template <class R>
TUMBLE_HD Vec3T<R> mindlin_tangential(const PairParams& p, R f_cn, scalar_t<R> f_n, scalar_t<R> overlap,
                                      scalar_t<R> m_eff, Vec3T<R> v_t, scalar_t<R> dt, Vec3T<R>& delta_t) {
  delta_t += dt * v_t;
  const R mu_s = static_cast<R>(p.mu_s);
  const R slip_limit = mu_s * overlap * static_cast<R>(p.slip_factor);
  const R friction_limit = mu_s * f_cn;
  if (!(slip_limit > R(0)) || !(friction_limit > R(0))) {
    delta_t = Vec3T<R>{0, 0, 0};
    return Vec3T<R>{0, 0, 0};
  }
  const R cap = mu_s * (f_n < f_cn ? f_n : f_cn);  // Coulomb on the force carried
  const R length = norm(delta_t);
  Vec3T<R> force{0, 0, 0};
  if (length >= slip_limit) {
    // Sliding: clamp the history to the slip limit, pure Coulomb force.
    delta_t = (slip_limit / length) * delta_t;
    force = (-friction_limit / slip_limit) * delta_t;
  } else {
    const R rest = R(1) - length / slip_limit;  // 1 - xi
    if (length > R(0)) force = (-friction_limit * (R(1) - rest * std::sqrt(rest)) / length) * delta_t;
    const R c = static_cast<R>(p.c_t) * std::sqrt(R(6) * m_eff * friction_limit * std::sqrt(rest) / slip_limit);
    force -= c * v_t;
  }
  const R magnitude2 = norm2(force);
  if (magnitude2 > cap * cap) force = (cap > R(0) ? cap / std::sqrt(magnitude2) : R(0)) * force;
  return force;
}

}  // namespace tumble::laws
