// The contact search against brute force, on a pouring bed (tests/support/bed):
//  - the neighbour list (Simulation::neighbour_pairs), right after a
//    build, holds exactly the ordered pairs (i, j), i != j, with
//    |x_j - x_i| < R_i + R_j + skin (docs/physics.md section 9; a half
//    list once, in the lower row; a full list in both rows), and between builds
//    still every pair in contact; after many rebuilds and re-orderings;
//  - re-ordering (rebuild_now(true)) puts the particles in the Morton
//    (Z-order) order of their cells, cells of size 2 R_max + skin over the
//    particles' bounding box, ties kept in the previous order
//    (contacts/cell_grid.hpp, cell_order.hpp), computed here independently
//    on the host.
// Both are exact: the same inequality and the same cell arithmetic,
// evaluated in the same IEEE operations, so there is no tolerance.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <set>
#include <utility>
#include <string>
#include <vector>

#include "integration/simulation.hpp"
#include "support/bed.hpp"
#include "support/same_particles.hpp"
#include "tumble/backend_list.hpp"

using namespace tumble;

namespace {

using Pair = std::array<std::int64_t, 2>;

// The skin the Simulation uses: model.skin, or 0.4 R_max when it is 0
// (integration/simulation_impl.hpp, docs/physics.md section 9).
double skin_of(const Model& m) {
  double r_max = 0.0;
  for (const auto& p : m.particles) r_max = std::max(r_max, p.radius);
  return m.skin > 0.0 ? m.skin : 0.4 * r_max;
}

std::set<Pair> brute_force_pairs(const HostParticles& h, double skin) {
  std::set<Pair> pairs;
  for (int i = 0; i < h.n; ++i)
    for (int j = 0; j < h.n; ++j) {
      if (i == j) continue;
      // The list's own inequality and rounding (contacts/neighbour_list.hpp).
      const double dx = h.x[3 * j] - h.x[3 * i], dy = h.x[3 * j + 1] - h.x[3 * i + 1], dz = h.x[3 * j + 2] - h.x[3 * i + 2];
      const double cut = h.radius[i] + h.radius[j] + skin;
      if (dx * dx + dy * dy + dz * dz < cut * cut) pairs.insert({h.id[i], h.id[j]});
    }
  return pairs;
}

// Right after a build the list must equal the brute-force set at the
// current positions. Between builds it holds the pairs of the last build,
// and must still contain every pair in contact (|x_j - x_i| < R_i + R_j):
// the rebuild criterion (no particle moved more than skin / 2) guarantees
// it, and a missed contact would be a lost force.
template <class Space>
void check_list_against_brute_force(const Simulation<Space>& sim, double skin, bool just_built) {
  const HostParticles h = sim.download();
  const auto listed = sim.neighbour_pairs();
  const std::set<Pair> unique(listed.begin(), listed.end());
  REQUIRE(unique.size() == listed.size());  // no entry twice
  // A half list stores each pair once (neighbour_pairs gives it both ways
  // round, the stored way first), in the row of the lower index.
  const bool half = sim.half_list();
  REQUIRE(static_cast<int>(listed.size()) == (half ? 2 : 1) * sim.neighbour_entries());
  if (half) {
    std::vector<int> index_of(h.n);
    for (int i = 0; i < h.n; ++i) index_of[h.id[i]] = i;
    for (std::size_t k = 0; k < listed.size(); k += 2) REQUIRE(index_of[listed[k][0]] < index_of[listed[k][1]]);
  }
  const std::set<Pair> expected = brute_force_pairs(h, just_built ? skin : 0.0);
  std::vector<Pair> missing, extra;
  std::set_difference(expected.begin(), expected.end(), unique.begin(), unique.end(), std::back_inserter(missing));
  std::set_difference(unique.begin(), unique.end(), expected.begin(), expected.end(), std::back_inserter(extra));
  auto first = [](const std::vector<Pair>& v) {
    return v.empty() ? std::string("none") : std::to_string(v.front()[0]) + "-" + std::to_string(v.front()[1]);
  };
  INFO((just_built ? "just built" : "between builds") << ": brute force " << expected.size() << " pairs, list "
                                                       << listed.size() << "; missing " << missing.size() << " (first "
                                                       << first(missing) << "), extra " << extra.size() << " (first "
                                                       << first(extra) << ")");
  REQUIRE(missing.empty());
  if (just_built) REQUIRE(extra.empty());
  // Both ways round for every pair.
  for (const Pair& p : unique) REQUIRE(unique.count({p[1], p[0]}) == 1);
}

// Spreads the low 10 bits of v, two zero bits between each (Morton 1966;
// the usual magic-number form, written out again here).
std::uint64_t spread(std::uint64_t v) {
  std::uint64_t out = 0;
  for (int b = 0; b < 10; ++b) out |= ((v >> b) & 1u) << (3 * b);
  return out;
}

// The order of ids a re-ordering must produce from the state h: cells of
// size 2 R_max + skin (grown by 1.5 while there would be more than
// 8 n + 4096 cells) from the minimum corner of the bounding box, Morton key
// x | y << 1 | z << 2 of the cell, stable in the current order.
std::vector<std::int64_t> morton_order(const HostParticles& h, double cell_size) {
  double lo[3], hi[3];
  for (int k = 0; k < 3; ++k) {
    lo[k] = hi[k] = h.x[k];
    for (int i = 0; i < h.n; ++i) {
      lo[k] = std::min(lo[k], h.x[3 * i + k]);
      hi[k] = std::max(hi[k], h.x[3 * i + k]);
    }
  }
  double size = cell_size;
  int cells[3];
  for (;;) {
    long long total = 1;
    for (int k = 0; k < 3; ++k) {
      cells[k] = std::max(1, static_cast<int>(std::floor((hi[k] - lo[k]) / size)) + 1);
      total *= cells[k];
    }
    if (total <= 8LL * h.n + 4096) break;
    size *= 1.5;
  }
  REQUIRE(std::max({cells[0], cells[1], cells[2]}) <= 1024);  // the Morton branch, not the row-major fallback
  const double inv = 1.0 / size;
  std::vector<std::uint64_t> key(h.n);
  for (int i = 0; i < h.n; ++i) {
    std::uint64_t c[3];
    for (int k = 0; k < 3; ++k) {
      const int ck = static_cast<int>((h.x[3 * i + k] - lo[k]) * inv);
      c[k] = static_cast<std::uint64_t>(std::clamp(ck, 0, cells[k] - 1));
    }
    key[i] = spread(c[0]) | (spread(c[1]) << 1) | (spread(c[2]) << 2);
  }
  std::vector<int> order(h.n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key[a] < key[b]; });
  std::vector<std::int64_t> ids(h.n);
  for (int a = 0; a < h.n; ++a) ids[a] = h.id[order[a]];
  return ids;
}

