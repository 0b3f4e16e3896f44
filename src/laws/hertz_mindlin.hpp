// laws/hertz_mindlin: the complete contact law, composed of the normal,
// tangential and rolling parts, in the law the case chose (PairParams::law:
// the study's Zhou 2002 law, Hertz-Mindlin no slip, or the linear
// spring-dashpot).
// The contact loops (contacts/, walls/) call contact_response() and never
// look inside it. The law is one per case, so the branch goes the same way
// for every pair of a kernel (no divergence on the GPU).
#pragma once
#include "core/host_device.hpp"
#include "core/vec3.hpp"
#include "laws/linear_spring_dashpot.hpp"
#include "laws/no_slip_tangential.hpp"
#include "laws/normal_force.hpp"
#include "laws/pair_params.hpp"
#include "laws/rolling_torque.hpp"
#include "laws/tangential_force.hpp"

namespace tumble::laws {

struct ContactGeometry {
  Vec3 normal;      // unit normal from this particle towards the other body
  double overlap;   // delta_n > 0
  Vec3 velocity;    // velocity of this particle's contact point minus the other's
  double r_eff;     // R*
  double m_eff;     // m*
  double lever;     // distance from this particle's centre to the contact point
  double radius;    // this particle's radius (rolling resistance)
  double overlap_before = 0.0;  // delta_n one step earlier (<= 0: not touching then, or unknown)
};

struct ContactResponse {
  Vec3 force;        // on this particle
  Vec3 torque;       // on this particle, from the tangential force
  double rolling;    // magnitude of the rolling resistance on this particle
  double normal;     // clipped total normal force magnitude
};

TUMBLE_HD ContactResponse contact_response(const PairParams& p, const ContactGeometry& g, double dt,
                                           Vec3& delta_t) {
  const double approach = dot(g.velocity, g.normal);
  const Vec3 v_t = g.velocity - approach * g.normal;
  delta_t = project_history(delta_t, g.normal);
  NormalForce fn;
  Vec3 f_t;
  if (p.law == ContactLaw::linear_spring_dashpot) {
    fn = linear_normal(p, g.overlap, approach, g.m_eff);
    f_t = linear_tangential(p, fn.total, g.m_eff, v_t, dt, delta_t);
  } else {
    fn = hertz_normal(p, g.overlap, approach, g.r_eff, g.m_eff);
    rescale_history_for_loading(g.overlap, g.overlap_before, delta_t);
    f_t = p.law == ContactLaw::hertz_mindlin_no_slip
              ? no_slip_tangential(p, fn.total, g.overlap, g.r_eff, g.m_eff, v_t, dt, delta_t)
              : mindlin_tangential(p, fn.elastic, fn.total, g.overlap, g.m_eff, v_t, dt, delta_t);
  }
  ContactResponse r;
  r.force = f_t - fn.total * g.normal;
  r.torque = cross(g.lever * g.normal, f_t);
  r.rolling = rolling_resistance(p.mu_r, g.radius, fn.total);
  r.normal = fn.total;
  return r;
}

}  // namespace tumble::laws
