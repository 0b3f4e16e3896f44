// laws/normal_force: Hertz spring with the non-linear dashpot of Zhou, Xu,
// Yu & Zulli (2002), SPEC.md section 1:
//   F_cn = -(4/3) Y* sqrt(R*) delta^1.5 n
//   F_dn = -c_n (6 m* Y* sqrt(R* delta))^0.5 V_n
// The total is clipped so that it is never attractive (no cohesion).
#pragma once
#include <cmath>

#include "core/host_device.hpp"
#include "laws/pair_params.hpp"

namespace tumble::laws {

struct NormalForce {
  double elastic;  // |F_cn|, the Hertz part (feeds the friction limit)
  double total;    // magnitude of the clipped total, repulsive >= 0
};

// approach_speed = V_ij . n_ij, positive when the surfaces approach.
TUMBLE_HD NormalForce hertz_normal(const PairParams& p, double overlap, double approach_speed,
                                   double r_eff, double m_eff) {
  const double contact_radius = std::sqrt(r_eff * overlap);  // a = sqrt(R* delta)
  NormalForce f;
  f.elastic = (4.0 / 3.0) * p.y_star * contact_radius * overlap;
  const double damping = p.c_n * std::sqrt(6.0 * m_eff * p.y_star * contact_radius) * approach_speed;
  const double total = f.elastic + damping;
  f.total = total > 0.0 ? total : 0.0;
  return f;
}

}  // namespace tumble::laws
