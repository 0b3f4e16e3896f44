// contacts/pair_forces_half: the deterministic contact forces over a HALF
// neighbour list (contacts/neighbour_list.hpp): the law is evaluated once
// per pair, and each particle then gathers its share of every pair it is in,
// in a fixed order, so the sums stay bitwise independent of the thread count
// without atomics.
//
// Two kernels per step instead of one:
//  1. pair_results: each entry e (row i, partner j > i) evaluates the law,
//     updates its history and stores what both particles need: the force
//     F on i, c = n x F_t and mu_r |F_n|. Particle k's torque from the
//     contact is R_k c for both (i: (R_i n) x F_t; j: (-R_j n) x (-F_t)),
//     its rolling resistance R_k mu_r |F_n| (laws/rolling_torque.hpp).
//  2. gather: particle i sums +F, c and mu_r |F_n| over its own row, then
//     -F, c and mu_r |F_n| over the entries whose partner it is (ascending
//     entry order), multiplies the sums of c and mu_r |F_n| by its radius,
//     adds gravity and its walls and stores the load.
// Why: the law's arithmetic is most of a step on the CPU (about 27 ns per
// evaluation); the full list evaluates it twice per pair. Cost: 64 bytes of
// results per pair, written once and read twice per step.
#pragma once
#include <Kokkos_Core.hpp>

#include "contacts/pair_entry.hpp"

namespace tumble {

// Entry e of row `self`: the law, the history and the entry's results (zero
// when the pair does not touch; not written again when `may_hold` says
// they are zero already: contacts/pair_entry.hpp, TouchBits). True when
// the pair touches.
template <class Space, class Log>
KOKKOS_INLINE_FUNCTION bool pair_result(const ParticleState<Space>& p, const PairEntries<Space>& en, const Log& log,
                                        const PartnerRecord& self, int e, double dt, bool may_hold = true) {
  PartnerRecord other;
  laws::LawGeometry g;
  laws::LawResponse r;
  const auto& out = en.results;
  if (!evaluate_entry(p, self, en.part(e), en.hist, log, en.params, en.nm, e, dt, other, g, r, may_hold)) {
    if (may_hold)
      for (int k = 0; k < 7; ++k) out(e, k) = 0.0;
    return false;
  }
  // F_t from the force on self: F = F_t - |F_n| n.
  const Vec3T<LawReal> c = cross(g.normal, r.force + r.normal * g.normal);
  out(e, 0) = r.force.x;
  out(e, 1) = r.force.y;
  out(e, 2) = r.force.z;
  out(e, 3) = c.x;
  out(e, 4) = c.y;
  out(e, 5) = c.z;
  out(e, 6) = en.params(self.material * en.nm + other.material).mu_r * r.normal;
  return true;
}

// Entry e's share of particle i, as the row's particle (sign +1) or as the
// partner (sign -1: the opposite force; the same c and mu_r |F_n|).
template <class Results>
KOKKOS_INLINE_FUNCTION void add_share(const Results& res, int e, double sign, PairTotal& sum) {
  sum.force += sign * Vec3{res(e, 0), res(e, 1), res(e, 2)};
  sum.torque += Vec3{res(e, 3), res(e, 4), res(e, 5)};
  sum.rolling += res(e, 6);
}

template <class Space, class Log>
void contact_forces_half(const ParticleState<Space>& p, const PairEntries<Space>& entries,
                         const WallContactSum<Space>& walls_of, Vec3 gravity, double dt, const Log& log) {
  const PairEntries<Space> e = entries;  // captured by value (CUDA lambdas)
  const int n = p.n;
  if (e.lanes <= 1) {
    // One thread per particle (the CPU backends).
    Kokkos::parallel_for(
        "tumble::Contacts::pair_results", row_policy<Space>(n), KOKKOS_LAMBDA(int i) {
          if (e.stale() != 0) return;
          const PartnerRecord self = load_partner(p, i);
          auto touch = e.touch_bits(i);
          const int first = e.off(i);
          for (int k = first; k < e.off(i + 1); ++k)
            touch.set(k - first, pair_result(p, e, log, self, k, dt, touch.may_hold(k - first)));
          touch.store(e.touched, i);
        });
    Kokkos::parallel_for(
        "tumble::Contacts::gather", row_policy<Space>(n), KOKKOS_LAMBDA(int i) {
          if (e.stale() != 0) return;
          PairTotal sum;
          for (int k = e.off(i); k < e.off(i + 1); ++k) add_share(e.results, k, 1.0, sum);
          for (int t = e.partner_off(i); t < e.partner_off(i + 1); ++t) add_share(e.results, e.partner_entry(t), -1.0, sum);
          const double radius = p.pos(i, 3);
          store_total(p, i, (1.0 / p.vel(i, 3)) * gravity + sum.force, radius * sum.torque, radius * sum.rolling,
                      walls_of);
        });
    return;
  }
  // A GPU: a particle's entries shared by `lanes` vector lanes, as in the
  // full-list kernel (pair_forces.hpp); the gather's lanes joined by
  // Kokkos' fixed shuffle tree, so the result does not depend on scheduling.
  using Policy = Kokkos::TeamPolicy<Space>;
  const Policy policy = lane_policy<Space>(n, e.lanes);
  Kokkos::parallel_for(
      "tumble::Contacts::pair_results_lanes", policy, KOKKOS_LAMBDA(const typename Policy::member_type& m) {
        const int i = lane_particle(m);
        if (i >= n || e.stale() != 0) return;
        const PartnerRecord self = load_partner(p, i);
        Kokkos::parallel_for(Kokkos::ThreadVectorRange(m, e.off(i), e.off(i + 1)),
                             [&](int k) { pair_result(p, e, log, self, k, dt); });
      });
  Kokkos::parallel_for(
      "tumble::Contacts::gather_lanes", policy, KOKKOS_LAMBDA(const typename Policy::member_type& m) {
        const int i = lane_particle(m);
        if (i >= n || e.stale() != 0) return;
        const int own = e.off(i + 1) - e.off(i);
        const int all = own + e.partner_off(i + 1) - e.partner_off(i);
        PairTotal total;
        Kokkos::parallel_reduce(
            Kokkos::ThreadVectorRange(m, 0, all),
            [&](int k, PairTotal& sum) {
              if (k < own)
                add_share(e.results, e.off(i) + k, 1.0, sum);
              else
                add_share(e.results, e.partner_entry(e.partner_off(i) + k - own), -1.0, sum);
            },
            total);
        const WallSum walls = walls_on_lanes(m, walls_of, i);
        Kokkos::single(Kokkos::PerThread(m), [&]() {
          const double radius = p.pos(i, 3);
          store_sums(p, i, (1.0 / p.vel(i, 3)) * gravity + total.force, radius * total.torque,
                     radius * total.rolling, walls, walls_of.nw > 0);
        });
      });
}

}  // namespace tumble
