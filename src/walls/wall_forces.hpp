// walls/wall_forces: contacts of every particle with every wall, through the
// same law as particle-particle (a wall is a body of infinite radius and
// mass: R* = R_i, m* = m_i). Adds to the force, torque and rolling set by
// contacts/pair_forces. One history slot per particle and wall.
//
// Also the containment check: a particle whose centre is behind a wall
// surface (phi < 0) or outside a containment grid has left the vessel; the
// lowest key id * walls + wall of such particles is recorded in `escape`
// (one atomic min, so particle and wall always belong together; by global
// id, so a re-ordering before the check cannot confuse it) for the host to
// report (checked every few steps, not every step, to avoid a sync).
#pragma once
#include <Kokkos_Core.hpp>
#include <climits>
#include <cmath>

#include "laws/hertz_mindlin.hpp"
#include "particles/particle_state.hpp"
#include "walls/walls.hpp"

namespace tumble {

template <class Space>
struct WallContacts {
  Kokkos::View<double* [3], Space> history;        // [i * walls + k]
  Kokkos::View<laws::PairParams*, Space> params;  // [particle material * wall materials + wall material]
  int wall_materials = 0;
  Kokkos::View<long long, Space> escape;          // lowest id * walls + wall that escaped; no_escape if none
  static constexpr long long no_escape = LLONG_MAX;

  void reset_escape() { Kokkos::deep_copy(escape, no_escape); }
};

template <class Space>
void compute_wall_forces(const ParticleState<Space>& p, const WallSet<Space>& walls, WallContacts<Space>& contacts,
                         const BodyMotion& body, double dt) {
  const int nw = walls.count;
  if (nw == 0) return;
  const auto specs = walls.specs;
  const auto phi_all = walls.phi;
  const auto grad_all = walls.grad;
  const auto hist = contacts.history;
  const auto params = contacts.params;
  const int nwm = contacts.wall_materials;
  const auto escape = contacts.escape;
  Kokkos::parallel_for(
      "tumble::Walls::forces", Kokkos::RangePolicy<Space>(0, p.n), KOKKOS_LAMBDA(int i) {
        const Vec3 xi = load3(p.x, i);
        const double r = p.radius(i);
        Vec3 f{0.0, 0.0, 0.0}, t{0.0, 0.0, 0.0};
        double roll = 0.0;
        for (int k = 0; k < nw; ++k) {
          const WallSpec& w = specs(k);
          const Vec3 xb = w.rotating ? transpose_times(body.rotation, xi - body.centre) + body.centre : xi;
          double phi;
          Vec3 grad;
          if (w.kind == WallKind::plane) {
            phi = dot(xb - w.point, w.normal);
            grad = w.normal;
          } else {
            const auto s = geometry::sample_grid(w.grid, phi_all.data() + w.phi_offset,
                                                 grad_all.data() + w.grad_offset, xb);
            if (!s.inside) {
              if (w.containment) {
                Kokkos::atomic_fetch_min(&escape(), static_cast<long long>(p.id(i)) * nw + k);
              }
              hist(i * nw + k, 0) = hist(i * nw + k, 1) = hist(i * nw + k, 2) = 0.0;
              continue;
            }
            phi = s.phi;
            grad = s.gradient;
          }
          if (phi < 0.0) {
            Kokkos::atomic_fetch_min(&escape(), static_cast<long long>(p.id(i)) * nw + k);
          }
          const double overlap = r - phi;
          const double g2 = norm2(grad);
          if (overlap <= 0.0 || !(g2 > 0.0)) {
            hist(i * nw + k, 0) = hist(i * nw + k, 1) = hist(i * nw + k, 2) = 0.0;
            continue;
          }
          const Vec3 g_lab = w.rotating ? body.rotation * grad : grad;
          laws::ContactGeometry c;
          c.normal = (-1.0 / std::sqrt(g2)) * g_lab;  // towards the wall
          c.overlap = overlap;
          const Vec3 surface = xi + phi * c.normal;
          const Vec3 v_wall = w.rotating ? body.omega * cross(body.axis, surface - body.centre) : Vec3{0.0, 0.0, 0.0};
          c.velocity = load3(p.v, i) + cross(load3(p.w, i), r * c.normal) - v_wall;
          c.r_eff = r;
          c.m_eff = 1.0 / p.inv_mass(i);
          c.lever = r;
          c.radius = r;
          Vec3 delta_t = load3(hist, i * nw + k);
          const auto res = laws::contact_response(params(p.material(i) * nwm + w.material), c, dt, delta_t);
          store3(hist, i * nw + k, delta_t);
          f += res.force;
          t += res.torque;
          roll += res.rolling;
        }
        store3(p.force, i, load3(p.force, i) + f);
        store3(p.torque, i, load3(p.torque, i) + t);
        p.rolling(i) += roll;
      });
}

// Re-orders the wall history with the particles (new index a = old order(a)).
template <class Space>
void permute_wall_history(WallContacts<Space>& contacts, int walls, const Kokkos::View<int*, Space>& order) {
  if (walls == 0) return;
  Kokkos::View<double* [3], Space> next("tumble::Walls::history", contacts.history.extent(0));
  const auto old = contacts.history;
  Kokkos::parallel_for(
      "tumble::Walls::permute_history", Kokkos::RangePolicy<Space>(0, static_cast<int>(order.extent(0))),
      KOKKOS_LAMBDA(int a) {
        for (int k = 0; k < walls; ++k)
          for (int c = 0; c < 3; ++c) next(a * walls + k, c) = old(order(a) * walls + k, c);
      });
  contacts.history = next;
}

}  // namespace tumble
