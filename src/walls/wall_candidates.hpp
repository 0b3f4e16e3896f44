// walls/wall_candidates: the walls each particle can touch while the
// neighbour list lasts, marked when the list is built, so that the contact
// kernels evaluate only those walls instead of every wall for every
// particle at every step. Why: in the study's tote (10 face planes and the
// baffle) most particles lie inside the bed and touch no wall, yet each
// evaluated all 11 walls a step. With the masks a bead evaluates 1.04 of
// them, the contact kernel took 114 us a step instead of 119, and the study
// case ran 4-6 % faster in double (H200, 2026-12-25, benchmarks/RESULTS.md).
//
// Exact, not approximate: wall k is left out for particle i only when no
// position the particle and the wall can reach before the next rebuild
// brings them into contact. Two bounds make that sure.
//  - The particle: the list is rebuilt before any force is computed with a
//    particle more than half the skin from its build position x0
//    (integration/velocity_verlet, DisplacementCheck).
//  - The wall: a rotating wall is queried at x_b = R(t)^T (x - c) + c, and
//    |x_b(t) - x_b,0| <= |x(t) - x0| + |angle(t) - angle0| rho, with rho
//    the largest distance of a build position from the rotation axis.
//    Before a force evaluation whose body angle is more than `allowance`
//    (half the skin) over rho from the masks' angle, the Simulation marks
//    the masks again from the same build positions at that angle
//    (integration/simulation_impl, compute_forces_at). Marking changes no
//    force, so when it happens never changes the run; the list is not
//    rebuilt for it.
// So the body-frame point of every force evaluation stays within
// margin = skin of the point the masks were made at, and a wall is a
// candidate unless that point is provably farther than radius + margin
// from it: a plane by its distance; a box or a cylinder by its exact
// (1-Lipschitz) distance; a grid when its block of the narrow band and
// the 26 blocks around it are all far (every node farther than the band
// width, walls/grid_band.hpp; the table WallSet::band_deep_far, made once
// on the host), which covers every point within one block side (4 grid
// cells, more than the margin for the study's grids; a grid whose blocks
// are smaller than the margin is always a candidate). A wall
// left out would have given no force and no escape, and releases its
// history slot here, as its first evaluation would have: the forces are
// bitwise those of evaluating every wall, and a resumed run, which makes
// its masks at its first force evaluation (after it has set its rotation
// again: freeing slots is right only at an angle the forces are then
// evaluated at), continues bit for bit
// (tests/blender/wall_candidates_test).
//
// One bit per wall in an unsigned word: a case with more than 32 walls
// evaluates every wall. A kept contact log also evaluates every wall (its
// rows say "no contact" for each wall of each particle).
#pragma once
#include <Kokkos_Core.hpp>
#include <cmath>

#include "particles/particle_state.hpp"
#include "walls/grid_band.hpp"
#include "walls/solid_walls.hpp"
#include "walls/wall_forces.hpp"
#include "walls/walls.hpp"

