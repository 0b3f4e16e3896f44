// contacts/neighbour_list: the Verlet list of particle pairs closer than
// R_i + R_j + skin, in compressed rows (one row per particle), in one of two
// layouts (model/accumulation.hpp, PairList):
//  - HALF: the pair i-j appears once, in the row of the lower index, with
//    the tangential history seen from that particle. In the deterministic
//    mode a transposed index (partners_of: for each particle the entries
//    whose partner it is, in ascending entry order) lets each particle
//    gather the per-entry forces of contacts_pair_results in a fixed order:
//    the law is evaluated once per pair, with no atomics, and the sums are
//    still bitwise independent of the thread count.
//  - FULL: the pair appears in row i and in row j, each entry with the
//    history seen from its row's particle (the contact law is odd under
//    swapping the pair, so both rows hold exactly opposite histories). Each
//    particle evaluates and sums its own entries; twice the law
//    evaluations, but one kernel and no per-entry storage (the layout kept
//    for GPUs until the half list is measured there).
//
// History is keyed by the pair's global ids: before each rebuild the entries
// with a history are kept in id terms, and every new entry looks up its old
// row (row search, rows are short), so history survives rebuilds and
// particle re-ordering.
#pragma once
#include <Kokkos_Core.hpp>
#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "contacts/saved_list.hpp"
#include "model/accumulation.hpp"
#include "contacts/cell_grid.hpp"
#include "contacts/lane_policy.hpp"
#include "core/device_fill.hpp"
#include "particles/particle_state.hpp"
#include "particles/state_arrays.hpp"

namespace tumble {

// Visits the candidate partners j of particle i (closer than R_i + R_j +
// skin) in a fixed order: neighbour cells by z, y, x offset, particles in a
// cell by index.
template <class Space>
struct CandidateScan {
  typename ParticleState<Space>::Records pos;  // x, y, z, radius
  double skin;
  CellGridShape g;
  Kokkos::View<int*, Space> start, members, cell_of;

  template <class Take>
  KOKKOS_INLINE_FUNCTION void operator()(int i, Take&& take) const {
    const int c = cell_of(i);
    const int cx = c % g.n[0], cy = (c / g.n[0]) % g.n[1], cz = c / (g.n[0] * g.n[1]);
    const double xi = pos(i, 0), yi = pos(i, 1), zi = pos(i, 2), ri = pos(i, 3);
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
            const double ddx = pos(j, 0) - xi, ddy = pos(j, 1) - yi, ddz = pos(j, 2) - zi;
            const double cut = ri + pos(j, 3) + skin;
            if (ddx * ddx + ddy * ddy + ddz * ddz < cut * cut) take(j);
          }
        }
      }
    }
  }
};

// Writes row i's candidates (those above i only, for a half list) from
// part(first) on, in the scan's order.
template <class Space, class Partners>
KOKKOS_INLINE_FUNCTION void write_row(const CandidateScan<Space>& visit, int i, int first, bool only_higher,
                                      const Partners& part) {
  int e = first;
  visit(i, [&](int j) {
    if (!only_higher || j > i) part(e++) = j;
  });
}

// Whether entry e of a history table holds a history (any component not
// zero): the entries the rebuild keeps.
template <class History>
KOKKOS_INLINE_FUNCTION bool has_history(const History& h, int e) {
  return h(e, 0) != 0 || h(e, 1) != 0 || h(e, 2) != 0;
}

template <class Space>
class NeighbourList {
 public:
  using Ints = Kokkos::View<int*, Space>;
  using Vectors = Kokkos::View<double* [3], Kokkos::LayoutRight, Space>;
  // Contact histories in the state's precision (core/precision.hpp).
  using History = Kokkos::View<StateReal* [3], Kokkos::LayoutRight, Space>;
  // What one half-list entry contributes (contacts/pair_forces_half.hpp):
  // the force on the row's particle (3), n x F_t (3; times a particle's own
  // radius it is that particle's torque, for both), mu_r |F_n| (times the
  // radius: the rolling resistance), and one unused slot (64-byte rows).
  using Results = Kokkos::View<StateReal* [8], Kokkos::LayoutRight, Space>;

