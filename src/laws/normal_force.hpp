// laws/normal_force: Hertz spring with the non-linear dashpot of Zhou, Xu,
// Yu & Zulli (2002), SPEC.md section 1:
//   F_cn = -(4/3) Y* sqrt(R*) delta^1.5 n
//   F_dn = -c_n (6 m* Y* sqrt(R* delta))^0.5 V_n
// The total is clipped so that it is never attractive (no cohesion).
#pragma once
#include <cmath>

#include "core/host_device.hpp"
#include "core/vec3.hpp"
#include "laws/pair_params.hpp"

namespace tumble::laws {

// R: the arithmetic's precision (double, or float for a law built in
// float, LawReal in core/precision.hpp); the pair's constants are stored in double and
// rounded to R where they are used.
template <class R>
struct NormalForceT {
  R elastic;  // |F_cn|, the Hertz part (feeds the friction limit)
  R total;    // magnitude of the clipped total, repulsive >= 0
};
using NormalForce = NormalForceT<double>;

// approach_speed = V_ij . n_ij, positive when the surfaces approach.
template <class R>
TUMBLE_HD NormalForceT<R> hertz_normal(const PairParams& p, R overlap, scalar_t<R> approach_speed, scalar_t<R> r_eff,
                                       scalar_t<R> m_eff) {
  const R y_star = static_cast<R>(p.y_star);
  const R contact_radius = std::sqrt(r_eff * overlap);  // a = sqrt(R* delta)
  NormalForceT<R> f;
  f.elastic = R(4.0 / 3.0) * y_star * contact_radius * overlap;
  const R damping = static_cast<R>(p.c_n) * std::sqrt(R(6) * m_eff * y_star * contact_radius) * approach_speed;
  const R total = f.elastic + damping;
  f.total = total > R(0) ? total : R(0);
  return f;
}

}  // namespace tumble::laws
