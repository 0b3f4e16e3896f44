// laws/linear_spring_dashpot: the linear spring-dashpot law of Cundall &
// Strack (1979, Geotechnique 29, 47-65), for comparison runs ([contact] law
// = "linear_spring_dashpot"); the stiffnesses are the case's, the same for
// every pair:
//   F_n  = max(k_n delta_n + 2 zeta_n sqrt(m* k_n) V_n, 0)   (never attractive)
//   F_ct = -k_t delta_t,  F_dt = -2 zeta_t sqrt(m* k_t) V_t,  |F_t| <= mu_s F_n
// zeta_n and zeta_t are damping ratios (the pair's c_n and c_t). Without the
// clip the normal motion is a damped oscillator, e = exp(-pi zeta /
// sqrt(1 - zeta^2)); with it the contact ends where the force reaches zero,
// before the surfaces part (Schwager & Poeschel 2007, Granular Matter 9,
// 465-469), and the calibration (laws/restitution) integrates the clipped
// law. The tangential spring is the no-slip law's with a constant k_t
// (no_slip_tangential.hpp); its history needs no rescale on loading (the
// stiffness does not change with the overlap). The usual k_t = (2/7) k_n
// gives a solid sphere's tangential and normal periods equal.
#pragma once
#include <cmath>

#include "core/host_device.hpp"
#include "core/vec3.hpp"
#include "laws/no_slip_tangential.hpp"
#include "laws/normal_force.hpp"
#include "laws/pair_params.hpp"

namespace tumble::laws {

// approach_speed = V_ij . n_ij, positive when the surfaces approach.
template <class R>
TUMBLE_HD NormalForceT<R> linear_normal(const PairParams& p, R overlap, scalar_t<R> approach_speed, scalar_t<R> m_eff) {
  const R k_n = static_cast<R>(p.k_n);
  NormalForceT<R> f;
  f.elastic = k_n * overlap;
  const R total = f.elastic + R(2) * static_cast<R>(p.c_n) * std::sqrt(m_eff * k_n) * approach_speed;
  f.total = total > R(0) ? total : R(0);
  return f;
}

template <class R>
TUMBLE_HD Vec3T<R> linear_tangential(const PairParams& p, R f_n, scalar_t<R> m_eff, Vec3T<R> v_t, scalar_t<R> dt,
                                     Vec3T<R>& delta_t) {
  return coulomb_spring_tangential(static_cast<R>(p.k_t), static_cast<R>(p.mu_s), static_cast<R>(p.c_t), f_n, m_eff,
                                   v_t, dt, delta_t);
}

}  // namespace tumble::laws
