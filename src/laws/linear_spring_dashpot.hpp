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
TUMBLE_HD NormalForce linear_normal(const PairParams& p, double overlap, double approach_speed, double m_eff) {
  NormalForce f;
  f.elastic = p.k_n * overlap;
  const double total = f.elastic + 2.0 * p.c_n * std::sqrt(m_eff * p.k_n) * approach_speed;
  f.total = total > 0.0 ? total : 0.0;
  return f;
}

TUMBLE_HD Vec3 linear_tangential(const PairParams& p, double f_n, double m_eff, Vec3 v_t, double dt, Vec3& delta_t) {
  return coulomb_spring_tangential(p.k_t, p.mu_s, p.c_t, f_n, m_eff, v_t, dt, delta_t);
}

}  // namespace tumble::laws
