// contacts/neighbour_list: the Verlet list of particle pairs closer than
// R_i + R_j + skin, in compressed rows (one row per particle, FULL list: the
// pair i-j appears in row i and in row j). Each entry carries the tangential
// history of that contact, seen from the row's particle.
//
// Why a full list: each particle then sums only its own forces, in a fixed
// order, with no atomics, so results are bitwise identical for any thread
// count (the contact law is odd under swapping the pair, so both rows hold
// exactly opposite histories). The atomic mode uses only the entries j > i
// ("owner" entries) and scatters to both particles.
//
// History is keyed by the pair's global ids: before each rebuild the old list
// is kept in id terms, and every new entry looks up its old row (row search,
// rows are short), so history survives rebuilds and particle re-ordering.
#pragma once
#include <Kokkos_Core.hpp>
#include <cstdint>
#include <utility>

#include "model/accumulation.hpp"
#include "contacts/cell_grid.hpp"
#include "particles/particle_state.hpp"

namespace tumble {

// Visits the candidate partners j of particle i (closer than R_i + R_j +
// skin) in a fixed order: neighbour cells by z, y, x offset, particles in a
// cell by index.
template <class Space>
struct CandidateScan {
  Kokkos::View<double* [3], Space> x;
  Kokkos::View<double*, Space> radius;
  double skin;
  CellGridShape g;
  Kokkos::View<int*, Space> start, members, cell_of;

  template <class Take>
  KOKKOS_INLINE_FUNCTION void operator()(int i, Take&& take) const {
    const int c = cell_of(i);
    const int cx = c % g.n[0], cy = (c / g.n[0]) % g.n[1], cz = c / (g.n[0] * g.n[1]);
    const double xi = x(i, 0), yi = x(i, 1), zi = x(i, 2), ri = radius(i);
    for (int dz = -1; dz <= 1; ++dz) {
      const int z = cz + dz;
      if (z < 0 || z >= g.n[2]) continue;
      for (int dy = -1; dy <= 1; ++dy) {
        const int y = cy + dy;
        if (y < 0 || y >= g.n[1]) continue;
        for (int dx = -1; dx <= 1; ++dx) {
          const int xx = cx + dx;
          if (xx < 0 || xx >= g.n[0]) continue;
          const int cell = xx + g.n[0] * (y + g.n[1] * z);
          for (int a = start(cell); a < start(cell + 1); ++a) {
            const int j = members(a);
            if (j == i) continue;
            const double ddx = x(j, 0) - xi, ddy = x(j, 1) - yi, ddz = x(j, 2) - zi;
            const double cut = ri + radius(j) + skin;
            if (ddx * ddx + ddy * ddy + ddz * ddz < cut * cut) take(j);
          }
        }
      }
    }
  }
};

template <class Space>
class NeighbourList {
 public:
  using Ints = Kokkos::View<int*, Space>;
  using Vectors = Kokkos::View<double* [3], Space>;

  Ints offsets;    // n + 1
  Ints partners;   // entries
  Vectors history; // tangential displacement per entry
  Vectors x_at_build;
  double skin = 0.0;
  int entries = 0;
  long builds = 0;

  // Largest squared displacement since the last build: the list stays valid
  // while every particle moved less than half the skin.
  bool needs_rebuild(const ParticleState<Space>& p) const {
    if (builds == 0 || static_cast<int>(x_at_build.extent(0)) != p.n) return true;
    const auto x = p.x;
    const auto x0 = x_at_build;
    double max2 = 0.0;
    Kokkos::parallel_reduce(
        "tumble::NeighbourList::displacement", Kokkos::RangePolicy<Space>(0, p.n),
        KOKKOS_LAMBDA(int i, double& m) {
          const double dx = x(i, 0) - x0(i, 0), dy = x(i, 1) - x0(i, 1), dz = x(i, 2) - x0(i, 2);
          const double d2 = dx * dx + dy * dy + dz * dz;
          m = d2 > m ? d2 : m;
        },
        Kokkos::Max<double>(max2));
    return 4.0 * max2 > skin * skin;
  }

