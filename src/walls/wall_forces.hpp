// walls/wall_forces: contacts of every particle with every wall, through the
// same law as particle-particle (a wall is a body of infinite radius and
// mass: R* = R_i, m* = m_i). The tangential history lives in a few slots per
// particle (wall_history_slots, walls/wall_spec.hpp), each tagged with its
// wall, not in one slot per particle and wall: a particle touches one to
// three of the study's 11 walls at a time, and 11 slots of 3 doubles were 264
// bytes a particle, the largest item of the GPU's memory after the list
// (2026-12-17). A wall that starts touching claims a free slot (one
// compare-and-swap on the particle's packed tags, so the GPU lanes that share
// a particle's walls cannot take the same slot); one that lets go frees it.
// Which slot a wall gets never enters a force, so the results are bitwise
// those of one slot per wall, unless a particle touches more walls at once
// than it has slots: that contact then starts from zero history every step,
// and is counted (`lost`, reported by the run) rather than silently dropped.
// `WallContactSum` evaluates the walls of one particle; contacts/pair_forces
// calls it in the same kernel as the particle's pair contacts (one pass over
// the particles instead of two), and compute_wall_forces runs it alone.
//
// Also the containment check: a particle whose centre is behind a wall
// surface (phi < 0) or outside a containment grid has left the vessel; the
// lowest key id * walls + wall of such particles is recorded in `escape`
// (one atomic min, so particle and wall always belong together; by global
// id, so a re-ordering before the check cannot confuse it) for the host to
// report (checked every few steps, not every step, to avoid a sync).
//
// Grid walls are read from their narrow bands (walls/grid_band.hpp): a
// particle in a block marked far can neither touch the wall nor be behind
// it, and is skipped without reading a node; one in a block marked solid is
// behind the wall. The skip is exact: the full grid would have given no
// overlap either, so results are bitwise those of the full float grid.
#pragma once
#include <Kokkos_Core.hpp>
#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>

#include "laws/hertz_mindlin.hpp"
#include "particles/particle_state.hpp"
#include "particles/state_arrays.hpp"
#include "walls/solid_walls.hpp"
#include "walls/walls.hpp"

namespace tumble {

// A particle's slot tags: 16 bits a slot (unsigned long long, the type
// every backend's 64-bit atomics take).
using Tags = unsigned long long;

// The tag of slot j in a particle's word: its wall's index + 1, 0 if free.
KOKKOS_INLINE_FUNCTION int slot_tag(Tags tags, int j) { return static_cast<int>((tags >> (16 * j)) & 0xFFFF); }

template <class Space>
struct WallContacts {
  // A slot's tag is its wall's index + 1 in 16 bits of the particle's word
  // (0: free), so a case may have this many walls.
  static constexpr int max_walls = 0xFFFF - 1;
  // Tangential history per particle and slot, in the state's precision (core/precision.hpp).
  using History = Kokkos::View<StateReal* [3], Kokkos::LayoutRight, Space>;
  History history;  // [i * slot_count + j]
  Kokkos::View<Tags*, Space> tags;  // per particle, 16 bits per slot
  int slot_count = 0;                         // min(walls, wall_history_slots)
  Kokkos::View<laws::PairParams*, Space> params;  // [particle material * wall materials + wall material]
  int wall_materials = 0;
  Kokkos::View<long long, Space> escape;          // lowest id * walls + wall that escaped; no_escape if none
  static constexpr long long no_escape = LLONG_MAX;
  // Contact steps that found every slot of their particle taken (history lost).
  Kokkos::View<unsigned long long, Space> lost;
  // Per particle, from the last force evaluation: the torque about the
  // rotation axis (axis component, N m) that the turning walls exert on it;
  // summed, the torque the drive must supply to keep the body turning
  // (the particles push back on the walls with the opposite torque).
  Kokkos::View<double*, Space> drive;
  // Per particle, the walls it may touch while the list lasts (one bit a
  // wall, walls/wall_candidates.hpp); read by the kernels only when
  // `use_candidates` (set by the Simulation while the masks are valid).
  Kokkos::View<unsigned*, Space> candidates;
  bool use_candidates = false;
  static constexpr int max_masked_walls = 32;  // bits of a mask: a case with more walls evaluates every wall

