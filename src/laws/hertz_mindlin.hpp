// laws/hertz_mindlin: the complete contact law, composed of the normal,
// tangential and rolling parts, in the law the case chose (PairParams::law:
// the study's Zhou 2002 law, Hertz-Mindlin no slip, or the linear
// spring-dashpot).
// The contact loops (contacts/, walls/) call contact_response() and never
// look inside it. The law is one per case, so the branch goes the same way
// for every pair of a kernel (no divergence on the GPU).
#pragma once
#include <type_traits>

#include "core/host_device.hpp"
#include "core/precision.hpp"
#include "core/vec3.hpp"
#include "laws/linear_spring_dashpot.hpp"
#include "laws/no_slip_tangential.hpp"
#include "laws/normal_force.hpp"
#include "laws/pair_params.hpp"
#include "laws/rolling_torque.hpp"
#include "laws/tangential_force.hpp"

namespace tumble::laws {

// R: the precision of the law's arithmetic, double (ContactGeometry,
// ContactResponse) or float (the kernels of a mixed build with CUDA or
// with TUMBLE_LAW_PRECISION=float, LawReal in core/precision.hpp). The caller computes the overlaps in double from the
// positions and rounds them once.
template <class R>
struct ContactGeometryT {
  Vec3T<R> normal;      // unit normal from this particle towards the other body
  R overlap;            // delta_n > 0
  Vec3T<R> velocity;    // velocity of this particle's contact point minus the other's
  R r_eff;              // R*
  R m_eff;              // m*
  R lever;              // distance from this particle's centre to the contact point
  R radius;             // this particle's radius (rolling resistance)
  R overlap_before = 0;  // delta_n one step earlier (<= 0: not touching then, or unknown)
};
using ContactGeometry = ContactGeometryT<double>;

template <class R>
struct ContactResponseT {
  Vec3T<R> force;   // on this particle
  Vec3T<R> torque;  // on this particle, from the tangential force
  R rolling;        // magnitude of the rolling resistance on this particle
  R normal;         // clipped total normal force magnitude
};
using ContactResponse = ContactResponseT<double>;

// The geometry, computed in double, for a law in R (each value rounded once).
template <class R>
TUMBLE_HD ContactGeometryT<R> in_precision(const ContactGeometry& g) {
  if constexpr (std::is_same_v<R, double>) {
    return g;
  } else {
    return ContactGeometryT<R>{vec_cast<R>(g.normal),   static_cast<R>(g.overlap), vec_cast<R>(g.velocity),
                               static_cast<R>(g.r_eff), static_cast<R>(g.m_eff),   static_cast<R>(g.lever),
                               static_cast<R>(g.radius), static_cast<R>(g.overlap_before)};
  }
}

// The law as the contact kernels run it: in double, or in float in a mixed
// build with CUDA or TUMBLE_LAW_PRECISION=float (LawReal, core/precision.hpp;
// docs/physics.md lists what that changes).
using LawGeometry = ContactGeometryT<LawReal>;
using LawResponse = ContactResponseT<LawReal>;

template <class R>
TUMBLE_HD ContactResponseT<R> contact_response(const PairParams& p, const ContactGeometryT<R>& g, scalar_t<R> dt,
                                               Vec3T<R>& delta_t) {
  const R approach = dot(g.velocity, g.normal);
  const Vec3T<R> v_t = g.velocity - approach * g.normal;
  delta_t = project_history(delta_t, g.normal);
  NormalForceT<R> fn;
  Vec3T<R> f_t;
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
  ContactResponseT<R> r;
  r.force = f_t - fn.total * g.normal;
  r.torque = cross(g.lever * g.normal, f_t);
  r.rolling = rolling_resistance<R>(static_cast<R>(p.mu_r), g.radius, fn.total);
  r.normal = fn.total;
  return r;
}

}  // namespace tumble::laws
