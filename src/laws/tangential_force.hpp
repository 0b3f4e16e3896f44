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
// The sum spring + dashpot is also capped at mu_s |F_cn| (Coulomb), so the
// dashpot alone can never exceed the friction limit.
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
TUMBLE_HD Vec3 project_history(Vec3 delta_t, Vec3 n) {
  const double before = norm2(delta_t);
  Vec3 in_plane = delta_t - dot(delta_t, n) * n;
  const double after = norm2(in_plane);
  if (after > 0.0) in_plane = std::sqrt(before / after) * in_plane;
  return in_plane;
}

// Updates delta_t (already projected) by V_t dt and returns the tangential
// force on the particle whose relative contact-point velocity is v_t.
TUMBLE_HD Vec3 mindlin_tangential(const PairParams& p, double f_cn, double overlap, double m_eff,
                                  Vec3 v_t, double dt, Vec3& delta_t) {
  delta_t += dt * v_t;
  const double slip_limit = p.mu_s * overlap * p.slip_factor;
  const double friction_limit = p.mu_s * f_cn;
  if (!(slip_limit > 0.0) || !(friction_limit > 0.0)) {
    delta_t = Vec3{0.0, 0.0, 0.0};
    return Vec3{0.0, 0.0, 0.0};
  }
  const double length = norm(delta_t);
  if (length >= slip_limit) {
    // Sliding: clamp the history to the slip limit, pure Coulomb force.
    delta_t = (slip_limit / length) * delta_t;
    return (-friction_limit / slip_limit) * delta_t;
  }
  const double rest = 1.0 - length / slip_limit;  // 1 - xi
  Vec3 force{0.0, 0.0, 0.0};
  if (length > 0.0) force = (-friction_limit * (1.0 - rest * std::sqrt(rest)) / length) * delta_t;
  const double c = p.c_t * std::sqrt(6.0 * m_eff * friction_limit * std::sqrt(rest) / slip_limit);
  force -= c * v_t;
  const double magnitude2 = norm2(force);
  if (magnitude2 > friction_limit * friction_limit)
    force = (friction_limit / std::sqrt(magnitude2)) * force;
  return force;
}

}  // namespace tumble::laws