  // Sized for n particles and `walls` walls (at most max_walls: the
  // simulation refuses more), every slot free.
  void allocate(int n, int walls) {
    slot_count = std::min(walls, wall_history_slots);
    history = History("tumble::Walls::history", std::max<std::size_t>(1, std::size_t(n) * slot_count));
    tags = Kokkos::View<Tags*, Space>("tumble::Walls::slot_tags", std::max(1, n));
    drive = Kokkos::View<double*, Space>("tumble::Walls::drive_torque", std::max(1, n));
    candidates = Kokkos::View<unsigned*, Space>("tumble::Walls::candidates", std::max(1, n));
    use_candidates = false;
    escape = Kokkos::View<long long, Space>("tumble::Walls::escape");
    lost = Kokkos::View<unsigned long long, Space>("tumble::Walls::lost");
    reset_escape();
  }
  void reset_escape() { Kokkos::deep_copy(escape, no_escape); }
  std::size_t bytes() const {
    return history.extent(0) * 3 * sizeof(StateReal) + tags.extent(0) * sizeof(Tags) +
           drive.extent(0) * sizeof(double) + candidates.extent(0) * sizeof(unsigned);
  }
  long lost_count() const {
    unsigned long long l = 0;
    Kokkos::deep_copy(l, lost);
    return static_cast<long>(l);
  }

  // The history as the named host array "wall_history" ([n * walls][3],
  // one row per particle and wall, zeros where none) of checkpoints, and
  // back; restore throws std::runtime_error on a size that does not match
  // the case.
  // The drive torques travel too ("wall_drive_torque", [n][1]), so that a
  // resumed run's first sample reports them as the uninterrupted run does;
  // a checkpoint without them (before 2026-12-15) restores zeros.
  void save(StateArrays& out, int n, int walls) const {
    const auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), history);
    const auto g = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), tags);
    NamedTable<double>& t = out.reals["wall_history"];
    t.cols = 3;
    t.values.assign(3 * std::size_t(n) * walls, 0.0);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < slot_count; ++j) {
        const int tag = slot_tag(g(i), j);
        if (tag == 0) continue;
        for (int c = 0; c < 3; ++c) t.values[3 * (std::size_t(i) * walls + tag - 1) + c] = h(std::size_t(i) * slot_count + j, c);
      }
    const auto d = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), drive);
    NamedTable<double>& td = out.reals["wall_drive_torque"];
    td.cols = 1;
    td.values.assign(d.data(), d.data() + std::size_t(n));
  }
  // A row of zeros needs no slot (zero is what a free slot starts at). A
  // file with more non-zero rows for one particle than it has slots (not
  // written by this version) keeps the first ones, and the rest count as lost.
  void restore(const StateArrays& in, int n, int walls) {
    const auto& values = in.real("wall_history", std::size_t(n) * walls, 3).values;
    auto h = Kokkos::create_mirror_view(history);
    auto g = Kokkos::create_mirror_view(tags);
    Kokkos::deep_copy(g, Tags(0));  // every slot free, as when the file holds none
    unsigned long long dropped = 0;
    for (int i = 0; i < n && !values.empty(); ++i) {
      Tags packed = 0;
      int j = 0;
      for (int k = 0; k < walls; ++k) {
        const double* row = values.data() + 3 * (std::size_t(i) * walls + k);
        if (row[0] == 0.0 && row[1] == 0.0 && row[2] == 0.0) continue;
        if (j == slot_count) {
          ++dropped;
          continue;
        }
        for (int c = 0; c < 3; ++c) h(std::size_t(i) * slot_count + j, c) = static_cast<StateReal>(row[c]);
        packed |= Tags(k + 1) << (16 * j);
        ++j;
      }
      g(i) = packed;
    }
    Kokkos::deep_copy(history, h);
    Kokkos::deep_copy(tags, g);
    Kokkos::deep_copy(lost, dropped);
    Kokkos::deep_copy(drive, 0.0);
    if (in.reals.count("wall_drive_torque") == 0) return;
    const auto& torques = in.real("wall_drive_torque", std::size_t(n), 1).values;
    auto d = Kokkos::create_mirror_view(drive);
    std::copy(torques.begin(), torques.end(), d.data());
    Kokkos::deep_copy(drive, d);
  }
};