  // Step 1 of a rebuild, before any re-ordering: remember the list by ids.
  void keep_for_transfer(const ParticleState<Space>& p) {
    old_.valid = builds > 0 && static_cast<int>(offsets.extent(0)) == p.n + 1;
    if (!old_.valid) return;
    const int n = p.n;
    // The current offsets and history become the kept ones by a swap (no
    // copy); only the partners' ids are written. Buffers grow by a fifth
    // when too small.
    std::swap(offsets, old_.offsets);
    std::swap(history, old_.history);
    if (static_cast<int>(old_.partner_id.extent(0)) < entries)
      old_.partner_id = Kokkos::View<std::int64_t*, Space>("tumble::NeighbourList::old_partner_id",
                                                           entries + entries / 5 + 64);
    if (static_cast<int>(old_.row_of_id.extent(0)) != n) old_.row_of_id = Ints("tumble::NeighbourList::old_row_of_id", n);
    const auto id = p.id;
    const auto part = partners;
    const auto pid = old_.partner_id;
    Kokkos::parallel_for(
        "tumble::NeighbourList::keep_ids", Kokkos::RangePolicy<Space>(0, entries),
        KOKKOS_LAMBDA(int e) { pid(e) = id(part(e)); });
    const auto row = old_.row_of_id;
    Kokkos::parallel_for(
        "tumble::NeighbourList::keep_rows", Kokkos::RangePolicy<Space>(0, n),
        KOKKOS_LAMBDA(int i) { row(id(i)) = i; });
  }

  // Step 2: the new list from a cell grid binned at the current positions;
  // history transferred from the kept list.
  void build(const ParticleState<Space>& p, const CellGrid<Space>& grid, Accumulation mode) {
    const int n = p.n;
    if (static_cast<int>(offsets.extent(0)) != n + 1) offsets = Ints("tumble::NeighbourList::offsets", n + 1);
    const auto off = offsets;
    const CandidateScan<Space> visit{p.x, p.radius, skin, grid.shape, grid.cell_start, grid.cell_particles,
                                     grid.cell_of};

    if (static_cast<int>(counts_.extent(0)) != n) counts_ = Ints("tumble::NeighbourList::counts", n);
    const Ints counts = counts_;
    Kokkos::parallel_for(
        "tumble::NeighbourList::count", Kokkos::RangePolicy<Space>(0, n), KOKKOS_LAMBDA(int i) {
          int count = 0;
          visit(i, [&](int) { ++count; });
          counts(i) = count;
        });
    int total = 0;
    Kokkos::parallel_scan(
        "tumble::NeighbourList::offsets", Kokkos::RangePolicy<Space>(0, n),
        KOKKOS_LAMBDA(int i, int& partial, bool final) {
          if (final) off(i) = partial;
          partial += counts(i);
          if (final && i == n - 1) off(n) = partial;
        },
        total);
    if (n == 0) Kokkos::deep_copy(offsets, 0);
    entries = total;
    if (static_cast<int>(partners.extent(0)) < total)
      partners = Ints("tumble::NeighbourList::partners", total + total / 5 + 64);
    if (static_cast<int>(history.extent(0)) < total)
      history = Vectors("tumble::NeighbourList::history", total + total / 5 + 64);
    const auto part = partners;
    Kokkos::parallel_for(
        "tumble::NeighbourList::fill", Kokkos::RangePolicy<Space>(0, n), KOKKOS_LAMBDA(int i) {
          int e = off(i);
          visit(i, [&](int j) { part(e++) = j; });
        });
    transfer_history(p, mode);
    if (static_cast<int>(x_at_build.extent(0)) != n) x_at_build = Vectors("tumble::NeighbourList::x_at_build", n);
    Kokkos::deep_copy(x_at_build, p.x);
    ++builds;
  }