  // Vector lanes a row is shared among in the kernels that keep and
  // transfer the history at a rebuild: on a GPU the lanes of a warp then
  // read consecutive entries of one row (a thread a row read 32 rows' worth
  // of scattered entries at once); one on the CPU (each thread walks its
  // rows). Measured: benchmarks/RESULTS.md, 2026-12-22.
  static constexpr int history_lanes = runs_on_host<Space> ? 1 : 8;

  Ints offsets;     // n + 1
  Ints partners;    // entries (capacity may be larger)
  History history;  // tangential displacement per entry, seen from the row's particle
  Vectors x_at_build;
  Kokkos::View<int, Space> stale;  // 1 once a particle moved more than skin / 2 since the build
  // Half list, deterministic mode only: for particle j the entries e with
  // partners(e) == j are partner_entries(partner_offsets(j) ...
  // partner_offsets(j + 1)), ascending; results holds each entry's share.
  Ints partner_offsets, partner_entries;
  Results results;
  // Which entries of row i may hold a history (contacts/pair_entry.hpp,
  // TouchBits): bit r for the row's entry r < 32; an entry with its bit
  // clear holds a zero history (and, in a half list, zero results), so the
  // contact kernel neither writes zeros over it nor reads it. Entries past
  // the 32nd are always taken as holding one. Valid only while
  // `touched_known`: Simulation::evaluate_contacts sets it after a kernel that keeps the bits; a build, a
  // restore and any other writer of the history clear it, and the next
  // evaluation then takes every entry as holding one.
  Kokkos::View<unsigned*, Space> touched;
  bool touched_known = false;
  double skin = 0.0;
  int entries = 0;
  long builds = 0;
  bool half = false;        // the layout (set once, before the first build)
  bool transposed = false;  // keep partner_offsets / partner_entries / results (half, deterministic)

  // The list stays valid while every particle moved less than half the skin
  // since the build. The integrator marks `stale` (integration/velocity_verlet:
  // advance) with the batch position of the step that broke this; reading
  // it is the one wait for the device per batch of steps.
  bool built_for(int n) const { return builds > 0 && static_cast<int>(x_at_build.extent(0)) == n && stale.data(); }
  int stale_position() const {
    int mark = 0;
    Kokkos::deep_copy(mark, stale);
    return mark;
  }

  // Step 1 of a rebuild, before any re-ordering: remember the list by ids.
  // Only the entries whose history is not zero are kept (the pairs that
  // touch, or touched and have not let go): a pair without one transfers
  // nothing, since a missing pair starts at zero too. In the rotating bed
  // of cases/tote_small.toml that is 58 % of the entries in either layout
  // (skin 0.2 diameters; benchmarks/RESULTS.md, 2026-12-18), so the kept
  // partner ids and histories cost that much less device memory than a
  // second full-size copy of the list.
  void keep_for_transfer(const ParticleState<Space>& p) {
    old_.valid = builds > 0 && static_cast<int>(offsets.extent(0)) == p.n + 1;
    if (!old_.valid) return;
    const int n = p.n;
    // All buffers are kept from build to build and grow by a fifth when
    // too small: a device allocation and free costs more than the rest of a
    // rebuild on a GPU.
    if (static_cast<int>(old_.offsets.extent(0)) != n + 1) old_.offsets = Ints("tumble::NeighbourList::old_offsets", n + 1);
    if (static_cast<int>(old_.row_of_id.extent(0)) != n) old_.row_of_id = Ints("tumble::NeighbourList::old_row_of_id", n);
    const Ints counts = row_counts(n);
    const auto off = offsets;
    const auto hist = history;
    const auto id = p.id;
    const auto row = old_.row_of_id;
    using Member = typename Kokkos::TeamPolicy<Space>::member_type;
    Kokkos::parallel_for(
        "tumble::NeighbourList::count_kept", lane_policy<Space>(n, history_lanes), KOKKOS_LAMBDA(const Member& m) {
          const int i = lane_particle(m);
          if (i >= n) return;
          int count = 0;
          Kokkos::parallel_reduce(
              Kokkos::ThreadVectorRange(m, off(i), off(i + 1)),
              [&](int e, int& kept) { kept += has_history(hist, e) ? 1 : 0; }, count);
          Kokkos::single(Kokkos::PerThread(m), [&]() {
            counts(i) = count;
            row(id(i)) = i;  // the row of each id, for the transfer
          });
        });
    const int kept = prefix_sum(counts, old_.offsets, n);
    grow(old_.partner_id, kept, "tumble::NeighbourList::old_partner_id");
    grow(old_.history, kept, "tumble::NeighbourList::old_history");
    const auto part = partners;
    const auto ooff = old_.offsets;
    const auto pid = old_.partner_id;
    const auto ohist = old_.history;
    // Each kept entry's place in its row's kept range: a scan over the
    // row's lanes, in entry order. The range counts from 0: Kokkos 3.4's
    // CUDA vector scan ignores a range's start (Kokkos_Cuda_Team.hpp).
    Kokkos::parallel_for(
        "tumble::NeighbourList::keep_ids", lane_policy<Space>(n, history_lanes), KOKKOS_LAMBDA(const Member& m) {
          const int i = lane_particle(m);
          if (i >= n) return;
          const int first = ooff(i), row_start = off(i);
          Kokkos::parallel_scan(Kokkos::ThreadVectorRange(m, off(i + 1) - row_start),
                                [&](int a, int& before, bool final) {
                                  const int e = row_start + a;
                                  const bool keep = has_history(hist, e);
                                  if (final && keep) {
                                    const int k = first + before;
                                    pid(k) = id(part(e));
                                    for (int c = 0; c < 3; ++c) ohist(k, c) = hist(e, c);
                                  }
                                  before += keep ? 1 : 0;
                                });
        });
  }