// The wall contacts of one particle, or of some of its walls: a reduction
// value across the vector lanes that share a particle on a GPU (Kokkos joins
// it with += and starts it default-constructed).
struct WallSum {
  Vec3 force{0.0, 0.0, 0.0};
  Vec3 torque{0.0, 0.0, 0.0};
  double rolling = 0.0;
  double drive = 0.0;  // torque of the turning walls on the particle about the rotation axis
  KOKKOS_INLINE_FUNCTION WallSum& operator+=(const WallSum& o) {
    force += o.force;
    torque += o.torque;
    rolling += o.rolling;
    drive += o.drive;
    return *this;
  }
  KOKKOS_INLINE_FUNCTION void operator+=(const volatile WallSum& o) volatile {
    force.x += o.force.x;
    force.y += o.force.y;
    force.z += o.force.z;
    torque.x += o.torque.x;
    torque.y += o.torque.y;
    torque.z += o.torque.z;
    rolling += o.rolling;
    drive += o.drive;
  }
};

// Everything a kernel needs to evaluate the wall contacts of one particle.
template <class Space>
struct WallContactSum {
  ParticleState<Space> p;
  Kokkos::View<WallSpec*, Space> specs;
  Kokkos::View<int*, Space> band_slot;
  Kokkos::View<BandNode*, Space> band_nodes;
  typename WallContacts<Space>::History hist;
  Kokkos::View<Tags*, Space> tags;
  Kokkos::View<unsigned long long, Space> lost;
  Kokkos::View<laws::PairParams*, Space> params;
  Kokkos::View<long long, Space> escape;
  Kokkos::View<double*, Space> drive;
  Kokkos::View<unsigned*, Space> candidates;
  ContactLogView<Space> log;  // per slot i * nw + k (contacts/contact_log.hpp); empty: not kept
  BodyMotion body;
  double dt;
  int nw, nwm, ns;  // walls, wall materials, history slots per particle
  // Only the walls of a particle's candidate mask are evaluated (the
  // others cannot touch it, walls/wall_candidates.hpp); a kept log needs
  // every wall's row, so it evaluates all.
  bool masked;

  WallContactSum(const ParticleState<Space>& state, const WallSet<Space>& walls, const WallContacts<Space>& contacts,
                 const BodyMotion& motion, double step, const ContactLogView<Space>& wall_log = {})
      : p(state), specs(walls.specs), band_slot(walls.band_slot), band_nodes(walls.band_nodes),
        hist(contacts.history), tags(contacts.tags), lost(contacts.lost), params(contacts.params),
        escape(contacts.escape), drive(contacts.drive), candidates(contacts.candidates), log(wall_log), body(motion),
        dt(step), nw(walls.count), nwm(contacts.wall_materials), ns(contacts.slot_count),
        masked(contacts.use_candidates && wall_log.extent(0) == 0 && walls.count <= WallContacts<Space>::max_masked_walls) {}

  // Particle i's walls to evaluate: its mask, or every bit; wall k is
  // evaluated when evaluated(mask_of(i), k) (beyond the mask's 32 bits,
  // only in an unmasked case, always).
  KOKKOS_INLINE_FUNCTION unsigned mask_of(int i) const { return masked ? candidates(i) : ~0u; }
  KOKKOS_INLINE_FUNCTION static bool evaluated(unsigned bits, int k) { return k >= 32 || ((bits >> k) & 1u) != 0; }

  // The slot of particle i that holds wall k's history in the tags `was`
  // (read once per particle, before its walls), or -1.
  KOKKOS_INLINE_FUNCTION int slot_of(Tags was, int k) const {
    if (was == 0) return -1;  // most particles touch no wall: one test for all their walls
    for (int j = 0; j < ns; ++j)
      if (slot_tag(was, j) == k + 1) return j;
    return -1;
  }

  // Wall k no longer touches particle i: its slot, if it had one, is freed.
  // Only wall k's lane changes a slot tagged k, so the bits are cleared
  // without a compare-and-swap.
  KOKKOS_INLINE_FUNCTION void release(int i, int k, Tags was) const {
    const int j = slot_of(was, k);
    if (j >= 0) Kokkos::atomic_fetch_and(&tags(i), ~(Tags(0xFFFF) << (16 * j)));
  }