  // Device memory held, the rebuild scratch included.
  std::size_t bytes() const {
    return (offsets.extent(0) + counts_.extent(0) + old_.offsets.extent(0) + old_.row_of_id.extent(0)) * sizeof(int) +
           partners.extent(0) * sizeof(int) + (history.extent(0) + old_.history.extent(0)) * 3 * sizeof(double) +
           x_at_build.extent(0) * 3 * sizeof(double) + old_.partner_id.extent(0) * sizeof(std::int64_t);
  }

  // Public only because CUDA lambdas may not live in private members.
  void transfer_history(const ParticleState<Space>& p, Accumulation mode) {
    const auto hist = history;
    const int n = p.n;
    if (!old_.valid) {
      Kokkos::deep_copy(hist, 0.0);
      return;
    }
    const auto off = offsets;
    const auto part = partners;
    const auto id = p.id;
    const auto ooff = old_.offsets;
    const auto opid = old_.partner_id;
    const auto ohist = old_.history;
    const auto orow = old_.row_of_id;
    const bool full = mode == Accumulation::deterministic;
    Kokkos::parallel_for(
        "tumble::NeighbourList::transfer_history", Kokkos::RangePolicy<Space>(0, n), KOKKOS_LAMBDA(int i) {
          const std::int64_t self = id(i);
          for (int e = off(i); e < off(i + 1); ++e) {
            const std::int64_t other = id(part(e));
            // In the atomic mode only the old owner entry (lower old index)
            // holds the history; seen from the other side it is negated.
            const int row_self = orow(self), row_other = orow(other);
            const bool from_self = full || row_self < row_other;
            const int row = from_self ? row_self : row_other;
            const std::int64_t key = from_self ? other : self;
            const double sign = from_self ? 1.0 : -1.0;
            double h0 = 0.0, h1 = 0.0, h2 = 0.0;
            for (int o = ooff(row); o < ooff(row + 1); ++o) {
              if (opid(o) == key) {
                h0 = sign * ohist(o, 0);
                h1 = sign * ohist(o, 1);
                h2 = sign * ohist(o, 2);
                break;
              }
            }
            hist(e, 0) = h0;
            hist(e, 1) = h1;
            hist(e, 2) = h2;
          }
        });
    // The kept history and ids are freed: holding them would cost about
    // 30 bytes per list entry (a third of the memory per particle) for a
    // saving of two allocations per rebuild.
    old_.valid = false;
    old_.history = Vectors();
    old_.partner_id = Kokkos::View<std::int64_t*, Space>();
  }
 private:
  Ints counts_;  // per-particle counts, kept between builds
  struct Kept {
    bool valid = false;
    Ints offsets;
    Kokkos::View<std::int64_t*, Space> partner_id;
    Vectors history;
    Ints row_of_id;
  } old_;

};

// Permutes every particle array: new index a holds old particle order(a).
// The new arrays are allocated here and the old ones freed: re-ordering is
// rare (every few list builds), and a permanent second copy would add about
// 170 bytes per particle.
template <class Space>
void permute_particles(ParticleState<Space>& p, const Kokkos::View<int*, Space>& order) {
  ParticleState<Space> q(p.n);
  const auto src = p;
  const auto dst = q;
  Kokkos::parallel_for(
      "tumble::particles::permute", Kokkos::RangePolicy<Space>(0, p.n), KOKKOS_LAMBDA(int a) {
        const int i = order(a);
        for (int k = 0; k < 3; ++k) {
          dst.x(a, k) = src.x(i, k);
          dst.v(a, k) = src.v(i, k);
          dst.w(a, k) = src.w(i, k);
          dst.force(a, k) = src.force(i, k);
          dst.torque(a, k) = src.torque(i, k);
        }
        dst.rolling(a) = src.rolling(i);
        dst.radius(a) = src.radius(i);
        dst.inv_mass(a) = src.inv_mass(i);
        dst.inv_inertia(a) = src.inv_inertia(i);
        dst.material(a) = src.material(i);
        dst.species(a) = src.species(i);
        dst.id(a) = src.id(i);
      });
  p = q;
}

}  // namespace tumble