  // Step 2: the new list from a cell grid binned at the current positions;
  // history transferred from the kept list.
  void build(const ParticleState<Space>& p, const CellGrid<Space>& grid) {
    const int n = p.n;
    if (static_cast<int>(offsets.extent(0)) != n + 1) offsets = Ints("tumble::NeighbourList::offsets", n + 1);
    const CandidateScan<Space> visit{p.pos, skin, grid.shape, grid.cell_start, grid.cell_particles, grid.cell_of};
    if (const int slots = candidate_slots(n); slots > 0)
      search_once(visit, n, slots);
    else
      search_twice(visit, n);
    grow(history, entries, "tumble::NeighbourList::history");
    transfer_history(p);
    index_partners(n);
    mark_built(p);
    size_touched(n);
  }

  // The most candidates a row keeps in the one-pass search (search_once);
  // 0 gives the two-pass search everywhere (tests compare the two).
  int candidate_slot_limit = 64;

  // The candidates a row can keep in the history's buffer during a build
  // (search_once), at most candidate_slot_limit; 0 when that buffer holds
  // fewer than 4 a row (the first build, or a list that outgrew it: then
  // the two-pass search). Between keep_for_transfer and transfer_history
  // the buffer holds nothing anyone reads: the history was kept by ids.
  int candidate_slots(int n) const {
    if (n == 0) return 0;
    const std::size_t ints = history.extent(0) * 3 * sizeof(StateReal) / sizeof(int);
    const std::size_t per_row = ints / static_cast<std::size_t>(n);
    // Slot indices are ints: slots n stays below INT_MAX (past 3.3e7
    // particles 64 slots would not).
    const std::size_t most = std::min<std::size_t>(static_cast<std::size_t>(candidate_slot_limit),
                                                   static_cast<std::size_t>(INT_MAX) / static_cast<std::size_t>(n));
    const int slots = static_cast<int>(std::min(per_row, most));
    return slots >= 4 ? slots : 0;
  }

