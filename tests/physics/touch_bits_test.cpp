// The touch bits of the neighbour list (contacts/pair_entry.hpp, TouchBits):
// the one-thread deterministic contact kernels skip the entries whose bit
// says they hold no history (no zeros written over them, no read when they
// start to touch). A run with them must be bitwise the run that writes
// every entry at every step, on every backend (a GPU's double build does
// not keep them: there it is the same kernel either way), in both list
// layouts:
//  - through a pour with rebuilds and re-orderings (the history moves to
//    new entries, whose bits are not known until the next evaluation);
//  - across a stretch run by a kernel that does not keep the bits (four
//    pair lanes, full list), after which the bits from before that stretch
//    are stale and must not be trusted;
//  - across a checkpoint and restore into a fresh simulation.
// And the bits do skip entries, and never one that holds a history.
#include <catch2/catch.hpp>

#include "integration/simulation.hpp"
#include "support/bed.hpp"
#include "support/same_particles.hpp"
#include "tumble/backend_list.hpp"

using namespace tumble;

namespace {

// The bits skip entries and tell no lie about the histories, where this
// backend keeps them (not in a GPU's kernel with the law in double:
// contacts/pair_entry.hpp, touch_bits_kept); none are known elsewhere.
template <class Space>
void require_honest_bits(const Simulation<Space>& s) {
  const auto count = s.touch_bits_count();
  if (s.touch_bits_kept())
    CHECK(count.clear > 0);
  else
    CHECK(count.clear == 0);
  CHECK(count.wrong == 0);
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("touch bits give bitwise the run that writes every list entry", "[physics]",
                        tumble::EnabledBackends) {
  for (PairList layout : {PairList::full, PairList::half}) {
    CAPTURE(layout == PairList::full ? "full list" : "half list");
    auto bed = test::poured_box(300, 0.004, 0.03, 7, Accumulation::deterministic);
    bed.model.pair_list = layout;
    bed.model.reorder_every = 3;
    Simulation<TestType> bits(bed.model), every(bed.model);
    every.set_touch_bits(false);
    for (long chunk : {1L, 120L, 300L}) {
      bits.run_steps(chunk);
      every.run_steps(chunk);
      test::require_same_particles(bits, every);
      REQUIRE(bits.counters().list_builds == every.counters().list_builds);
    }
    REQUIRE(bits.counters().list_builds > 5);  // the history moved to new entries several times
    REQUIRE(bits.counters().reorders > 1);
    require_honest_bits(bits);
    CHECK_FALSE(every.touch_bits_kept());
    CHECK(every.touch_bits_count().clear == 0);  // not kept: nothing skipped

    if (layout == PairList::full) {
      // A stretch on four lanes (a kernel that keeps no bits), then one
      // thread again: the bits from before the stretch are not trusted.
      bits.set_pair_lanes(4);
      every.set_pair_lanes(4);
      bits.run_steps(150);
      every.run_steps(150);
      CHECK_FALSE(bits.touch_bits_kept());
      CHECK(bits.touch_bits_count().clear == 0);
      bits.set_pair_lanes(1);
      every.set_pair_lanes(1);
      bits.run_steps(150);
      every.run_steps(150);
      test::require_same_particles(bits, every);
      require_honest_bits(bits);
    }

    // A restored run continues as the run itself does.
    Simulation<TestType> restored(bed.model);
    restored.restore(bits.checkpoint());
    for (long chunk : {1L, 200L}) {
      restored.run_steps(chunk);
      bits.run_steps(chunk);
      every.run_steps(chunk);
      test::require_same_particles(restored, every);
      test::require_same_particles(bits, every);
    }
    require_honest_bits(restored);
  }
}