Model bed_model(Accumulation mode, double skin) {
  Model m = test::poured_box(400, 0.004, 0.04, 3, mode).model;
  m.skin = skin;
  return m;
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("the neighbour list holds exactly the pairs a brute-force search finds", "[physics]",
                        tumble::EnabledBackends) {
  // 400 beads of 4 mm poured into a 40 mm box: the bed goes from a lattice
  // to a packing, so the list is rebuilt (and re-ordered every 10th build)
  // by the run itself many times; forced rebuilds with and without
  // re-ordering in between. skin 0 means the default 0.4 R_max.
  // Each mode once, one with the default skin and one with a case's.
  // Both layouts of the deterministic mode (the atomic one is half).
  struct Run {
    Accumulation mode;
    PairList layout;
    double skin;
  };
  const Run runs[] = {{Accumulation::deterministic, PairList::half, 0.0},
                      {Accumulation::deterministic, PairList::full, 0.0},
                      {Accumulation::atomic, PairList::automatic, 0.0004}};
  for (const auto& [mode, layout, set_skin] : runs) {
    {
      Model model = bed_model(mode, set_skin);
      model.pair_list = layout;
      const double skin = skin_of(model);
      Simulation<TestType> sim(model);
      INFO("mode " << (mode == Accumulation::deterministic ? "deterministic" : "atomic") << ", "
                   << (sim.half_list() ? "half" : "full") << " list, skin " << skin);
      if (mode == Accumulation::atomic || layout == PairList::half) REQUIRE(sim.half_list());
      if (layout == PairList::full) REQUIRE_FALSE(sim.half_list());
      check_list_against_brute_force(sim, skin, true);
      int contacts = 0;
      for (int round = 0; round < 6; ++round) {
        sim.run_steps(300);
        INFO("round " << round << ", builds " << sim.counters().list_builds << ", re-orders " << sim.counters().reorders);
        check_list_against_brute_force(sim, skin, false);
        contacts = static_cast<int>(brute_force_pairs(sim.download(), 0.0).size());
        sim.rebuild_now(round % 2 == 0);
        check_list_against_brute_force(sim, skin, true);
      }
      // The bed must be in contact by then, or "every contact is listed"
      // checked nothing: measured 2026-12-15 (OpenMP, Serial), 170 ordered
      // pairs (85 contacts) in the last round, as the lowest layers land.
      CHECK(contacts > 100);
      // The run must really have rebuilt and re-ordered, or the checks above
      // saw one list only.
      CHECK(sim.counters().list_builds >= 12);
      CHECK(sim.counters().reorders >= 4);
    }
  }
}

TEMPLATE_LIST_TEST_CASE("re-ordering puts the particles in the Morton order of their cells", "[physics]",
                        tumble::EnabledBackends) {
  const Model model = bed_model(Accumulation::deterministic, 0.0);
  double r_max = 0.0;
  for (const auto& p : model.particles) r_max = std::max(r_max, p.radius);
  const double cell_size = 2.0 * r_max + skin_of(model);
  Model unordered = model;
  unordered.reorder_every = 0;  // keep the lattice order until we re-order by hand
  Simulation<TestType> sim(unordered);
  int moved_total = 0;
  for (int round = 0; round < 5; ++round) {
    const HostParticles before = sim.download();
    const std::vector<std::int64_t> expected = morton_order(before, cell_size);
    sim.rebuild_now(true);
    const HostParticles after = sim.download();
    INFO("round " << round);
    REQUIRE(after.id == expected);
    // Re-ordering only permutes: each particle keeps its state bit for bit
    // (the arrays are permuted in place through one scratch, one after
    // another: particles/particle_state.hpp).
    std::vector<int> at(before.n);
    for (int i = 0; i < before.n; ++i) at[before.id[i]] = i;
    int moved = 0;
    for (int a = 0; a < after.n; ++a) {
      const int i = at[after.id[a]];
      moved += i != a;
      for (int k = 0; k < 3; ++k) {
        REQUIRE(after.x[3 * a + k] == before.x[3 * i + k]);
        REQUIRE(after.v[3 * a + k] == before.v[3 * i + k]);
        REQUIRE(after.w[3 * a + k] == before.w[3 * i + k]);
        REQUIRE(after.force[3 * a + k] == before.force[3 * i + k]);
        REQUIRE(after.torque[3 * a + k] == before.torque[3 * i + k]);
      }
      REQUIRE(after.radius[a] == before.radius[i]);
      REQUIRE(after.material[a] == before.material[i]);
      REQUIRE(after.species[a] == before.species[i]);
    }
    moved_total += moved;
    // A second re-ordering at once changes nothing (a Morton order is its
    // own fixed point: stable sort of already sorted keys).
    sim.rebuild_now(true);
    REQUIRE(sim.download().id == expected);
    sim.run_steps(400);
  }
  // The first re-ordering of the lattice (x fastest) must move particles,
  // or the check could not tell Morton from the identity.
  CHECK(moved_total > 100);
}

TEMPLATE_LIST_TEST_CASE("the one-pass candidate search builds the two-pass search's list entry for entry",
                        "[physics]", tumble::EnabledBackends) {
  // The same poured bed three times: the two-pass search (slot limit 0),
  // the one-pass search with 4 slots a row (rows of more candidates, most
  // of them once the bed packs, take the search-again path) and with the
  // default 64. The list's order decides the order of the force sums, so
  // the runs must agree to the bit, list and state, through the run's own
  // rebuilds and re-orderings, in both layouts.
  for (const PairList layout : {PairList::full, PairList::half}) {
    Model model = bed_model(Accumulation::deterministic, 0.0);
    model.pair_list = layout;
    Simulation<TestType> two_pass(model), four_slots(model), default_slots(model);
    two_pass.set_candidate_slot_limit(0);
    four_slots.set_candidate_slot_limit(4);
    INFO((layout == PairList::full ? "full" : "half") << " list");
    int most_in_a_row = 0;
    for (int round = 0; round < 5; ++round) {
      for (auto* sim : {&two_pass, &four_slots, &default_slots}) sim->run_steps(300);
      four_slots.rebuild_now(round % 2 == 0);
      two_pass.rebuild_now(round % 2 == 0);
      default_slots.rebuild_now(round % 2 == 0);
      INFO("round " << round << ", builds " << two_pass.counters().list_builds);
      const auto expected = two_pass.neighbour_pairs();
      REQUIRE(four_slots.neighbour_pairs() == expected);
      REQUIRE(default_slots.neighbour_pairs() == expected);
      test::require_same_particles(two_pass, four_slots);
      test::require_same_particles(two_pass, default_slots);
      const HostParticles a = two_pass.download();
      // The longest row, from the pairs as listed (both ways round in a
      // half list: count the stored way only, the first of each two).
      std::vector<int> row(a.n, 0);
      std::vector<int> index_of(a.n);
      for (int i = 0; i < a.n; ++i) index_of[a.id[i]] = i;
      const std::size_t stride = two_pass.half_list() ? 2 : 1;
      for (std::size_t k = 0; k < expected.size(); k += stride) ++row[index_of[expected[k][0]]];
      most_in_a_row = std::max(most_in_a_row, *std::max_element(row.begin(), row.end()));
    }
    // Rows past the 4 slots must have been built, or the search-again path
    // went untested, and the run must have rebuilt on its own as well as
    // at the 5 forced rebuilds. Measured 2026-12-25 (OpenMP, Serial):
    // longest rows 7 (full list) and 6 (half), 19 builds in either.
    CHECK(most_in_a_row > 4);
    CHECK(two_pass.counters().list_builds >= 10);
  }
}