  // Public only because CUDA lambdas may not live in private members: the
  // candidate search in one pass. Each row's partners are found once and
  // kept, up to `slots` of them, in the history's buffer (slot k of row i
  // at k n + i on a GPU, where a warp's threads then write neighbouring
  // words; at i slots + k on the CPU, where a thread then writes its own
  // row's cache lines), then copied to
  // their place in the list once the offsets are known. A row with more
  // candidates than slots (rare: the slots are several times the mean
  // row) is searched again for its copy, in the same order. So the list is
  // the two-pass search's, entry for entry; the candidate search, the
  // dearer half of a build, runs once instead of twice (count and fill:
  // 70 and 60 us of a 336 us build in the study case on an H200, 2026-12-25,
  // benchmarks/RESULTS.md).
  void search_once(const CandidateScan<Space>& visit, int n, int slots) {
    const Kokkos::View<int*, Space, Kokkos::MemoryUnmanaged> slot(reinterpret_cast<int*>(history.data()),
                                                                  static_cast<std::size_t>(slots) * n);
    const bool only_higher = half;  // half list: partners above the row only
    const Ints counts = row_counts(n);
    constexpr bool by_row = runs_on_host<Space>;
    Kokkos::parallel_for(
        "tumble::NeighbourList::search", Kokkos::RangePolicy<Space>(0, n), KOKKOS_LAMBDA(int i) {
          int count = 0;
          visit(i, [&](int j) {
            if (only_higher && j <= i) return;
            if (count < slots) slot(by_row ? i * slots + count : count * n + i) = j;
            ++count;
          });
          counts(i) = count;
        });
    // The partners' buffer is not the slots' (the history's), so it may be
    // replaced; the history's is grown only after the copy.
    size_rows(counts, n);
    const auto off = offsets;
    const auto part = partners;
    Kokkos::parallel_for(
        "tumble::NeighbourList::place", Kokkos::RangePolicy<Space>(0, n), KOKKOS_LAMBDA(int i) {
          const int first = off(i), count = off(i + 1) - first;
          if (count <= slots) {
            for (int k = 0; k < count; ++k) part(first + k) = slot(by_row ? i * slots + k : k * n + i);
            return;
          }
          write_row(visit, i, first, only_higher, part);
        });
  }

  // Public only because CUDA lambdas may not live in private members: the
  // candidate search in two passes, count and fill (where the history's
  // buffer cannot hold the candidates: the first build).
  void search_twice(const CandidateScan<Space>& visit, int n) {
    const bool only_higher = half;
    const Ints counts = row_counts(n);
    Kokkos::parallel_for(
        "tumble::NeighbourList::count", Kokkos::RangePolicy<Space>(0, n), KOKKOS_LAMBDA(int i) {
          int count = 0;
          visit(i, [&](int j) { count += (!only_higher || j > i) ? 1 : 0; });
          counts(i) = count;
        });
    size_rows(counts, n);
    const auto off = offsets;
    const auto part = partners;
    Kokkos::parallel_for(
        "tumble::NeighbourList::fill", Kokkos::RangePolicy<Space>(0, n),
        KOKKOS_LAMBDA(int i) { write_row(visit, i, off(i), only_higher, part); });
  }

  // The touch bits sized for n rows and not known (the history was just
  // written from outside the contact kernels).
  void size_touched(int n) {
    if (static_cast<int>(touched.extent(0)) != n) touched = Kokkos::View<unsigned*, Space>("tumble::NeighbourList::touched", n);
    touched_known = false;
  }

  // The entries whose touch bit is clear (known to hold no history; none
  // while the bits are not known), and of those the ones whose history is
  // not all zero bits (a broken promise: none unless the bits are wrong).
  struct TouchCount {
    long clear = 0;
    long wrong = 0;
  };
  TouchCount count_touched() const {
    TouchCount c;
    if (!touched_known) return c;
    const auto off = offsets;
    const auto bits = touched;
    const auto hist = history;
    const int n = static_cast<int>(touched.extent(0));
    Kokkos::parallel_reduce(
        "tumble::NeighbourList::count_touched", Kokkos::RangePolicy<Space>(0, n),
        KOKKOS_LAMBDA(int i, long& clear, long& wrong) {
          for (int e = off(i); e < off(i + 1) && e - off(i) < 32; ++e) {
            if ((bits(i) >> (e - off(i))) & 1u) continue;
            ++clear;
            // +0.0 only: a -0.0 left behind would be read as +0.0 by the
            // kernel that trusts the bit.
            bool zero = true;
            for (int k = 0; k < 3; ++k) zero = zero && hist(e, k) == 0 && !std::signbit(hist(e, k));
            if (!zero) ++wrong;
          }
        },
        c.clear, c.wrong);
    return c;
  }