namespace tumble {

// What the run loop keeps about the masks (WallContacts::candidates hold
// them): the body angle they were made at, the reach rho, and how far the
// walls may turn from there.
struct WallSweep {
  double angle = 0.0;      // body angle the masks were made at (rad)
  double rho = 0.0;        // largest distance of a build position from the rotation axis (m)
  double allowance = 0.0;  // allowed: |angle(t) - angle| rho <= allowance (m)
  // The body-frame distance a wall point at rho moves turning from the
  // masks' angle to `a` (an upper bound: the chord is shorter than the arc).
  double sweep_to(double a) const { return std::fabs(a - angle) * rho; }
};

// True when wall w can touch a sphere of radius r whose body-frame centre
// stays within `margin` of xb; conservative (true when unsure). A grid is
// out of reach when the point's block is deep-far (WallSet::band_deep_far:
// it and its 26 neighbours far) and the margin is less than a block side.
template <class Space>
KOKKOS_INLINE_FUNCTION bool wall_within_reach(const WallSpec& w, const Kokkos::View<unsigned char*, Space>& deep_far,
                                              Vec3 xb, double r, double margin) {
  if (w.kind == WallKind::plane) {
    // |normal| times the move bounds the change of phi (the kernel divides by |normal|).
    return dot(xb - w.point, w.normal) < r + margin * norm(w.normal);
  }
  if (w.kind == WallKind::box || w.kind == WallKind::cylinder) {
    const double reach = w.reach + r + margin;
    if (norm2(xb - w.point) > reach * reach) return false;
    const SolidDistance s = w.kind == WallKind::box ? box_distance(xb, w.point, w.normal, w.side, w.half)
                                                    : cylinder_distance(xb, w.point, w.normal, w.side, w.half[0], w.half[1]);
    return s.phi < r + margin;
  }
  if (!(margin < 0.99 * band_block_cells * w.grid.spacing)) return true;
  const geometry::GridCell cell = geometry::locate_cell(w.grid, xb);
  if (!cell.inside) return true;
  if (w.containment) {
    // Leaving a containment grid's node box is an escape: keep it when the
    // box is near (the last block may reach past the box).
    const double lo[3] = {xb.x - w.grid.origin[0], xb.y - w.grid.origin[1], xb.z - w.grid.origin[2]};
    for (int a = 0; a < 3; ++a)
      if (!(lo[a] > margin && (w.grid.n[a] - 1) * w.grid.spacing - lo[a] > margin)) return true;
  }
  return deep_far(w.slot_offset + band_block_of(w.blocks, cell)) == 0;
}

// The distance of x from the rotation axis of `body`.
KOKKOS_INLINE_FUNCTION double distance_from_axis(Vec3 x, const BodyMotion& body) {
  const Vec3 d = x - body.centre;
  return norm(d - dot(d, body.axis) * body.axis);
}

// The largest distance from the rotation axis of a point in the box
// [lo, hi]: at a corner (the distance from a line is convex). Bounds rho
// from the particles' box, which the cell grid measured at the build.
inline double box_reach(const double lo[3], const double hi[3], const BodyMotion& body) {
  double far = 0.0;
  for (int c = 0; c < 8; ++c) {
    far = std::fmax(far, distance_from_axis({(c & 1) ? hi[0] : lo[0], (c & 2) ? hi[1] : lo[1], (c & 4) ? hi[2] : lo[2]}, body));
  }
  return far;
}

// Marks every particle's candidate walls from the list's build positions
// x0 with the body at `body`, and frees the history slots of the walls left
// out. `margin` as above. Does nothing once `stale` is set: a step of the
// batch found the list stale, the positions may be past the bound, and the
// rebuild marks them anew. Only for cases of at most
// WallContacts::max_masked_walls walls.
template <class Space>
void mark_wall_candidates(const ParticleState<Space>& p, const Kokkos::View<double* [3], Kokkos::LayoutRight, Space>& x0,
                          const Kokkos::View<int, Space>& stale, const WallSet<Space>& walls,
                          const WallContacts<Space>& contacts, const BodyMotion& body, double margin) {
  const auto mask = contacts.candidates;
  const auto specs = walls.specs;
  const auto deep_far = walls.band_deep_far;
  const auto tags = contacts.tags;
  const int nw = walls.count, ns = contacts.slot_count;
  const auto pos = p.pos;
  Kokkos::parallel_for(
      "tumble::Walls::mark_candidates", Kokkos::RangePolicy<Space>(0, p.n), KOKKOS_LAMBDA(int i) {
        if (stale() != 0) return;
        const Vec3 x{x0(i, 0), x0(i, 1), x0(i, 2)};
        const double r = pos(i, 3);
        unsigned bits = 0;
        for (int k = 0; k < nw; ++k) {
          const WallSpec& w = specs(k);
          const Vec3 xb = w.rotating ? transpose_times(body.rotation, x - body.centre) + body.centre : x;
          if (wall_within_reach(w, deep_far, xb, r, margin)) bits |= 1u << k;
        }
        mask(i) = bits;
        // A wall left out touches nothing until the next marking: its slot
        // is freed now, as its next evaluation would free it.
        Tags t = tags(i);
        for (int j = 0; j < ns; ++j) {
          const int tag = slot_tag(t, j);
          if (tag != 0 && ((bits >> (tag - 1)) & 1u) == 0) t &= ~(Tags(0xFFFF) << (16 * j));
        }
        tags(i) = t;
      });
}

// rho: the largest distance of a build position from the rotation axis.
template <class Space>
double wall_sweep_reach(const Kokkos::View<double* [3], Kokkos::LayoutRight, Space>& x0, int n, const BodyMotion& body) {
  double rho = 0.0;
  Kokkos::parallel_reduce(
      "tumble::Walls::sweep_reach", Kokkos::RangePolicy<Space>(0, n),
      KOKKOS_LAMBDA(int i, double& far) {
        far = std::fmax(far, distance_from_axis({x0(i, 0), x0(i, 1), x0(i, 2)}, body));
      },
      Kokkos::Max<double>(rho));
  return std::fmax(rho, 0.0);  // the reduction starts from the lowest double
}

}  // namespace tumble