  // A free slot of particle i for wall k, taken by compare-and-swap, as
  // other lanes may be taking or freeing slots of the same particle; -1
  // (and one more lost contact) when every slot is taken. Starts from the
  // tags read before the walls (`was`); a failed swap returns the word as
  // it is now.
  KOKKOS_INLINE_FUNCTION int claim(int i, int k, Tags was) const {
    Tags now = was;
    for (;;) {
      int j = 0;
      while (j < ns && slot_tag(now, j) != 0) ++j;
      if (j == ns) {
        Kokkos::atomic_increment(&lost());
        return -1;
      }
      const Tags want = now | (Tags(k + 1) << (16 * j));
      const Tags seen = Kokkos::atomic_compare_exchange(&tags(i), now, want);
      if (seen == now) return j;
      now = seen;
    }
  }

  // Particle i's slot tags, read once before its walls are evaluated.
  KOKKOS_INLINE_FUNCTION Tags tags_before(int i) const { return tags(i); }

  // Every wall of particle i, in order (with masks, its candidates in
  // order: the others would add nothing). One loop for both, so that
  // add_wall is inlined once. (With the masks ptxas gives the GPU's contact
  // kernel 132 registers either way; contacts/pair_entry.hpp's RowPolicy
  // bounds it to 128.)
  KOKKOS_INLINE_FUNCTION WallSum operator()(int i) const {
    WallSum sum;
    const unsigned bits = mask_of(i);
    if (bits != 0) {
      const Tags was = tags_before(i);
      const Vec3 xi = load3(p.pos, i);
      const double r = p.pos(i, 3);
      for (int k = 0; k < nw; ++k)
        if (evaluated(bits, k)) add_wall(i, k, was, xi, r, sum);
    }
    finish(i, sum);
    return sum;
  }

  // Once all of particle i's walls are in `sum` (on a GPU, from every lane):
  // the drive torque is stored.
  KOKKOS_INLINE_FUNCTION void finish(int i, const WallSum& sum) const { drive(i) = sum.drive; }

