// [simulation], [neighbour] and [output]: how the run steps and what it
// writes. Units: seconds and metres; blender output intervals in revolutions.
#include <limits>

#include "config/case_sections.hpp"
#include "core/error.hpp"

namespace tumble::config::detail {

void read_simulation(const Section& root, CaseConfig& c) {
  const bool blender = root.has("blender");
  if (const auto s = root.table("simulation")) {
    c.time_step = s->number_or_keyword("time_step", "auto", Range::above(0));
    if (c.time_step) c.sources.where["simulation.time_step"] = s->where("time_step");
    if (blender) {
      if (s->has("duration")) {
        s->touch("duration");
        s->fail("duration", "a blender case runs for [blender] revolutions after settling; remove duration");
      }
    } else {
      c.duration = s->required_number("duration", Range::above(0));
    }
    c.gravity = s->vec3("gravity", c.gravity);
    const std::string acc = s->choice("accumulation", "deterministic", {"deterministic", "atomic"});
    c.accumulation = acc == "atomic" ? Accumulation::atomic : Accumulation::deterministic;
    c.check_every = static_cast<int>(s->integer("check_every", c.check_every, 1, 1000000000));
    c.characteristic_speed = s->number("characteristic_speed", c.characteristic_speed, Range::above(0));
  } else if (!blender) {
    root.blame_near_miss("simulation");
    throw InputError(root.location_of("simulation") +
                     ": missing table [simulation] (an explicit case needs its duration)");
  }
  if (const auto n = root.table("neighbour")) {
    c.skin = n->number("skin", c.skin, Range::at_least(0));
    c.reorder_every = static_cast<int>(n->integer("reorder_every", c.reorder_every, 0, 1000000000));
    const std::string list = n->choice("list", "auto", {"auto", "half", "full"});
    c.pair_list = list == "half" ? PairList::half : list == "full" ? PairList::full : PairList::automatic;
    if (c.pair_list == PairList::full && c.accumulation == Accumulation::atomic)
      n->fail("list", "the atomic accumulation sums each pair once over the half list; use list = \"half\" or \"auto\", "
                      "or accumulation = \"deterministic\"");
  }
}

void read_output(const Section& root, CaseConfig& c) {
  const auto o = root.table("output");
  if (!o) return;
  // Ids are particle indices from 0, as in [[particle]] #i and in run
  // reports; an explicit case knows how many there are.
  const long long max_id = c.is_blender() ? std::numeric_limits<long long>::max()
                                          : static_cast<long long>(c.particles.size()) - 1;
  if (!c.is_blender() && o->has("trajectory_ids") && max_id < 0) o->fail("trajectory_ids", "the case has no particles");
  c.trajectory_ids = o->integers("trajectory_ids", 0, max_id).value_or(std::vector<long long>{});
  c.trajectory_interval = o->number("trajectory_interval", c.trajectory_interval, Range::at_least(0));
  c.write_final_state = o->boolean("write_final_state", c.write_final_state);
  c.write_contacts = o->boolean("contacts", c.write_contacts);
  if (c.is_blender()) {
    // A blender run writes snapshots, not these tables. Said, not silently
    // ignored; a warning rather than an error, since older blender cases
    // (and the documentation's example until 2026-12-17) set write_final_state.
    for (const char* k : {"trajectory_ids", "trajectory_interval", "write_final_state", "contacts"})
      if (o->has(k))
        c.warnings.push_back(o->where(k) + ": ignored: it belongs to an explicit case (a blender run writes "
                             "snapshots, [output] snapshot_interval)");
    c.blender->snapshot_interval = o->number("snapshot_interval", c.blender->snapshot_interval, Range::above(0));
    c.blender->checkpoint_interval =
        o->number("checkpoint_interval", c.blender->checkpoint_interval, Range::above(0));
  } else {
    for (const char* k : {"snapshot_interval", "checkpoint_interval"})
      if (o->has(k)) {
        o->touch(k);
        o->fail(k, "counts revolutions and belongs to a blender case");
      }
  }
}

}  // namespace tumble::config::detail