  // Device memory held, the rebuild buffers included.
  std::size_t bytes() const {
    return (offsets.extent(0) + counts_.extent(0) + old_.offsets.extent(0) + old_.row_of_id.extent(0) + touched.extent(0) +
            partners.extent(0) + partner_offsets.extent(0) + partner_entries.extent(0)) * sizeof(int) +
           (history.extent(0) + old_.history.extent(0)) * 3 * sizeof(StateReal) +
           x_at_build.extent(0) * 3 * sizeof(double) + results.extent(0) * 8 * sizeof(StateReal) + old_.partner_id.extent(0) * sizeof(std::int64_t) + sizeof(int);
  }

  // The list as named host arrays (checkpoints): list_offsets, list_partners,
  // list_history, x_at_build.
  void save(StateArrays& out) const;
  // Restores a saved list for n particles, checking that it is one: offsets
  // rising from 0, partners in range and not the row itself. A list saved in
  // the other layout is converted (a full list keeps its lower rows' entries;
  // a half list gains the mirrored entries with negated history). Throws
  // std::runtime_error naming what is wrong (a damaged checkpoint).
  void restore(const StateArrays& in, int n, long build_count);

  // Public only because CUDA lambdas may not live in private members.
  void transfer_history(const ParticleState<Space>& p) {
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
    const bool full = !half;
    using Member = typename Kokkos::TeamPolicy<Space>::member_type;
    Kokkos::parallel_for(
        "tumble::NeighbourList::transfer_history", lane_policy<Space>(n, history_lanes),
        KOKKOS_LAMBDA(const Member& m) {
          const int i = lane_particle(m);
          if (i >= n) return;
          const std::int64_t self = id(i);
          Kokkos::parallel_for(Kokkos::ThreadVectorRange(m, off(i), off(i + 1)), [&](int e) {
            const std::int64_t other = id(part(e));
            // In a half list the pair was kept in the row of the lower old
            // index, seen from that particle; seen from the other, negated.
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
          });
        });
    old_.valid = false;
  }

  // Public only because CUDA lambdas may not live in private members: the
  // transposed index of a half list (deterministic mode), from the offsets
  // and partners alone, so that a build and a restore make the same one.
  // Filled with atomics, then each particle's entries are sorted ascending:
  // the order the gather sums in does not depend on thread timing.
  void index_partners(int n) {
    if (!half || !transposed) return;
    if (static_cast<int>(partner_offsets.extent(0)) != n + 1)
      partner_offsets = Ints("tumble::NeighbourList::partner_offsets", n + 1);
    grow(partner_entries, entries, "tumble::NeighbourList::partner_entries");
    grow(results, entries, "tumble::NeighbourList::results");
    const Ints counts = row_counts(n);
    const auto off = offsets;
    const auto part = partners;
    fill_rows(counts, n, 0);
    Kokkos::parallel_for(
        "tumble::NeighbourList::count_partners", Kokkos::RangePolicy<Space>(0, n), KOKKOS_LAMBDA(int i) {
          for (int e = off(i); e < off(i + 1); ++e) Kokkos::atomic_add(&counts(part(e)), 1);
        });
    const auto poff = partner_offsets;
    prefix_sum(counts, poff, n);
    fill_rows(counts, n, 0);
    const auto pent = partner_entries;
    Kokkos::parallel_for(
        "tumble::NeighbourList::fill_partners", Kokkos::RangePolicy<Space>(0, n), KOKKOS_LAMBDA(int i) {
          for (int e = off(i); e < off(i + 1); ++e) {
            const int j = part(e);
            pent(poff(j) + Kokkos::atomic_fetch_add(&counts(j), 1)) = e;
          }
        });
    Kokkos::parallel_for(
        "tumble::NeighbourList::sort_partners", Kokkos::RangePolicy<Space>(0, n),
        KOKKOS_LAMBDA(int j) { sort_short_run(pent, poff(j), poff(j + 1)); });
  }

  // Public only because CUDA lambdas may not live in private members:
  // offsets from per-row counts (offsets(n) = the total, returned).
  static int prefix_sum(const Ints& counts, const Ints& off, int n) {
    int total = 0;
    Kokkos::parallel_scan(
        "tumble::NeighbourList::offsets", Kokkos::RangePolicy<Space>(0, n),
        KOKKOS_LAMBDA(int i, int& partial, bool final) {
          if (final) off(i) = partial;
          partial += counts(i);
          if (final && i == n - 1) off(n) = partial;
        },
        total);
    if (n == 0) Kokkos::deep_copy(off, 0);
    return total;
  }