  // Wall k of particle i (centre xi, radius r), added to `sum`; `was` is
  // tags_before(i). Walls are independent of each other (own slot, own log
  // row, slots claimed atomically), so the lanes of a GPU kernel may take
  // them in any split.
  // Forced inline: as a plain inline function the CPU compiler called it
  // once per wall, and the walls alone took 35 % longer (tote_small with
  // planes, 2 threads, 2026-12-17; benchmarks/RESULTS.md).
  KOKKOS_FORCEINLINE_FUNCTION void add_wall(int i, int k, Tags was, Vec3 xi, double r, WallSum& sum) const {
    log_no_contact(log, i * nw + k);  // overwritten below if it touches
    const WallSpec& w = specs(k);
    const Vec3 xb = w.rotating ? transpose_times(body.rotation, xi - body.centre) + body.centre : xi;
    double phi;
    Vec3 grad;
    if (w.kind == WallKind::plane) {
      phi = dot(xb - w.point, w.normal);
      grad = w.normal;
    } else if (w.kind == WallKind::box || w.kind == WallKind::cylinder) {
      // Cheap rejection first: farther from the centre than the solid's
      // reach plus the radius cannot touch it.
      const double reach = w.reach + r;
      if (norm2(xb - w.point) > reach * reach) {
        release(i, k, was);
        return;
      }
      const SolidDistance s = w.kind == WallKind::box
                                  ? box_distance(xb, w.point, w.normal, w.side, w.half)
                                  : cylinder_distance(xb, w.point, w.normal, w.side, w.half[0], w.half[1]);
      phi = s.phi;
      grad = s.gradient;
    } else {
      const geometry::GridCell cell = geometry::locate_cell(w.grid, xb);
      const int slot = cell.inside ? band_slot(w.slot_offset + band_block_of(w.blocks, cell)) : band_far;
      if (!cell.inside || slot == band_solid) {
        // Outside the node box (lost, if the grid contains), or behind the surface.
        if (slot == band_solid || w.containment)
          Kokkos::atomic_fetch_min(&escape(), static_cast<long long>(p.id(i)) * nw + k);
        release(i, k, was);
        return;
      }
      if (slot == band_far) {
        release(i, k, was);  // far from this wall: no contact, and on its free side
        return;
      }
      const auto s = sample_band_block(cell, band_nodes.data() + std::size_t(slot) * band_block_nodes);
      phi = s.phi;
      grad = s.gradient;
    }
    if (phi < 0.0) Kokkos::atomic_fetch_min(&escape(), static_cast<long long>(p.id(i)) * nw + k);
    const double overlap = r - phi;
    const double g2 = norm2(grad);
    if (overlap <= 0.0 || !(g2 > 0.0)) {
      release(i, k, was);
      return;
    }
    const Vec3 g_lab = w.rotating ? body.rotation * grad : grad;
    laws::ContactGeometry c;
    c.normal = (-1.0 / std::sqrt(g2)) * g_lab;  // towards the wall
    c.overlap = overlap;
    const Vec3 surface = xi + phi * c.normal;
    const Vec3 v_wall = w.rotating ? body.omega * cross(body.axis, surface - body.centre) : Vec3{0.0, 0.0, 0.0};
    c.velocity = load3(p.vel, i) + cross(load3(p.spin, i), r * c.normal) - v_wall;
    c.r_eff = r;
    c.m_eff = 1.0 / p.vel(i, 3);
    c.lever = r;
    c.radius = r;
    // The overlap before this step's drift, from the approach speed: exact
    // for a plane at rest, first order in dt for a turning grid wall.
    c.overlap_before = overlap - dt * dot(c.velocity, c.normal);
    int j = slot_of(was, k);
    using R = LawReal;  // the law's precision (core/precision.hpp)
    Vec3T<R> delta_t = j >= 0 ? load3<R>(hist, i * ns + j) : Vec3T<R>{0, 0, 0};
    const int material = static_cast<int>(p.spin(i, 3));
    const laws::LawGeometry law_c = laws::in_precision<R>(c);
    const auto res = laws::contact_response(params(material * nwm + w.material), law_c, dt, delta_t);
    if (j < 0) j = claim(i, k, was);
    if (j >= 0) store3(hist, i * ns + j, delta_t);
    log_contact(log, i * nw + k, law_c, res);
    const Vec3 force = vec_cast<double>(res.force), torque = vec_cast<double>(res.torque);
    sum.force += force;
    sum.torque += torque;
    sum.rolling += res.rolling;
    // About the axis through the centre c: the force acts at the contact,
    // (x_c - c) x F = (x_i - c) x F + (x_c - x_i) x F, and res.torque is
    // the second term plus the rolling couple.
    if (w.rotating) sum.drive += dot(cross(xi - body.centre, force) + torque, body.axis);
  }

};

// Adds the wall contacts to the force, torque and rolling already set.
template <class Space>
void compute_wall_forces(const ParticleState<Space>& p, const WallSet<Space>& walls, WallContacts<Space>& contacts,
                         const BodyMotion& body, double dt) {
  if (walls.count == 0) return;
  const WallContactSum<Space> walls_of(p, walls, contacts, body, dt);
  Kokkos::parallel_for(
      "tumble::Walls::forces", Kokkos::RangePolicy<Space>(0, p.n), KOKKOS_LAMBDA(int i) {
        const WallSum s = walls_of(i);
        store3(p.load, i, load3(p.load, i) + s.force);
        store3(p.torque, i, load3(p.torque, i) + s.torque);
        p.load(i, 3) += s.rolling;
      });
}

// Re-orders the wall history with the particles (new index a = old
// order(a)), in place through the particles' scratch (a slot at a time:
// a slot's rows are 3 numbers), with no allocation once the scratch holds
// a row a particle (particles/particle_state).
template <class Space>
void permute_wall_history(const WallContacts<Space>& contacts, const Kokkos::View<int*, Space>& order,
                          PermuteScratch<Space>& scratch) {
  const int ns = contacts.slot_count;
  if (ns == 0) return;
  const int n = static_cast<int>(order.extent(0));
  reserve_permute_scratch(scratch, n);
  for (int j = 0; j < ns; ++j) permute_rows_in_place(contacts.history, order, n, 3, j, ns, scratch);
  permute_rows_in_place(contacts.tags, order, n, 1, 0, 1, scratch);
}

}  // namespace tumble
