// walls/wall_forces: contacts of every particle with every wall, through the
// same law as particle-particle (a wall is a body of infinite radius and
// mass: R* = R_i, m* = m_i). One history slot per particle and wall, and
// per particle a mask of the slots that may hold a non-zero history: a
// particle touches one to three of the study's 11 walls, and clearing the
// other slots at every step wrote 264 bytes per particle and step for
// nothing. A slot whose bit is clear holds zeros, so it is neither read
// nor cleared; the results are bitwise those of clearing every slot.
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

template <class Space>
struct WallContacts {
  // Tangential history per particle and wall, in the state's precision (core/precision.hpp).
  using History = Kokkos::View<StateReal* [3], Kokkos::LayoutRight, Space>;
  History history;  // [i * walls + k]
  // Bit k of touched(i) clear: history slot (i, k) holds zeros. A set bit
  // promises nothing, so `all_touched` is always safe (after a restore).
  Kokkos::View<std::uint32_t*, Space> touched;
  Kokkos::View<laws::PairParams*, Space> params;  // [particle material * wall materials + wall material]
  int wall_materials = 0;
  Kokkos::View<long long, Space> escape;          // lowest id * walls + wall that escaped; no_escape if none
  static constexpr long long no_escape = LLONG_MAX;
  // Per particle, from the last force evaluation: the torque about the
  // rotation axis (axis component, N m) that the turning walls exert on it;
  // summed, the torque the drive must supply to keep the body turning
  // (the particles push back on the walls with the opposite torque).
  Kokkos::View<double*, Space> drive;

  void reset_escape() { Kokkos::deep_copy(escape, no_escape); }
  void all_touched() { Kokkos::deep_copy(touched, ~std::uint32_t(0)); }
  // Up to this many walls the mask is kept; beyond, every slot is treated as touched.
  static constexpr int masked_walls = 32;