  // Public only because CUDA lambdas may not live in private members:
  // records the build positions and clears the stale flag.
  void mark_built(const ParticleState<Space>& p) {
    const int n = p.n;
    if (static_cast<int>(x_at_build.extent(0)) != n) x_at_build = Vectors("tumble::NeighbourList::x_at_build", n);
    if (!stale.data()) stale = Kokkos::View<int, Space>("tumble::NeighbourList::stale");
    const auto x0 = x_at_build;
    const auto pos = p.pos;
    Kokkos::parallel_for(
        "tumble::NeighbourList::mark_built", Kokkos::RangePolicy<Space>(0, n), KOKKOS_LAMBDA(int i) {
          for (int k = 0; k < 3; ++k) x0(i, k) = pos(i, k);
        });
    fill_scalar(stale, 0);  // queued: no wait for the device (core/device_fill.hpp)
    ++builds;
  }

 private:
  Ints counts_;  // per-row counts, kept between builds

  // The offsets from the rows' counts, and the partners' buffer grown to
  // hold them (its contents not kept).
  void size_rows(const Ints& counts, int n) {
    entries = prefix_sum(counts, offsets, n);
    grow(partners, entries, "tumble::NeighbourList::partners");
  }

  // counts_ sized for n rows (contents not kept).
  Ints row_counts(int n) {
    if (static_cast<int>(counts_.extent(0)) != n) counts_ = Ints("tumble::NeighbourList::counts", n);
    return counts_;
  }
  struct Kept {
    bool valid = false;
    Ints offsets;
    Kokkos::View<std::int64_t*, Space> partner_id;
    History history;
    Ints row_of_id;
  } old_;

  // Grows `v` to at least `size` rows (a fifth more, so that a slowly
  // growing list does not reallocate at every build); contents not kept.
  template <class View>
  static void grow(View& v, int size, const char* label) {
    if (static_cast<int>(v.extent(0)) < size) v = View(std::string(label), size + size / 5 + 64);
  }
};

template <class Space>
void NeighbourList<Space>::save(StateArrays& out) const {
  auto copy = [](const auto& view, std::size_t rows, int cols, auto& table) {
    const auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), view);
    table.cols = cols;
    table.values.assign(h.data(), h.data() + rows * cols);
  };
  const std::size_t n = x_at_build.extent(0);
  copy(offsets, offsets.extent(0), 1, out.int32s["list_offsets"]);
  copy(partners, static_cast<std::size_t>(entries), 1, out.int32s["list_partners"]);
  copy(history, static_cast<std::size_t>(entries), 3, out.reals["list_history"]);
  copy(x_at_build, n, 3, out.reals["x_at_build"]);
}


template <class Space>
void NeighbourList<Space>::restore(const StateArrays& in, int n, long build_count) {
  const SavedList saved = read_saved_list(in, n, half);
  const int kept = static_cast<int>(saved.partners.size());
  // Offsets and build positions are exact-sized; partners and history get
  // the usual spare fifth.
  auto upload = [](auto& view, const auto& values, const char* label, std::size_t rows, bool exact) {
    using View = std::decay_t<decltype(view)>;
    if (exact ? view.extent(0) != rows : view.extent(0) < rows) view = View(std::string(label), exact ? rows : rows + rows / 5 + 64);
    auto h = Kokkos::create_mirror_view(view);
    std::copy(values.begin(), values.end(), h.data());
    Kokkos::deep_copy(view, h);
  };
  upload(offsets, saved.offsets, "tumble::NeighbourList::offsets", std::size_t(n) + 1, true);
  upload(partners, saved.partners, "tumble::NeighbourList::partners", std::size_t(kept), false);
  upload(history, saved.history, "tumble::NeighbourList::history", std::size_t(kept), false);
  upload(x_at_build, in.real("x_at_build", std::size_t(n), 3).values, "tumble::NeighbourList::x_at_build",
         std::size_t(n), true);
  if (!stale.data()) stale = Kokkos::View<int, Space>("tumble::NeighbourList::stale");
  // The checkpoint was written at the end of a step whose list was valid.
  Kokkos::deep_copy(stale, 0);
  entries = kept;
  builds = build_count;
  index_partners(n);
  size_touched(n);
}

}  // namespace tumble
