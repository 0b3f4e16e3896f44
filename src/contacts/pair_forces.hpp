// contacts/pair_forces: the contact forces of every particle: its pairs over
// the neighbour list, gravity, and (through walls/wall_forces) its walls.
// Sets force (with gravity), torque and rolling of every particle. The law
// itself is laws::contact_response; this file only supplies the pair
// geometry.
//
// Deterministic mode over a full list: one kernel, one thread per particle
// (or, set for tuning, its lanes on a GPU), pairs then walls, each particle summing only its
// own contacts in list order (bitwise independent of the thread count).
// Over a half list: contacts/pair_forces_half.hpp. Atomic mode (always a
// half list): the walls and gravity first, then each pair evaluated once
// from its row and scattered.
#pragma once
#include <Kokkos_Core.hpp>

#include "contacts/pair_entry.hpp"
#include "contacts/pair_forces_half.hpp"

namespace tumble {

// Deterministic mode: one kernel; each particle sums its own pairs in row
// order, then its walls. One thread per particle (every backend's default).
// The next entry's partner index and position are loaded before this entry
// is evaluated, so that the next distance test does not wait for two
// dependent loads: the kernel is latency-bound (ncu, benchmarks/RESULTS.md).
// On an H100 the study case went from 7.6e8 to 7.8e8 particle-steps/s
// (double), 8.1e8 to 8.4e8 (mixed), 2 mm beads from 1.04e9 to 1.08e9
// (2026-12-22). Deeper look-aheads, skipping to the next touching entry and
// a reciprocal square root in the geometry were all slower (RESULTS.md,
// eighteenth session). On a GPU the new loop changed nvcc's multiply-add
// fusion, so CUDA runs differ from earlier builds in the last bits (each
// build is reproducible run to run); the CPU's default, a half list, does
// not use this kernel.
template <class Space, class Log>
void contact_forces_deterministic(const ParticleState<Space>& p, const PairEntries<Space>& entries,
                                  const WallContactSum<Space>& walls_of, Vec3 gravity, double dt, const Log& log) {
  const PairEntries<Space> e = entries;  // captured by value (CUDA lambdas)
  Kokkos::parallel_for(
      "tumble::Contacts::forces", row_policy<Space>(p.n), KOKKOS_LAMBDA(int i) {
        if (e.stale() != 0) return;
        const PartnerRecord self = load_partner(p, i);
        Vec3 f = (1.0 / self.inv_mass) * gravity;
        Vec3 t{0.0, 0.0, 0.0};
        double roll = 0.0;
        // Entry k + 1's index and position are loaded ahead (see above).
        const int end = e.off(i + 1);
        int k = e.off(i);
        PartnerRecord ahead;
        int j_ahead = 0;
        auto touch = e.touch_bits(i);
        if (k < end) {
          j_ahead = e.part(k);
          load_position(p, j_ahead, ahead);
        }
        for (; k < end; ++k) {
          PartnerRecord other = ahead;
          const int j = j_ahead;
          if (k + 1 < end) {
            j_ahead = e.part(k + 1);
            load_position(p, j_ahead, ahead);
          }
          laws::LawGeometry g;
          laws::LawResponse r;
          const int place = k - e.off(i);
          const bool touching =
              evaluate_loaded(p, self, j, e.hist, log, e.params, e.nm, k, dt, other, g, r, touch.may_hold(place));
          touch.set(place, touching);
          if (!touching) continue;
          f += vec_cast<double>(r.force);
          t += vec_cast<double>(r.torque);
          roll += r.rolling;
        }
        touch.store(e.touched, i);
        store_total(p, i, f, t, roll, walls_of);
      });
}

// Deterministic mode on a GPU: a particle's list row is shared by
// `entries.lanes` vector lanes (entry k to lane k mod lanes), and the lanes'
// sums are joined by a fixed shuffle tree, so the result is still
// independent of scheduling. The idea: the study's 1.2e5 particles give one
// thread per particle only about a tenth of the threads an H100 can keep in
// flight, and each thread walks its 10-20 entries one dependent load after
// another. The summation order differs from the one-thread kernel's, so
// CUDA and CPU results differ in the last bits (as they already do through
// fused multiply-adds). Not the default: on an H100 the study case ran at
// 4.52e8 particle-steps/s with 4 lanes and 6.80e8 with one thread per
// particle (2026-12-22, benchmarks/RESULTS.md): the team kernel holds 128
// registers a thread at a quarter occupancy, and a lane's two or three
// entries do not hide its latency. Kept for tuning (TUMBLE_PAIR_LANES).
template <class Space, class Log>
void contact_forces_deterministic_lanes(const ParticleState<Space>& p, const PairEntries<Space>& entries,
                                        const WallContactSum<Space>& walls_of, Vec3 gravity, double dt, const Log& log) {
  const PairEntries<Space> e = entries;  // captured by value (CUDA lambdas)
  const int n = p.n;
  using Policy = Kokkos::TeamPolicy<Space>;
  Kokkos::parallel_for(
      "tumble::Contacts::forces_lanes", lane_policy<Space>(n, e.lanes),
      KOKKOS_LAMBDA(const typename Policy::member_type& m) {
        const int i = lane_particle(m);
        if (i >= n || e.stale() != 0) return;  // all lanes of a particle leave together
        const PartnerRecord self = load_partner(p, i);
        PairTotal pairs;
        Kokkos::parallel_reduce(
            Kokkos::ThreadVectorRange(m, e.off(i), e.off(i + 1)),
            [&](int k, PairTotal& sum) {
              PartnerRecord other;
              laws::LawGeometry g;
              laws::LawResponse r;
              if (!evaluate_entry(p, self, e.part(k), e.hist, log, e.params, e.nm, k, dt, other, g, r)) return;
              sum.force += vec_cast<double>(r.force);
              sum.torque += vec_cast<double>(r.torque);
              sum.rolling += r.rolling;
            },
            pairs);
        const WallSum walls = walls_on_lanes(m, walls_of, i);
        Kokkos::single(Kokkos::PerThread(m), [&]() {
          store_sums(p, i, (1.0 / self.inv_mass) * gravity + pairs.force, pairs.torque, pairs.rolling, walls,
                     walls_of.nw > 0);
        });
      });
}

// Atomic mode: gravity and walls first, then every pair once from its row
// of the half list (the lower index), scattered to both particles with
// atomic adds.
template <class Space, class Log>
void contact_forces_atomic(const ParticleState<Space>& p, const PairEntries<Space>& entries,
                           const WallContactSum<Space>& walls_of, Vec3 gravity, double dt, const Log& log) {
  const PairEntries<Space> e = entries;  // captured by value (CUDA lambdas)
  Kokkos::parallel_for(
      "tumble::Contacts::forces_init", Kokkos::RangePolicy<Space>(0, p.n), KOKKOS_LAMBDA(int i) {
        if (e.stale() != 0) return;
        store_total(p, i, (1.0 / p.vel(i, 3)) * gravity, Vec3{0.0, 0.0, 0.0}, 0.0, walls_of);
      });
  Kokkos::parallel_for(
      "tumble::Contacts::forces_atomic", row_policy<Space>(p.n), KOKKOS_LAMBDA(int i) {
        if (e.stale() != 0) return;
        const PartnerRecord self = load_partner(p, i);
        Vec3 f{0.0, 0.0, 0.0}, t{0.0, 0.0, 0.0};
        double roll = 0.0;
        for (int k = e.off(i); k < e.off(i + 1); ++k) {
          const int j = e.part(k);  // j > i: the half list holds each pair once, in the lower row
          PartnerRecord other;
          laws::LawGeometry g;
          laws::LawResponse r;
          if (!evaluate_entry(p, self, j, e.hist, log, e.params, e.nm, k, dt, other, g, r)) continue;
          const laws::PairParams& pp = e.params(self.material * e.nm + other.material);
          f += vec_cast<double>(r.force);
          t += vec_cast<double>(r.torque);
          roll += r.rolling;
          // Reaction on j: opposite force; torque arm -R_j n, so (-R_j n) x (-F_t).
          const double rj = other.radius;
          const Vec3T<LawReal> f_t = r.force + r.normal * g.normal;
          const Vec3T<LawReal> tj = cross(static_cast<LawReal>(rj) * g.normal, f_t);
          Kokkos::atomic_add(&p.load(j, 0), StateReal(-r.force.x));
          Kokkos::atomic_add(&p.load(j, 1), StateReal(-r.force.y));
          Kokkos::atomic_add(&p.load(j, 2), StateReal(-r.force.z));
          Kokkos::atomic_add(&p.torque(j, 0), StateReal(tj.x));
          Kokkos::atomic_add(&p.torque(j, 1), StateReal(tj.y));
          Kokkos::atomic_add(&p.torque(j, 2), StateReal(tj.z));
          Kokkos::atomic_add(&p.load(j, 3), StateReal(laws::rolling_resistance(pp.mu_r, rj, r.normal)));
        }
        Kokkos::atomic_add(&p.load(i, 0), StateReal(f.x));
        Kokkos::atomic_add(&p.load(i, 1), StateReal(f.y));
        Kokkos::atomic_add(&p.load(i, 2), StateReal(f.z));
        Kokkos::atomic_add(&p.torque(i, 0), StateReal(t.x));
        Kokkos::atomic_add(&p.torque(i, 1), StateReal(t.y));
        Kokkos::atomic_add(&p.torque(i, 2), StateReal(t.z));
        Kokkos::atomic_add(&p.load(i, 3), StateReal(roll));
      });
}

// Whether the kernel chosen for these settings keeps the list's touch bits
// (contacts/pair_entry.hpp, TouchBits): the one-thread deterministic
// kernels, where Space keeps them. The others leave them unknown.
template <class Space>
bool keeps_touch_bits(Accumulation mode, int lanes) {
  return touch_bits_kept<Space> && mode == Accumulation::deterministic && lanes <= 1;
}

// The list's touch bits are trusted where they are known; whether they
// are known afterwards is the caller's to say (keeps_touch_bits;
// Simulation::evaluate_contacts).
template <class Space>
void compute_contact_forces(const ParticleState<Space>& p, const NeighbourList<Space>& list,
                            const PairTable<Space>& table, const WallSet<Space>& walls, WallContacts<Space>& wall_contacts,
                            const BodyMotion& body, Vec3 gravity, double dt, Accumulation mode, int lanes,
                            const ContactLog<Space>& log = {}) {
  const WallContactSum<Space> walls_of(p, walls, wall_contacts, body, dt, log.walls);
  const PairEntries<Space> entries{list.stale,        list.offsets,         list.partners,
                                   list.history,      table.params,         table.materials,
                                   lanes,             list.partner_offsets, list.partner_entries,
                                   list.results,      list.touched,         list.touched_known};
  // On the CPU backends the logged kernels only where a log is kept
  // (contacts/contact_log.hpp). On a GPU always the logged kernel, with an
  // empty log when none is kept: there the two instantiations' arithmetic
  // differed in the last bits (nvcc may contract multiply-adds differently
  // in each), so keeping the log changed the run (contact_log_test failed
  // on an H100, 2026-12-22); one kernel for both keeps the promise that the
  // log changes nothing. Measured cost: benchmarks/RESULTS.md, 2026-12-22.
  auto evaluate = [&](const auto& pair_log) {
    if (mode == Accumulation::deterministic && list.half)
      contact_forces_half(p, entries, walls_of, gravity, dt, pair_log);
    else if (mode == Accumulation::deterministic && lanes > 1)
      contact_forces_deterministic_lanes(p, entries, walls_of, gravity, dt, pair_log);
    else if (mode == Accumulation::deterministic)
      contact_forces_deterministic(p, entries, walls_of, gravity, dt, pair_log);
    else
      contact_forces_atomic(p, entries, walls_of, gravity, dt, pair_log);
  };
  if constexpr (runs_on_host<Space>) {
    if (log.pairs.extent(0) > 0)
      evaluate(log.pairs);
    else
      evaluate(NoContactLog{});
  } else {
    evaluate(log.pairs);
  }
}

}  // namespace tumble