  // The history as the named host array "wall_history" ([n * walls][3]) of
  // checkpoints, and back; restore throws std::runtime_error on a size that
  // does not match the case.
  // The drive torques travel too ("wall_drive_torque", [n][1]), so that a
  // resumed run's first sample reports them as the uninterrupted run does;
  // a checkpoint without them (before 2026-12-15) restores zeros.
  void save(StateArrays& out, int n, int walls) const {
    const auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), history);
    NamedTable<double>& t = out.reals["wall_history"];
    t.cols = 3;
    t.values.assign(h.data(), h.data() + 3 * std::size_t(n) * walls);
    const auto d = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), drive);
    NamedTable<double>& td = out.reals["wall_drive_torque"];
    td.cols = 1;
    td.values.assign(d.data(), d.data() + std::size_t(n));
  }
  void restore(const StateArrays& in, int n, int walls) {
    const auto& values = in.real("wall_history", std::size_t(n) * walls, 3).values;
    if (!values.empty()) {
      auto h = Kokkos::create_mirror_view(history);
      std::copy(values.begin(), values.end(), h.data());
      Kokkos::deep_copy(history, h);
    }
    all_touched();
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
// it with += and starts it default-constructed), so the touched bits are
// joined too.
struct WallSum {
  Vec3 force{0.0, 0.0, 0.0};
  Vec3 torque{0.0, 0.0, 0.0};
  double rolling = 0.0;
  double drive = 0.0;       // torque of the turning walls on the particle about the rotation axis
  std::uint32_t touched = 0;  // bit k: wall k touches (its history slot is now non-zero)
  KOKKOS_INLINE_FUNCTION WallSum& operator+=(const WallSum& o) {
    force += o.force;
    torque += o.torque;
    rolling += o.rolling;
    drive += o.drive;
    touched |= o.touched;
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
    touched |= o.touched;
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
  Kokkos::View<std::uint32_t*, Space> touched;
  Kokkos::View<laws::PairParams*, Space> params;
  Kokkos::View<long long, Space> escape;
  Kokkos::View<double*, Space> drive;
  ContactLogView<Space> log;  // per slot i * nw + k (contacts/contact_log.hpp); empty: not kept
  BodyMotion body;
  double dt;
  int nw, nwm;

  WallContactSum(const ParticleState<Space>& state, const WallSet<Space>& walls, const WallContacts<Space>& contacts,
                 const BodyMotion& motion, double step, const ContactLogView<Space>& wall_log = {})
      : p(state), specs(walls.specs), band_slot(walls.band_slot), band_nodes(walls.band_nodes),
        hist(contacts.history), touched(contacts.touched), params(contacts.params), escape(contacts.escape),
        drive(contacts.drive), log(wall_log), body(motion), dt(step), nw(walls.count), nwm(contacts.wall_materials) {}

  // Clears slot (i, k) unless its bit in `was` says it already holds zeros.
  KOKKOS_INLINE_FUNCTION void clear(int i, int k, std::uint32_t was) const {
    if (was & (std::uint32_t(1) << (k & 31)))
      hist(i * nw + k, 0) = hist(i * nw + k, 1) = hist(i * nw + k, 2) = 0.0;
  }

  // The mask of particle i's slots that may hold a non-zero history, read
  // once per particle before its walls are evaluated (all set above
  // masked_walls walls).
  KOKKOS_INLINE_FUNCTION std::uint32_t touched_before(int i) const {
    return nw <= WallContacts<Space>::masked_walls ? touched(i) : ~std::uint32_t(0);
  }

  // Every wall of particle i, in order.
  KOKKOS_INLINE_FUNCTION WallSum operator()(int i) const {
    WallSum sum;
    const std::uint32_t was = touched_before(i);
    const Vec3 xi = load3(p.pos, i);
    const double r = p.pos(i, 3);
    for (int k = 0; k < nw; ++k) add_wall(i, k, was, xi, r, sum);
    finish(i, was, sum);
    return sum;
  }

  // Once all of particle i's walls are in `sum` (on a GPU, from every lane):
  // the new mask and the drive torque are stored.
  KOKKOS_INLINE_FUNCTION void finish(int i, std::uint32_t was, const WallSum& sum) const {
    if (nw <= WallContacts<Space>::masked_walls && sum.touched != was) touched(i) = sum.touched;
    drive(i) = sum.drive;
  }

  // Wall k of particle i (centre xi, radius r), added to `sum`; `was` is
  // touched_before(i). Walls are independent of each other (own slot, own
  // log row), so the lanes of a GPU kernel may take them in any split.
  // Forced inline: as a plain inline function the CPU compiler called it
  // once per wall, and the walls alone took 35 % longer (tote_small with
  // planes, 2 threads, 2026-12-17; benchmarks/RESULTS.md).
  KOKKOS_FORCEINLINE_FUNCTION void add_wall(int i, int k, std::uint32_t was, Vec3 xi, double r, WallSum& sum) const {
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
        clear(i, k, was);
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
        clear(i, k, was);
        return;
      }
      if (slot == band_far) {
        clear(i, k, was);  // far from this wall: no contact, and on its free side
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
      clear(i, k, was);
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
    const std::uint32_t bit = std::uint32_t(1) << (k & 31);
    Vec3 delta_t = (was & bit) ? load3(hist, i * nw + k) : Vec3{0.0, 0.0, 0.0};
    const int material = static_cast<int>(p.spin(i, 3));
    const auto res = laws::contact_response(params(material * nwm + w.material), c, dt, delta_t);
    store3(hist, i * nw + k, delta_t);
    log_contact(log, i * nw + k, c, res);
    sum.touched |= bit;
    sum.force += res.force;
    sum.torque += res.torque;
    sum.rolling += res.rolling;
    // About the axis through the centre c: the force acts at the contact,
    // (x_c - c) x F = (x_i - c) x F + (x_c - x_i) x F, and res.torque is
    // the second term plus the rolling couple.
    if (w.rotating) sum.drive += dot(cross(xi - body.centre, res.force) + res.torque, body.axis);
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

// Re-orders the wall history with the particles (new index a = old order(a)).
template <class Space>
void permute_wall_history(WallContacts<Space>& contacts, int walls, const Kokkos::View<int*, Space>& order) {
  if (walls == 0) return;
  typename WallContacts<Space>::History next("tumble::Walls::history", contacts.history.extent(0));
  const auto old = contacts.history;
  Kokkos::parallel_for(
      "tumble::Walls::permute_history", Kokkos::RangePolicy<Space>(0, static_cast<int>(order.extent(0))),
      KOKKOS_LAMBDA(int a) {
        for (int k = 0; k < walls; ++k)
          for (int c = 0; c < 3; ++c) next(a * walls + k, c) = old(order(a) * walls + k, c);
      });
  contacts.history = next;
  Kokkos::View<std::uint32_t*, Space> moved("tumble::Walls::touched", contacts.touched.extent(0));
  const auto was = contacts.touched;
  Kokkos::parallel_for(
      "tumble::Walls::permute_touched", Kokkos::RangePolicy<Space>(0, static_cast<int>(order.extent(0))),
      KOKKOS_LAMBDA(int a) { moved(a) = was(order(a)); });
  contacts.touched = moved;
}

}  // namespace tumble
