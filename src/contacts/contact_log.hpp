// contacts/contact_log: the per-contact results of the last force
// evaluation, kept only when the model asks for them (Model::record_contacts:
// the explicit cases' contacts.csv and the trajectory's overlap column).
// Why in the force kernels themselves and not a separate pass afterwards:
// the law updates the tangential history as it evaluates it, and the damping
// uses the half-step velocities of the evaluation; a later pass would see
// neither. Each evaluated entry (pair list entry, or particle-wall slot
// i * walls + k) overwrites its row, so after any step the log is that of
// the evaluation the particles' forces came from, whatever batches, stale
// lists and rebuilds happened in between. An empty view (extent 0) turns
// logging off; the kernels then test one extent per entry.
#pragma once
#include <Kokkos_Core.hpp>

#include "core/vec3.hpp"
#include "laws/hertz_mindlin.hpp"

namespace tumble {

// One row: the contact seen from the row's particle (the list row's, or the
// particle of a wall slot).
// (An enum, not static constexpr members: View indices are taken by
// reference, which device code cannot do with a host-side static.)
struct ContactLogColumns {
  enum : int {
    touching = 0,      // 1: in contact at that evaluation; 0: the rest of the row is stale
    overlap = 1,       // m
    normal_force = 2,  // clipped total normal force magnitude |F_n|, N
    tangential = 3,    // F_t on the row's particle (3), N
    normal = 6,        // unit normal from the row's particle towards the other body (3)
    count = 9
  };
};

template <class Space>
using ContactLogView = Kokkos::View<double* [ContactLogColumns::count], Kokkos::LayoutRight, Space>;

// Row `row` of `log`: in contact, with geometry g and response r.
template <class Log, class R>
KOKKOS_INLINE_FUNCTION void log_contact(const Log& log, int row, const laws::ContactGeometryT<R>& g,
                                        const laws::ContactResponseT<R>& r) {
  if (log.extent(0) == 0) return;
  using C = ContactLogColumns;
  // F = F_t - |F_n| n (laws/hertz_mindlin.hpp), so F_t = F + |F_n| n.
  const Vec3T<R> f_t = r.force + r.normal * g.normal;
  log(row, C::touching) = 1.0;
  log(row, C::overlap) = g.overlap;
  log(row, C::normal_force) = r.normal;
  log(row, C::tangential + 0) = f_t.x;
  log(row, C::tangential + 1) = f_t.y;
  log(row, C::tangential + 2) = f_t.z;
  log(row, C::normal + 0) = g.normal.x;
  log(row, C::normal + 1) = g.normal.y;
  log(row, C::normal + 2) = g.normal.z;
}

// Row `row` of `log`: not in contact at this evaluation.
template <class Log>
KOKKOS_INLINE_FUNCTION void log_no_contact(const Log& log, int row) {
  if (log.extent(0) != 0) log(row, ContactLogColumns::touching) = 0.0;
}

// The pair kernels without a log: a type of its own, so that the kernels of
// a run that keeps none (every blender run) are compiled without the log's
// stores (measured: with them inline the CPU pair kernel was 10 % slower
// although they never ran; benchmarks/RESULTS.md). The CPU backends only:
// a GPU runs the logged kernel with an empty log (contacts/pair_forces.hpp
// says why).
struct NoContactLog {};
template <class R>
KOKKOS_INLINE_FUNCTION void log_contact(const NoContactLog&, int, const laws::ContactGeometryT<R>&,
                                        const laws::ContactResponseT<R>&) {}
KOKKOS_INLINE_FUNCTION void log_no_contact(const NoContactLog&, int) {}

// The simulation's two logs: pairs by list entry, walls by i * walls + k.
template <class Space>
struct ContactLog {
  ContactLogView<Space> pairs, walls;
  bool valid = false;  // false until a force evaluation filled it (a restore empties it)
};

}  // namespace tumble
