// The event schedule of a rotating blender run (app/event_schedule): where
// the run stops to observe, in revolutions, and what is due there. The
// expected times are the multiples of the intervals, the picture list and
// the end, worked out by hand for each case.
#include <catch2/catch.hpp>
#include <vector>

#include "app/event_schedule.hpp"

using tumble::app::EventIntervals;
using tumble::app::EventSchedule;
using tumble::app::is_multiple;

namespace {

// Every stop from 0 to the end, as the run loop visits them.
std::vector<double> stops(const EventSchedule& s) {
  std::vector<double> out;
  for (double now = 0.0; !s.finished(now);) out.push_back(now = s.next_after(now));
  return out;
}

}  // namespace

TEST_CASE("the run stops at every interval multiple, every later picture and the end, in order", "[unit]") {
  // analysis every 1/4, snapshots every 1/2, checkpoints every 1, a picture at 0.1.
  const EventSchedule s({0.25, 0.5, 1.0}, {0.1}, 1.0);
  CHECK(stops(s) == std::vector<double>{0.1, 0.25, 0.5, 0.75, 1.0});
}

TEST_CASE("an event reached up to rounding is not scheduled again", "[unit]") {
  // The step loop stops within 1e-9 revolutions of a target, possibly below
  // it: the next event from there is the following multiple, not the same one.
  const EventSchedule s({0.125, 0, 0}, {}, 5.0);
  CHECK(s.next_after(0.125 - 1e-12) == 0.25);
  CHECK(s.next_after(0.125) == 0.25);
  CHECK(s.next_after(0.2) == 0.25);
}

TEST_CASE("switched-off intervals and past pictures add no stops; the end caps every stop", "[unit]") {
  CHECK(EventSchedule({0, 0, 0}, {}, 1.5).next_after(0.0) == 1.5);
  CHECK(EventSchedule({0, -1, 0}, {0.0}, 1.5).next_after(0.0) == 1.5);  // the picture at 0 is behind
  // --stop-after 0.25 with intervals longer than that: the end comes first.
  CHECK(EventSchedule({0.5, 0.5, 1.0}, {0.4}, 0.25).next_after(0.0) == 0.25);
}

TEST_CASE("each output is due only at its own multiples; a checkpoint also at the end", "[unit]") {
  const EventSchedule s({0.125, 0.5, 1.0}, {0.3}, 0.3);
  CHECK(s.analysis_due(0.375));
  CHECK_FALSE(s.analysis_due(0.3));
  CHECK(s.snapshot_due(1.5));
  CHECK_FALSE(s.snapshot_due(0.375));
  CHECK_FALSE(s.checkpoint_due(0.25));
  CHECK(s.checkpoint_due(0.3));  // the end, though no multiple of 1.0
  CHECK(s.finished(0.3 - 1e-10));
  CHECK_FALSE(s.finished(0.29));
}

TEST_CASE("a picture is due within a relative 1e-6 of its revolution, once per listing", "[unit]") {
  const EventSchedule s({0, 0, 0}, {0.0, 0.5, 0.5}, 1.0);
  CHECK(s.pictures_due(0.0) == 1);
  CHECK(s.pictures_due(0.5 + 1e-7) == 2);
  CHECK(s.pictures_due(0.5 + 1e-5) == 0);
}

TEST_CASE("is_multiple absorbs rounding but no more, and is false for an interval that is off", "[unit]") {
  CHECK(is_multiple(3 * 0.1, 0.1));  // 0.30000000000000004 / 0.1 = 3.0000000000000004
  CHECK(is_multiple(0.0, 0.25));
  CHECK_FALSE(is_multiple(0.3 + 1e-6, 0.1));
  CHECK_FALSE(is_multiple(0.5, 0.0));
  CHECK_FALSE(is_multiple(0.5, -0.25));
}
