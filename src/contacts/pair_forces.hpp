// contacts/pair_forces: particle-particle contact forces over the neighbour
// list. Sets force (with gravity), torque and rolling of every particle;
// walls/wall_forces adds the wall contacts afterwards. The law itself is
// laws::contact_response; this file only supplies the pair geometry.
#pragma once
#include <Kokkos_Core.hpp>
#include <cmath>

#include "contacts/neighbour_list.hpp"
#include "laws/hertz_mindlin.hpp"
#include "particles/particle_state.hpp"

namespace tumble {

// Mixed contact constants for every pair of particle materials.
template <class Space>
struct PairTable {
  Kokkos::View<laws::PairParams*, Space> params;  // [a * materials + b]
  int materials = 0;
};

// Geometry of the contact of particle `self` with particle `other` as seen
// from `self`. Written so that swapping the two gives the exact negatives
// (normal, relative velocity), see neighbour_list.hpp.
template <class Space>
KOKKOS_INLINE_FUNCTION bool pair_geometry(const ParticleState<Space>& p, int self, int other,
                                          laws::ContactGeometry& g) {
  const Vec3 d = load3(p.x, other) - load3(p.x, self);
  const double r_self = p.radius(self), r_other = p.radius(other);
  const double sum = r_self + r_other;
  const double dist2 = norm2(d);
  if (dist2 >= sum * sum) return false;
  const double dist = std::sqrt(dist2);
  g.normal = (1.0 / dist) * d;
  g.overlap = sum - dist;
  const Vec3 v_self = load3(p.v, self) + cross(load3(p.w, self), r_self * g.normal);
  const Vec3 v_other = load3(p.v, other) + cross(load3(p.w, other), (-r_other) * g.normal);
  g.velocity = v_self - v_other;
  g.r_eff = r_self * r_other / sum;
  g.m_eff = 1.0 / (p.inv_mass(self) + p.inv_mass(other));
  g.lever = r_self;
  g.radius = r_self;
  return true;
}

// Evaluates list entry e (particle i with partner j) and updates its history;
// false when the pair does not touch (the history is then dropped).
template <class Space>
KOKKOS_INLINE_FUNCTION bool evaluate_entry(const ParticleState<Space>& p, const Kokkos::View<double* [3], Space>& hist,
                                           const laws::PairParams& params, int i, int j, int e, double dt,
                                           laws::ContactGeometry& g, laws::ContactResponse& r) {
  if (!pair_geometry(p, i, j, g)) {
    hist(e, 0) = hist(e, 1) = hist(e, 2) = 0.0;
    return false;
  }
  Vec3 delta_t = load3(hist, e);
  r = laws::contact_response(params, g, dt, delta_t);
  store3(hist, e, delta_t);
  return true;
}

template <class Space>
void compute_pair_forces(const ParticleState<Space>& p, const NeighbourList<Space>& list,
                         const PairTable<Space>& table, Vec3 gravity, double dt, Accumulation mode) {
  const auto off = list.offsets;
  const auto part = list.partners;
  const auto hist = list.history;
  const auto params = table.params;
  const int nm = table.materials;
  if (mode == Accumulation::deterministic) {
    Kokkos::parallel_for(
        "tumble::Contacts::pair_forces", Kokkos::RangePolicy<Space>(0, p.n), KOKKOS_LAMBDA(int i) {
          Vec3 f = (1.0 / p.inv_mass(i)) * gravity;
          Vec3 t{0.0, 0.0, 0.0};
          double roll = 0.0;
          const int mi = p.material(i);
          for (int e = off(i); e < off(i + 1); ++e) {
            const int j = part(e);
            laws::ContactGeometry g;
            laws::ContactResponse r;
            if (!evaluate_entry(p, hist, params(mi * nm + p.material(j)), i, j, e, dt, g, r)) continue;
            f += r.force;
            t += r.torque;
            roll += r.rolling;
          }
          store3(p.force, i, f);
          store3(p.torque, i, t);
          p.rolling(i) = roll;
        });
    return;
  }
  Kokkos::parallel_for(
      "tumble::Contacts::pair_forces_init", Kokkos::RangePolicy<Space>(0, p.n), KOKKOS_LAMBDA(int i) {
        store3(p.force, i, (1.0 / p.inv_mass(i)) * gravity);
        store3(p.torque, i, Vec3{0.0, 0.0, 0.0});
        p.rolling(i) = 0.0;
      });
  Kokkos::parallel_for(
      "tumble::Contacts::pair_forces_atomic", Kokkos::RangePolicy<Space>(0, p.n), KOKKOS_LAMBDA(int i) {
        Vec3 f{0.0, 0.0, 0.0}, t{0.0, 0.0, 0.0};
        double roll = 0.0;
        const int mi = p.material(i);
        for (int e = off(i); e < off(i + 1); ++e) {
          const int j = part(e);
          laws::ContactGeometry g;
          laws::ContactResponse r;
          if (j < i) {  // the pair is evaluated from its owner row (lower index)
            hist(e, 0) = hist(e, 1) = hist(e, 2) = 0.0;
            continue;
          }
          if (!evaluate_entry(p, hist, params(mi * nm + p.material(j)), i, j, e, dt, g, r)) continue;
          f += r.force;
          t += r.torque;
          roll += r.rolling;
          // Reaction on j: opposite force; torque arm -R_j n, so (-R_j n) x (-F_t).
          const double rj = p.radius(j);
          const Vec3 f_t = r.force + r.normal * g.normal;
          const Vec3 tj = cross(rj * g.normal, f_t);
          Kokkos::atomic_add(&p.force(j, 0), -r.force.x);
          Kokkos::atomic_add(&p.force(j, 1), -r.force.y);
          Kokkos::atomic_add(&p.force(j, 2), -r.force.z);
          Kokkos::atomic_add(&p.torque(j, 0), tj.x);
          Kokkos::atomic_add(&p.torque(j, 1), tj.y);
          Kokkos::atomic_add(&p.torque(j, 2), tj.z);
          Kokkos::atomic_add(&p.rolling(j), laws::rolling_resistance(params(mi * nm + p.material(j)).mu_r, rj, r.normal));
        }
        Kokkos::atomic_add(&p.force(i, 0), f.x);
        Kokkos::atomic_add(&p.force(i, 1), f.y);
        Kokkos::atomic_add(&p.force(i, 2), f.z);
        Kokkos::atomic_add(&p.torque(i, 0), t.x);
        Kokkos::atomic_add(&p.torque(i, 1), t.y);
        Kokkos::atomic_add(&p.torque(i, 2), t.z);
        Kokkos::atomic_add(&p.rolling(i), roll);
      });
}

}  // namespace tumble
