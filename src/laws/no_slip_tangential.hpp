// laws/no_slip_tangential: the tangential part of Hertz-Mindlin "no slip",
// the law of the common commercial and open DEM codes (the EDEM Theory
// Reference Guide's Hertz-Mindlin (no slip) model; LIGGGHTS' hertz/history
// with tangential_damping on), after Mindlin (1949): Mindlin's initial
// tangential stiffness held at every displacement, with no softening as the
// contact starts to slip, and Coulomb's limit on the total normal force:
//   k_t  = 8 G* a,  a = sqrt(R* delta_n),  1/G* = (2 - nu_i)/G_i + (2 - nu_j)/G_j
//   F_ct = -k_t delta_t
//   F_dt = -2 c_t sqrt(m* k_t) V_t
//   |F_t| <= mu_s |F_n|   (sliding: delta_t = mu_s |F_n| / k_t, dashpot off)
// k_t equals the initial slope of the study's law (tangential_force.hpp:
// (3/2) mu_s F_cn / delta_t,max = 8 G* a), and so does the dashpot at zero
// slip (c_t (6 m* mu_s F_cn / delta_t,max)^0.5 = 2 c_t sqrt(m* k_t)): the
// two laws agree for a sticking contact at small displacement and part as
// it approaches sliding, where the study's spring softens to zero stiffness
// and this one stays stiff. The EDEM guide's damping,
// 2 sqrt(5/6) beta sqrt(S_t m*) with beta = ln e / sqrt(ln^2 e + pi^2), is
// this form with c_t = sqrt(5/6) |beta|, which is (sqrt 3 / 2) c_n for the
// normal dashpot's Tsuji-type approximation c_n = sqrt(10/9) |beta|.
//
// The history is the same as the study's law's: kept in the tangent plane,
// rescaled by sqrt(delta_0 / delta_n) when the overlap grows (the force of
// a sticking contact, k_t |delta_t|, is then exactly what it was, and the
// stored energy (1/2) k_t |delta_t|^2 can only fall: tangential_force.hpp,
// Passivity), clamped to the Coulomb limit while sliding. Every operation is
// odd in (n, V_t, delta_t), as the full neighbour list needs.
#pragma once
#include <cmath>

#include "core/host_device.hpp"
#include "core/vec3.hpp"
#include "laws/pair_params.hpp"

namespace tumble::laws {

// Mindlin's tangential stiffness 8 G* a. The pair stores Y* and
// Y* / (4 G*) (pair_params.hpp), so 8 G* = 2 Y* / slip_factor.
template <class R>
TUMBLE_HD R no_slip_stiffness(const PairParams& p, R overlap, scalar_t<R> r_eff) {
  if (!(p.slip_factor > 0.0) || !(overlap > R(0))) return R(0);
  return static_cast<R>(2.0 * p.y_star / p.slip_factor) * std::sqrt(r_eff * overlap);
}

// A linear tangential spring k_t and dashpot 2 c_t sqrt(m* k_t) capped by
// Coulomb at mu_s f_n, shared by the no-slip law and the linear law
// (linear_spring_dashpot.hpp): updates delta_t (already projected, and
// rescaled where k_t depends on the overlap) by V_t dt and returns the
// tangential force on the particle whose relative contact-point velocity is
// v_t; f_n is the total (damped, clipped) normal force.
template <class R>
TUMBLE_HD Vec3T<R> coulomb_spring_tangential(R k_t, scalar_t<R> mu_s, scalar_t<R> c_t, scalar_t<R> f_n,
                                             scalar_t<R> m_eff, Vec3T<R> v_t, scalar_t<R> dt, Vec3T<R>& delta_t) {
  delta_t += dt * v_t;
  const R friction_limit = mu_s * f_n;
  if (!(k_t > R(0)) || !(friction_limit > R(0))) {
    delta_t = Vec3T<R>{0, 0, 0};
    return Vec3T<R>{0, 0, 0};
  }
  const R spring2 = k_t * k_t * norm2(delta_t);
  if (spring2 >= friction_limit * friction_limit) {
    // Sliding: the spring alone reaches the limit; the history is clamped to
    // it and the force is pure Coulomb.
    const R scale = friction_limit / std::sqrt(spring2);
    delta_t = scale * delta_t;
    return -k_t * delta_t;
  }
  Vec3T<R> force = -k_t * delta_t - R(2) * c_t * std::sqrt(m_eff * k_t) * v_t;
  const R magnitude2 = norm2(force);
  if (magnitude2 > friction_limit * friction_limit) force = (friction_limit / std::sqrt(magnitude2)) * force;
  return force;
}

// The no-slip law: Mindlin's stiffness at the current overlap.
template <class R>
TUMBLE_HD Vec3T<R> no_slip_tangential(const PairParams& p, R f_n, scalar_t<R> overlap, scalar_t<R> r_eff,
                                      scalar_t<R> m_eff, Vec3T<R> v_t, scalar_t<R> dt, Vec3T<R>& delta_t) {
  return coulomb_spring_tangential(no_slip_stiffness(p, overlap, r_eff), static_cast<R>(p.mu_s),
                                   static_cast<R>(p.c_t), f_n, m_eff, v_t, dt, delta_t);
}

}  // namespace tumble::laws
