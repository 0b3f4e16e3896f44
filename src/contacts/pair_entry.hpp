// contacts/pair_entry: what the contact kernels (pair_forces.hpp,
// pair_forces_half.hpp) share: the pair table, the geometry of one pair,
// the evaluation of one list entry with its history, the views the kernels
// read, and the storing of a particle's total load (pairs, gravity, walls).
#pragma once
#include <Kokkos_Core.hpp>
#include <algorithm>
#include <cmath>
#include <type_traits>

#include "contacts/contact_log.hpp"
#include "contacts/lane_policy.hpp"
#include "core/backend.hpp"
#include "contacts/neighbour_list.hpp"
#include "laws/hertz_mindlin.hpp"
#include "particles/particle_state.hpp"
#include "walls/wall_forces.hpp"

namespace tumble {

// Mixed contact constants for every pair of particle materials.
template <class Space>
struct PairTable {
  Kokkos::View<laws::PairParams*, Space> params;  // [a * materials + b]
  int materials = 0;
};

// Geometry of the contact of particle `self` with particle `other` as seen
// from `self`, given d = x_other - x_self and |d|^2 < (R_self + R_other)^2.
// Written so that swapping the two gives the exact negatives (normal,
// relative velocity), see neighbour_list.hpp. The overlap one step earlier
// is exact: the drift that led here moved both centres by dt times the
// velocities they have now.
KOKKOS_INLINE_FUNCTION void pair_geometry(const PartnerRecord& self, const PartnerRecord& other, Vec3 d, double dist2,
                                          double dt, laws::LawGeometry& law_g) {
  laws::ContactGeometry g;
  const double sum = self.radius + other.radius;
  const double dist = std::sqrt(dist2);
  g.normal = (1.0 / dist) * d;
  g.overlap = sum - dist;
  const Vec3 v_self = self.v + cross(self.w, self.radius * g.normal);
  const Vec3 v_other = other.v + cross(other.w, (-other.radius) * g.normal);
  g.velocity = v_self - v_other;
  g.r_eff = self.radius * other.radius / sum;
  g.m_eff = 1.0 / (self.inv_mass + other.inv_mass);
  g.lever = self.radius;
  g.radius = self.radius;
  g.overlap_before = sum - norm(d - dt * (other.v - self.v));
  law_g = laws::in_precision<LawReal>(g);
}

// Which entries of one list row may hold a history (NeighbourList::touched):
// bit r for the row's entry r; entries past the 32nd are always taken as
// holding one. Why: most entries of a list with a skin do not touch, and
// before the bits each of them had its zero history written again at
// every step (24 bytes an entry in double, 5 or 6 of the study case's 9.6
// entries a particle); an entry whose bit is clear holds zeros, so it is
// neither written nor, when its pair starts to touch, read. The run is
// bitwise the one without the bits. (The bit is made from the entry's place
// at each entry, not shifted along in a register of its own: ptxas spilled
// 180 bytes with a shifted bit against 120 so, in the GPU's double kernel.)
template <bool Kept>
struct TouchBits {
  unsigned bits;
  KOKKOS_INLINE_FUNCTION static unsigned bit_of(int r) { return r < 32 ? (1u << r) : 0u; }
  KOKKOS_INLINE_FUNCTION bool may_hold(int r) const {
    const unsigned bit = bit_of(r);
    return bit == 0u || (bits & bit) != 0u;
  }
  KOKKOS_INLINE_FUNCTION void set(int r, bool touching) {
    if (touching)
      bits |= bit_of(r);
    else
      bits &= ~bit_of(r);
  }
  template <class View>
  KOKKOS_INLINE_FUNCTION void store(const View& touched, int i) const {
    touched(i) = bits;
  }
};
// Where they are not kept: every entry may hold a history, as before them.
template <>
struct TouchBits<false> {
  KOKKOS_INLINE_FUNCTION bool may_hold(int) const { return true; }
  KOKKOS_INLINE_FUNCTION void set(int, bool) {}
  template <class View>
  KOKKOS_INLINE_FUNCTION void store(const View&, int) const {}
};

// Whether the one-thread kernels of Space keep the touch bits: everywhere
// but in a GPU's kernel with the law in double. There the kernel is held
// at 128 registers (pair_entry.hpp, RowPolicy), and the bits' two more
// made ptxas spill 120 bytes instead of 48; on an H200 the study case ran
// at 8.02e8 particle-steps/s against 8.20e8 without them (pairs 101 us a
// step against 95), though in that binary turning them off at run time
// cost another 4 us (2026-12-25, benchmarks/RESULTS.md). The float law's
// kernel keeps them without a spill.
template <class Space>
inline constexpr bool touch_bits_kept = runs_on_host<Space> || std::is_same_v<LawReal, float>;

// Evaluates list entry e (particle `self` with partner j, whose position
// and radius are already in `other`) and updates its history; false when
// the pair does not touch (the history is then dropped, and j's velocity
// and spin are never read). `may_hold` false: the entry's history is known
// to be zero (TouchBits), so it is neither read nor written again with
// zeros. Row e of `log` (contacts/contact_log.hpp) records it when logging
// is on.
template <class Space, class Hist, class Params, class Log>
KOKKOS_INLINE_FUNCTION bool evaluate_loaded(const ParticleState<Space>& p, const PartnerRecord& self, int j,
                                            const Hist& hist, const Log& log, const Params& params, int materials,
                                            int e, double dt, PartnerRecord& other, laws::LawGeometry& g,
                                            laws::LawResponse& r, bool may_hold = true) {
  const Vec3 d = other.x - self.x;
  const double sum = self.radius + other.radius;
  const double dist2 = norm2(d);
  if (dist2 >= sum * sum) {
    if (may_hold) hist(e, 0) = hist(e, 1) = hist(e, 2) = 0.0;
    log_no_contact(log, e);
    return false;
  }
  load_motion(p, j, other);
  pair_geometry(self, other, d, dist2, dt, g);
  Vec3T<LawReal> delta_t = may_hold ? load3<LawReal>(hist, e) : Vec3T<LawReal>{LawReal(0), LawReal(0), LawReal(0)};
  r = laws::contact_response(params(self.material * materials + other.material), g, dt, delta_t);
  store3(hist, e, delta_t);
  log_contact(log, e, g, r);
  return true;
}

// The same, loading j's position first (the kernels without a look-ahead).
template <class Space, class Hist, class Params, class Log>
KOKKOS_INLINE_FUNCTION bool evaluate_entry(const ParticleState<Space>& p, const PartnerRecord& self, int j,
                                           const Hist& hist, const Log& log, const Params& params, int materials,
                                           int e, double dt, PartnerRecord& other, laws::LawGeometry& g,
                                           laws::LawResponse& r, bool may_hold = true) {
  load_position(p, j, other);
  return evaluate_loaded(p, self, j, hist, log, params, materials, e, dt, other, g, r, may_hold);
}

// What both contact kernels read of the list and the pair table, copied
// out once (CUDA lambdas capture Views by value, never members of `this`).
template <class Space>
struct PairEntries {
  Kokkos::View<int, Space> stale;  // nonzero: the list is stale, the kernels do nothing (integration/velocity_verlet)
  Kokkos::View<int*, Space> off, part;
  typename NeighbourList<Space>::History hist;
  Kokkos::View<laws::PairParams*, Space> params;
  int nm;
  int lanes;  // vector lanes per particle in the deterministic kernels (1: one thread per particle)
  // Half list, deterministic mode: the transposed index and the per-entry
  // results (contacts/neighbour_list.hpp).
  Kokkos::View<int*, Space> partner_off, partner_entry;
  typename NeighbourList<Space>::Results results;
  // The rows' touch bits (NeighbourList::touched), read and rewritten by
  // the one-thread kernels; while not known every entry may hold a history.
  Kokkos::View<unsigned*, Space> touched;
  bool touched_known;

  // Row i's touch bits at the start of its walk.
  KOKKOS_INLINE_FUNCTION TouchBits<touch_bits_kept<Space>> touch_bits(int i) const {
    if constexpr (touch_bits_kept<Space>)
      return TouchBits<true>{touched_known ? touched(i) : ~0u};
    else
      return TouchBits<false>{};
  }
};

// The range policy of the kernels that run one CPU thread per particle
// over its list row: handed out in chunks of 512 particles as threads come
// free, not split into one fixed block per thread. Rows differ in cost (a
// row's touching pairs and walls vary across a bed, and the Morton order
// keeps each region of the bed together in the index range), and with a
// fixed split one of two threads waited: perf on bench_bed (1e5 beads, 2
// threads) showed 12 % of the run spinning in libgomp. Dynamic chunks of
// 512: 1.49-1.51e7 -> 1.62-1.66e7 particle-steps/s deterministic, 1.36e7
// -> 1.53e7 atomic (3 to 5 runs each, 2026-12-22, benchmarks/RESULTS.md); chunks
// of 128 and 2048 gained less. Which thread takes a row never enters a sum,
// so results are bitwise unchanged. A GPU keeps a range policy (not
// measured there with chunks), bounded to 128 threads a block and 4 blocks
// an SM, that is at most 128 registers a thread: with the wall candidate
// masks (walls/wall_candidates.hpp) ptxas gave the one-thread contact
// kernel 132 registers unbounded (15 warps an SM instead of 16), and its
// pairs took 121 us a step instead of 100 on the study case (H100,
// 2026-12-25); bounded, 128 registers with 48 bytes of spill stores, 100 us.
// (Bounds that force fewer registers were slower, the tighter the slower:
// seventeenth session, benchmarks/RESULTS.md.)
template <class Space>
using RowPolicy = std::conditional_t<runs_on_host<Space>, Kokkos::RangePolicy<Space, Kokkos::Schedule<Kokkos::Dynamic>>,
                                     Kokkos::RangePolicy<Space, Kokkos::LaunchBounds<128, 4>>>;
template <class Space>
RowPolicy<Space> row_policy(int n) {
  return runs_on_host<Space> ? RowPolicy<Space>(0, n, Kokkos::ChunkSize(512)) : RowPolicy<Space>(0, n);
}

// The sum of a particle's pair contacts; a reduction value across vector
// lanes (Kokkos joins it with += and starts it default-constructed).
struct PairTotal {
  Vec3 force{0.0, 0.0, 0.0};
  Vec3 torque{0.0, 0.0, 0.0};
  double rolling = 0.0;
  KOKKOS_INLINE_FUNCTION PairTotal& operator+=(const PairTotal& o) {
    force += o.force;
    torque += o.torque;
    rolling += o.rolling;
    return *this;
  }
  KOKKOS_INLINE_FUNCTION void operator+=(const volatile PairTotal& o) volatile {
    force.x += o.force.x;
    force.y += o.force.y;
    force.z += o.force.z;
    torque.x += o.torque.x;
    torque.y += o.torque.y;
    torque.z += o.torque.z;
    rolling += o.rolling;
  }
};

// Particle i's load from its pair total, gravity and, when the case has
// walls, its wall sum `s`, stored. Walls after pairs, summed apart and then
// added: the order of the separate pair and wall kernels that one kernel
// replaced (and nothing added without walls, so that a -0.0 stays -0.0).
template <class Space>
KOKKOS_INLINE_FUNCTION void store_sums(const ParticleState<Space>& p, int i, Vec3 f, Vec3 t, double roll,
                                       const WallSum& s, bool walls) {
  if (walls) {
    f = f + s.force;
    t = t + s.torque;
    roll += s.rolling;
  }
  store3(p.load, i, f);
  p.load(i, 3) = roll;
  store3(p.torque, i, t);
}

// The same with particle i's walls evaluated here, one after another (one
// thread per particle).
template <class Space>
KOKKOS_INLINE_FUNCTION void store_total(const ParticleState<Space>& p, int i, Vec3 f, Vec3 t, double roll,
                                        const WallContactSum<Space>& walls_of) {
  store_sums(p, i, f, t, roll, walls_of.nw > 0 ? walls_of(i) : WallSum{}, walls_of.nw > 0);
}

// Particle i's walls shared by the vector lanes of team member m (wall k
// to one lane, joined by Kokkos' fixed shuffle tree, so the result does not
// depend on scheduling), the drive torque stored by one lane. Why:
// evaluated by one lane, as before, the study's 11 walls kept the particle's
// other lanes idle, and the walls cost more inside the contact kernel than
// alone (2026-12-17: contacts 168 us a step against pairs alone 115 plus
// walls alone 39, on an H200). Every lane gets the sum.
template <class Space, class Member>
KOKKOS_INLINE_FUNCTION WallSum walls_on_lanes(const Member& m, const WallContactSum<Space>& walls_of, int i) {
  WallSum total;
  if (walls_of.nw == 0) return total;
  const Tags was = walls_of.tags_before(i);
  const Vec3 xi = load3(walls_of.p.pos, i);
  const double r = walls_of.p.pos(i, 3);
  const unsigned bits = walls_of.mask_of(i);
  Kokkos::parallel_reduce(
      Kokkos::ThreadVectorRange(m, walls_of.nw),
      [&](int k, WallSum& part) {
        if (walls_of.evaluated(bits, k)) walls_of.add_wall(i, k, was, xi, r, part);
      },
      total);
  Kokkos::single(Kokkos::PerThread(m), [&]() { walls_of.finish(i, total); });
  return total;
}

}  // namespace tumble
